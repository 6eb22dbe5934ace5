# A sweep's map (`iac plot DIR` when two numeric keys are dispersed): the RMS tracking error
# over both keys, colour on a log scale, one panel per combination of the other keys;
# diverged runs crossed.
# Variables set by `iac plot` with gnuplot -e (strings unless noted):
#   data      the folder of map-1.dat ... map-n.dat, each with a header line
#             `x y rms_error_m end_time_s diverged "TITLE"` and one row per run
#   n         the number of panels (number)
#   xlabel, ylabel  the two keys
#   duration  (unused here), caption, output, format ('png' or 'svg')

set datafile columnheaders
columns = (n > 1 ? 2 : 1)
rows = (n + columns - 1) / columns
if (format eq 'png') {
  set terminal pngcairo size 560 * columns, 460 * rows enhanced font 'Sans,10' linewidth 1.2
} else {
  set terminal svg size 560 * columns, 460 * rows enhanced dynamic font 'Sans,10' linewidth 1.2
}
set output output
set key below noenhanced
set xlabel xlabel noenhanced
set ylabel ylabel noenhanced
set cblabel 'log_{10} RMS tracking error (m)'
set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
panel(i) = sprintf('%s/map-%d.dat', data, i)
set multiplot layout rows, columns title caption
do for [i = 1:n] {
  plot panel(i) using 1:2:(log10($3)) with points pt 5 ps 3 palette title columnheader(6), \
       panel(i) using 1:($5 > 0 ? $2 : 1/0) with points pt 2 ps 2 lc 'black' notitle
}
unset multiplot
