# The input-precision hard case: the fraction bits of cos a largest n needs
# (exact at the codes, and the first-order ceil(log2(n / x))), and the
# relative step of t^n per input LSB against n, with the RTL's own steps.
load plotdir."/common.gp"
f = datadir."/precision.csv"
set multiplot layout 1,2 title "How many cos fraction bits a largest n needs" font ",14"
set logscale x
set xrange [2:1000]
set xlabel "largest n"
set title "fraction bits so that one input LSB moves cos^n by at most x near the highlight"
set ylabel "cos fraction bits"
set key top left
set ytics 1
plot f using "n":"bits_step_1pct_exact" with steps lw 2 lc rgb "#1b9e77" title "x = 1 %", \
     f using "n":"bits_step_0.5pct_exact" with steps lw 2 lc rgb "#d95f02" title "x = 0.5 %", \
     f using "n":"bits_step_0.1pct_exact" with steps lw 2 lc rgb "#7570b3" title "x = 0.1 %", \
     f using "n":(log($1 / 0.01) / log(2)) with lines dt 2 lc rgb "#1b9e77" title "log2(n / x), first order", \
     f using "n":(log($1 / 0.005) / log(2)) with lines dt 2 lc rgb "#d95f02" notitle, \
     f using "n":(log($1 / 0.001) / log(2)) with lines dt 2 lc rgb "#7570b3" notitle, \
     16 with lines lc rgb "#555555" dt 3 title "SQ1.16 (the paper's input)"
set title "relative step of cos^n per input LSB where cos^n ≥ 0.56"
set ylabel "step per LSB"
set logscale y
set format y "%g"
set ytics auto
set key top left
fracs = "12 14 16 18 20"
colors = "#7570b3 #1b9e77 #56b4e9 #e69f00 #cc79a7"
r = datadir."/rtl_steps.csv"
# The RTL's steps of each f that rtl_fracs (plot_vars.gp) names, the first
# titled for all.
rtl = ""
do for [i=1:5] {
  if (strstrt(rtl_fracs, " ".word(fracs, i)." ") > 0) {
    rtl = rtl.sprintf(', r using "n":(column("cos_frac") == %s ? column("step") : NaN) with points pt 7 ps 1.5 lc rgb "%s" title "%s"', \
                      word(fracs, i), word(colors, i), \
                      rtl eq "" ? "the RTL's output, k = 0 (same colours)" : "")
  }
}
eval 'plot for [i=1:5] f using "n":"step_f".word(fracs, i)."_exact" with lines lw 2 lc rgb word(colors, i) '. \
       'title "f = ".word(fracs, i).", cos^n"'.rtl. \
     ', 0.01 with lines dt 3 lc rgb "#1b9e77" title "1 %", '. \
     '0.005 with lines dt 3 lc rgb "#d95f02" title "0.5 %"'
unset multiplot
