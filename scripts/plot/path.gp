# Figs. 2, 3, 4, 7, 8: the end-effector path in the inertial plane, desired vs actual, with
# the obstacle disc; one panel per control law. Units: m.
load scripts . '/common.gp'
set size ratio -1
set xlabel 'x (m)'
set ylabel 'y (m)'
set object 1 circle at cx, cy size r fc rgb '#d95f02' fs transparent solid 0.25 border lc rgb '#d95f02' front
do for [i = 1:panels] {
  run = word(panel_runs(i), 1)
  if (panels == 2) { set title run . ' (' . panel_law(i) . ')' }
  plot csv(run) using 'ee_x_des':'ee_y_des' with lines dt 2 lw 1.5 lc rgb 'black' title 'desired', \
       csv(run) using 'ee_x':'ee_y' with lines lw 1.5 lc rgb '#1b9e77' title run . ' actual', \
       1/0 with filledcurves fc rgb '#d95f02' fs transparent solid 0.25 title 'obstacle'
}
if (panels == 2) { unset multiplot }
