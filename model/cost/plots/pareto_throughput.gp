# Error against throughput, millions of results per second (= Fmax: one
# result per clock), on each device; the Pareto front as a staircase, from
# the highest throughput down.
load plotdir."/common.gp"
set multiplot layout 1,2 title "What accuracy costs in throughput: results per second = Fmax (nextpnr-ice40)" font ",14"
set logscale y
set format y "%g"
set xlabel "throughput (millions of results per second)"
set key top left
eval "set xrange ".xrange_mps
cost = "mps"
xcol = "throughput_mps"
up_title = "UP5K (SB\\_MAC16 DSPs)"
load plotdir."/pareto_panels.gp"
unset multiplot
