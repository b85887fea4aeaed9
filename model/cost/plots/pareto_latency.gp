# Error against latency in ns (cycles / Fmax) of every hardware
# configuration on each device; the Pareto front as a staircase.
load plotdir."/common.gp"
set multiplot layout 1,2 title "What accuracy costs in time: latency = cycles / Fmax (nextpnr-ice40)" font ",14"
set logscale y
set format y "%g"
set xlabel "latency (ns)"
set key top right
eval "set xrange ".xrange_ns
cost = "ns"
xcol = "latency_ns"
up_title = "UP5K (SB\\_MAC16 DSPs)"
load plotdir."/pareto_panels.gp"
unset multiplot
