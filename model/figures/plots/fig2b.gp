# Fig. 2b: the relative error of the quadratic, (approx - cos^n x) / cos^n x.
load plotdir."/common.gp"
f = datadir."/fig2b.csv"
set multiplot layout 2,2 title "Fig. 2b: relative error of the quadratic, (approx − cos^n x) / cos^n x" font ",14"
set xlabel "x, rad"
set ylabel "relative error, %"
set key bottom left
set yrange [-105:10]
do for [nn in "2 10 100 1000"] {
  N = nn + 0
  x56 = acos(0.56 ** (1.0 / N))
  set title sprintf("n = %d   (cos^n x ≥ 0.56 left of the dotted line)", N)
  set arrow 1 from x56, graph 0 to x56, graph 1 nohead dt 3 lc rgb "#555555"
  plot f skip 1 using 2:($1 == N ? 100 * $3 : NaN) with lines lw 2 lc rgb "#d62728" title "quadratic (double)", \
       f skip 1 every 8 using 2:($1 == N ? 100 * $4 : NaN) with points pt 6 ps 0.8 lc rgb "#2ca02c" title "RTL output"
}
unset multiplot
