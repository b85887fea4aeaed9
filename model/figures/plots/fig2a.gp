# Fig. 2a: cos^n x against the quadratic a cos^2 x + (1 - a) cos x, and the RTL.
load plotdir."/common.gp"
f = datadir."/fig2a.csv"
set multiplot layout 2,2 title "Fig. 2a: cos^n x and the quadratic a(n) cos^2 x + (1 − a(n)) cos x" font ",14"
set xlabel "x, rad"
set ylabel "value"
set yrange [-0.02:1.05]
set key top right
do for [nn in "2 10 100 1000"] {
  N = nn + 0
  set title sprintf("n = %d", N)
  plot f skip 1 using 2:($1 == N ? $4 : NaN) with lines lw 2 lc rgb "#1f77b4" title "cos^n x", \
       f skip 1 using 2:($1 == N ? $5 : NaN) with lines lw 2 dt 2 lc rgb "#d62728" title "quadratic (double)", \
       f skip 1 every 8 using 2:($1 == N ? $6 : NaN) with points pt 6 ps 0.8 lc rgb "#2ca02c" title "RTL output"
}
unset multiplot
