# What k squaring stages give, per n: worst relative error above 0.56 and
# worst absolute error, fixed point (bit-exact golden) and double.
load plotdir."/common.gp"
f = datadir."/squarings.csv"
set multiplot layout 1,2 title "The quadratic with k squarings (a and j ≤ k fitted per n)" font ",14"
set logscale x
set xrange [1:1000]
set xlabel "n"
set key top left
set title "worst relative error where cos^n ≥ 0.56"
set ylabel "%"
set yrange [0:3.5]
set arrow 1 from 1, 0.5 to 1000, 0.5 nohead dt 3 lc rgb "#555555"
set label 1 "0.5 %" at 1.2, 0.6
plot for [k=0:3] f skip 1 using 1:(100 * column(7 + 8 * k)) with lines lw 2 title sprintf("k = %d, fixed point", k), \
     for [k=0:3] f skip 1 using 1:(100 * column(5 + 8 * k)) with lines dt 2 lc rgb "#333333" notitle
unset arrow 1
unset label 1
set title "worst absolute error over cos in [0, 1]"
set ylabel "absolute error"
set yrange [0:0.3]
plot for [k=0:3] f skip 1 using 1:(column(8 + 8 * k)) with lines lw 2 title sprintf("k = %d, fixed point", k), \
     for [k=0:3] f skip 1 using 1:(column(6 + 8 * k)) with lines dt 2 lc rgb "#333333" title (k == 0 ? "double (dashed)" : "")
unset multiplot
