# A 3-D task's position components x, y, z (solid) and their desired values (dashed) vs
# time, for the first run of each panel. Units: m.
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel 'tool position (m)'
set key outside bottom center horizontal
do for [i = 1:panels] {
  run = word(panel_runs(i), 1)
  set title run
  plot for [c in 'x y z'] csv(run) using 't':(column('ee_' . c)) with lines lw 1.4 \
         title c, \
       for [c in 'x y z'] csv(run) using 't':(column('ee_' . c . '_des')) with lines dt 2 \
         lc 'black' title c . ' desired'
}
if (panels == 2) { unset multiplot }
