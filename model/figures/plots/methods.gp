# Every method in fixed point over every cos code, per n: worst relative
# error above 0.56 and worst absolute error. The methods with a fixed k
# (Lyon k = 1..3, [4] k = 2, 4, 8) are in the CSV; the plot shows k per n.
load plotdir."/common.gp"
f = datadir."/methods_per_n.csv"
set datafile columnheaders
ids = "paper squarings_k1 squarings_k2 squarings_k3 pow exp2_log2 schlick lyon_per_n ref4_per_n table256"
names = "'quadratic (paper)' '+ 1 squaring' '+ 2 squarings' '+ 3 squarings' 'exact pow' 'exp2(n log2 t)' 'Schlick' 'Lyon, k per n' '[4], k per n' 'table 256 + lerp'"
colors = "#7b3294 #1b9e77 #2b83ba #fdae61 #888888 #00798c #d7191c #8c510a #e7298a #000000"
dashes = "1 1 1 1 2 4 1 1 1 1"
set multiplot layout 1,2 title "Every method in fixed point (UQ1.16 in and out), every cos code" font ",14"
set logscale xy
set xrange [1:1000]
set format y "10^{%T}"
set xlabel "n"
set key outside bottom center horizontal maxrows 4 font ",10" width -2 spacing 1.1
set bmargin 9
pos(v) = v > 0 ? v : NaN
set title "worst relative error where cos^n ≥ 0.56"
set ylabel "relative error"
set yrange [1e-6:1]
plot for [i=1:words(ids)] f using 1:(pos(column(word(ids, i)."_rel_fixed"))) with lines lw 2 \
     lc rgb word(colors, i) dashtype int(word(dashes, i)) title word(names, i) noenhanced
set title "worst absolute error over cos in [0, 1]"
set ylabel "absolute error"
plot for [i=1:words(ids)] f using 1:(pos(column(word(ids, i)."_abs_fixed"))) with lines lw 2 \
     lc rgb word(colors, i) dashtype int(word(dashes, i)) title word(names, i) noenhanced
unset multiplot
