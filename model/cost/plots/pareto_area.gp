# Error against area in logic cells (LUT4 + flip-flop) on each device, the
# UP5K's DSP blocks in its labels; the Pareto front (on logic cells) as a
# staircase, its points labelled.
load plotdir."/common.gp"
set multiplot layout 1,2 title "What accuracy costs in area: iCE40 logic cells (UP5K: + SB\\_MAC16 DSPs)" font ",14"
set logscale xy
set format y "%g"
set xlabel "logic cells (ICESTORM\\_LC)"
set key top right
eval "set xrange ".xrange_lc
cost = "lc"
xcol = "lc"
up_title = "UP5K (DSPs in the labels)"
load plotdir."/pareto_panels.gp"
unset multiplot
