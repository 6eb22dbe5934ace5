# A 3-D path projected on two planes: y-z (the half circle's plane; the runs of `left`)
# and x-y (those of `right`), flown and desired (dashed). Units: m.
load scripts . '/common.gp'
set size ratio -1
set key bottom left
do for [i = 1:panels] {
  if (i == 1) { set title 'y-z plane'; set xlabel 'y (m)'; set ylabel 'z (m)' }
  if (i == 2) { set title 'x-y plane'; set xlabel 'x (m)'; set ylabel 'y (m)' }
  a = (i == 1 ? 'ee_y' : 'ee_x')
  b = (i == 1 ? 'ee_z' : 'ee_y')
  first = word(panel_runs(i), 1)
  plot csv(first) using (column(a . '_des')):(column(b . '_des')) with lines dt 2 lc 'black' \
       title 'desired', \
       for [run in panel_runs(i)] csv(run) using (column(a)):(column(b)) with lines lw 1.2 title run
}
if (panels == 2) { unset multiplot }
