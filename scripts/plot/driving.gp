# Figs. 5, 6: the output-error driving function C x_e = -innovation (eq. 29), joint
# components 1 and 2 vs time; one panel per control law. Units: rad/s^2.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel 'C x_e (rad/s^2)'
do for [i = 1:panels] {
  run = word(panel_runs(i), 1)
  if (panels == 2) { set title run . ' (' . panel_law(i) . ')' }
  plot csv(run) using 't':(-column('innov_1')) with lines lw 1.2 lc rgb '#1b9e77' title 'component 1', \
       csv(run) using 't':(-column('innov_2')) with lines lw 1.2 lc rgb '#7570b3' title 'component 2'
}
if (panels == 2) { unset multiplot }
