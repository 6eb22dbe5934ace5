# Spatial runs: the task position error |p - p_des| (3-D, log scale) vs time; one panel
# per control law, the ideal run in both. Units: m.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel '|p - p_{des}| (m)'
set logscale y
set yrange [1e-7:*]
set format y '10^{%L}'
set key top right
error(x, y, z, xd, yd, zd) = sqrt((x - xd)**2 + (y - yd)**2 + (z - zd)**2)
do for [i = 1:panels] {
  if (panels == 2) { set title panel_law(i) }
  plot for [run in panel_runs(i)] csv(run) \
       using 't':(error(column('ee_x'), column('ee_y'), column('ee_z'), \
                        column('ee_x_des'), column('ee_y_des'), column('ee_z_des'))) \
       with lines lw 1.2 title run
}
if (panels == 2) { unset multiplot }
