# Free-base runs: the angle the base has turned from its initial attitude (identity),
# 2 acos |qw_s|, in degrees vs time; one panel per control law.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel 'base rotation (deg)'
set key top left
angle(w) = 2 * acos(abs(w) > 1 ? 1 : abs(w)) * 180 / pi
do for [i = 1:panels] {
  if (panels == 2) { set title panel_law(i) }
  plot for [run in panel_runs(i)] csv(run) using 't':(angle(column('qw_s'))) \
       with lines lw 1.2 title run
}
if (panels == 2) { unset multiplot }
