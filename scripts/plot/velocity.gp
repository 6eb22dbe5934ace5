# Fig. 9: end-effector velocity components vs desired around and after the payload release
# (dotted line); one panel per control law. Units: m/s.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel 'end-effector velocity (m/s)'
set xrange [0:2.5]  # line 1 to just before the arc's velocity step at 3 s
set arrow 1 from first release, graph 0 to first release, graph 1 nohead dt 3 lc rgb 'gray40'
do for [i = 1:panels] {
  run = word(panel_runs(i), 1)
  if (panels == 2) { set title run . ' (' . panel_law(i) . ')' }
  plot csv(run) using 't':'ee_vx_des' with lines dt 2 lw 1.5 lc rgb 'black' title 'v_x desired', \
       csv(run) using 't':'ee_vx' with lines lw 1.5 lc rgb '#1b9e77' title 'v_x', \
       csv(run) using 't':'ee_vy_des' with lines dt 2 lw 1.5 lc rgb 'gray50' title 'v_y desired', \
       csv(run) using 't':'ee_vy' with lines lw 1.5 lc rgb '#7570b3' title 'v_y'
}
if (panels == 2) { unset multiplot }
