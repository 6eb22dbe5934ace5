# Tracking error |ee - ee_des| vs time of every run (log scale); one panel per control law,
# fig2 (the ideal response) in both. Units: m. A diverged run's curve ends where it stopped.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel '|x_e - x_{e,des}| (m)'
set logscale y
set yrange [1e-7:*]
set format y '10^{%L}'
set key top right
error(x, y, xd, yd) = sqrt((x - xd)**2 + (y - yd)**2)
do for [i = 1:panels] {
  if (panels == 2) { set title panel_law(i) }
  plot for [run in panel_runs(i)] csv(run) \
       using 't':(error(column('ee_x'), column('ee_y'), column('ee_x_des'), column('ee_y_des'))) \
       with lines lw 1.2 title run
}
if (panels == 2) { unset multiplot }
