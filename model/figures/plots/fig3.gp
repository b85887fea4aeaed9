# Fig. 3: the worst relative error where cos^n x >= 0.56, for n in (1, 512],
# and below it how far the RTL's figure lies from the double model's.
load plotdir."/common.gp"
f = datadir."/fig3.csv"
set multiplot title "Fig. 3: worst relative error where cos^n x ≥ 0.56, n in (1, 512]" font ",14"
set lmargin 12
set rmargin 4
set xrange [0:520]

set size 1, 0.66
set origin 0, 0.32
set xlabel ""
set format x ""
set ylabel "worst relative error, %"
set yrange [0:4.5]
set key bottom right
set arrow 1 from 0, 4 to 520, 4 nohead dt 2 lc rgb "#555555"
set label 1 "the paper's claim: ≤ 4 %" at 20, 4.15
plot f skip 1 using 1:(100 * $2) with lines lw 2 lc rgb "#1f77b4" title "double model, exact a(n)", \
     f skip 1 every 4 using 1:(100 * $3) with points pt 6 ps 0.8 lc rgb "#2ca02c" title "RTL, every cos code (every 4th n shown)"

unset arrow 1
unset label 1
set size 1, 0.32
set origin 0, 0
set format x "%g"
set xlabel "n"
set ylabel "RTL − double, % points"
set yrange [-0.002:0.002]
set ytics 0.001
set key top right
plot f skip 1 using 1:(100 * ($3 - $2)) with impulses lc rgb "#2ca02c" title "output rounding, a's rounding, cos codes only"
unset multiplot
