# A sweep's summary figure (`iac plot DIR` on a folder written by `iac sweep`): the RMS
# tracking error and the time each run reached against a dispersed key, one curve per
# combination of the other keys (cli/sweep_plot.h chooses them).
# Variables set by `iac plot` with gnuplot -e (strings unless noted):
#   data      the folder of the curves' files line-1.dat ... line-n.dat, each with a header
#             line `x rms_error_m end_time_s diverged "TITLE"` and one row per run:
#             x, RMS error (m), time reached (s), 1 if diverged, the x value as text
#   n         the number of curves (number)
#   xlabel    the dispersed key on the x axis; categorical: 1 if its values are not numbers
#   style     'linespoints' (a grid) or 'points' (other keys drawn at random)
#   duration  the base scenario's duration, s (number; 0 if unknown)
#   caption, output, format ('png' or 'svg')

set datafile columnheaders
if (format eq 'png') {
  set terminal pngcairo size 800, 900 enhanced font 'Sans,10' linewidth 1.2
} else {
  set terminal svg size 800, 900 enhanced dynamic font 'Sans,10' linewidth 1.2
}
set output output
set grid
set key below maxrows 4 width -4
curve(i) = sprintf('%s/line-%d.dat', data, i)
set multiplot layout 2, 1 title caption noenhanced
set xlabel xlabel noenhanced
if (categorical) { set xtics rotate by -30 }

set ylabel 'RMS tracking error (m)'
set logscale y
set format y '10^{%L}'
if (categorical) {
  plot for [i = 1:n] curve(i) using 1:2:xtic(5) with @style lw 1.5 pt 7 ps 0.9 \
         title columnheader(5) noenhanced, \
       for [i = 1:n] curve(i) using 1:($4 > 0 ? $2 : 1/0) with points pt 2 ps 2 lc 'black' \
         title (i == 1 ? 'diverged' : '')
} else {
  plot for [i = 1:n] curve(i) using 1:2 with @style lw 1.5 pt 7 ps 0.9 \
         title columnheader(5) noenhanced, \
       for [i = 1:n] curve(i) using 1:($4 > 0 ? $2 : 1/0) with points pt 2 ps 2 lc 'black' \
         title (i == 1 ? 'diverged' : '')
}

unset logscale y
set format y '%g'
set ylabel 'time reached: diverged at, or the duration (s)'
set yrange [0:*]
set offsets 0, 0, graph 0.05, 0
set key inside bottom left box opaque width 1 maxrows 1
if (categorical) {
  plot for [i = 1:n] curve(i) using 1:3:xtic(5) with @style lw 1.5 pt 7 ps 0.9 notitle, \
       (duration > 0 ? duration : 1/0) with lines dt 2 lc 'gray40' title 'duration'
} else {
  plot for [i = 1:n] curve(i) using 1:3 with @style lw 1.5 pt 7 ps 0.9 notitle, \
       (duration > 0 ? duration : 1/0) with lines dt 2 lc 'gray40' title 'duration'
}
unset multiplot
