# The spectral radius rho(G) of the eq. (51) spacecraft-acceleration loop gain vs time for
# the runs of `left` (fig4, fig8): the sampled loop is stable while rho(G) < 1 (dotted).
load scripts . '/common.gp'
set xlabel 't (s)'
set ylabel 'rho(G) (1)'
set key top right
set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 3 lc rgb 'red'
plot for [run in left] csv(run) using 't':'rho_G' with lines lw 1.5 title run
