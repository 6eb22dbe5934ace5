# Shared setup of the `iac plot` figures; every figure script loads it first.
# Variables set by `iac plot` with gnuplot -e (all strings unless noted):
#   dir      the run directory holding NAME.csv (written by `iac run --out dir`)
#   scripts  this folder
#   output   the file to write; format: 'png' (pngcairo) or 'svg'
#   figure   the figure's name; caption: its title
#   left     the runs of the first panel (paper law), space-separated
#   right    the runs of the second panel (extended law), '' for a single panel
#   cx, cy, r  the obstacle disc: centre and radius, m (numbers)
#   release  the payload release time of fig7/fig8, s (number)
# The CSV columns are read by header name (t, ee_x, ee_y, ... see `iac run`).

set datafile separator ','
set datafile columnheaders
panels = (right eq '' ? 1 : 2)
width = 600 * panels
height = 500
if (format eq 'png') {
  set terminal pngcairo size width, height enhanced font 'Sans,10' linewidth 1.2
} else {
  set terminal svg size width, height enhanced dynamic font 'Sans,10' linewidth 1.2
}
set output output
set grid
set key top left box opaque
csv(run) = dir . '/' . run . '.csv'
panel_runs(i) = (i == 1 ? left : right)
panel_law(i) = (i == 1 ? 'paper law, eqs. (49-51)' : 'extended law')
if (panels == 2) {
  set multiplot layout 1, 2 title caption
} else {
  set title caption
}
