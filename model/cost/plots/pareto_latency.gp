# Error against latency in ns (cycles / Fmax) of every hardware
# configuration on each device; the Pareto front as a staircase.
load plotdir."/common.gp"
set multiplot layout 1,2 title "What accuracy costs in time: latency = cycles / Fmax (nextpnr-ice40)" font ",14"
set logscale y
set format y "%g"
set xlabel "latency (ns)"
set key top right
do for [e in "rel abs"] {
  if (e eq "rel") {
    set title "worst relative error where cos^n ≥ 0.56, n ≤ 1000"
    set ylabel "relative error"
  } else {
    set title "worst absolute error over cos in [0, 1]"
    set ylabel "absolute error"
  }
  plot datadir."/front_".e."_ns_hx8k.csv" using "x":"y" with steps lw 2 lc rgb hx dt 2 title "HX8K front", \
       datadir."/front_".e."_ns_up5k.csv" using "x":"y" with steps lw 2 lc rgb up dt 2 title "UP5K front", \
       datadir."/points_hx8k.csv" using "latency_ns":e with points pt 7 ps 1.6 lc rgb hx title "HX8K (LUT multipliers)", \
       datadir."/points_up5k.csv" using "latency_ns":e with points pt 5 ps 1.6 lc rgb up title "UP5K (SB\\_MAC16 DSPs)", \
       datadir."/points_pow_hx8k.csv" using "latency_ns":e with points pt 9 ps 1.8 lc rgb hx_pow title "HX8K, log2/exp2 pow unit", \
       datadir."/points_pow_up5k.csv" using "latency_ns":e with points pt 11 ps 1.8 lc rgb up_pow title "UP5K, log2/exp2 pow unit", \
       datadir."/front_".e."_ns_hx8k.csv" using "x":"y":"label" with labels offset char 0.7,0.6 left font ",9" tc rgb hx noenhanced notitle, \
       datadir."/front_".e."_ns_up5k.csv" using "x":"y":"label" with labels offset char -0.7,-0.7 right font ",9" tc rgb up noenhanced notitle
}
unset multiplot
