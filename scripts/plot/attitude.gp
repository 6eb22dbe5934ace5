# Pose-task runs: the attitude error, the angle of q q_des^-1 (2 acos |q . q_des|), in
# degrees vs time; one panel per control law, the ideal run in both.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel 'attitude error (deg)'
set key top left
dot(a, b, c, d, e, f, g, h) = abs(a * e + b * f + c * g + d * h)
angle(x) = 2 * acos(x > 1 ? 1 : x) * 180 / pi
do for [i = 1:panels] {
  if (panels == 2) { set title panel_law(i) }
  plot for [run in panel_runs(i)] csv(run) \
       using 't':(angle(dot(column('ee_qw'), column('ee_qx'), column('ee_qy'), column('ee_qz'), \
                            column('ee_qw_des'), column('ee_qx_des'), column('ee_qy_des'), \
                            column('ee_qz_des')))) \
       with lines lw 1.2 title run
}
if (panels == 2) { unset multiplot }
