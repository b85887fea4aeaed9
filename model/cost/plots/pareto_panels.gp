# The two panels of a Pareto plot (rel, then abs error against one cost on
# each device), loaded by pareto_latency.gp, pareto_area.gp and
# pareto_throughput.gp after their axes are set, with
#   cost      the cost's name in the front files: "ns", "lc" or "mps"
#   xcol      its column in the points files
#   up_title  the UP5K points' title
# The front is drawn as a staircase through its points, cheapest first (for
# throughput, the highest first), its points labelled.
do for [e in "rel abs"] {
  if (e eq "rel") {
    set title "worst relative error where cos^n ≥ 0.56, n ≤ 1000"
    set ylabel "relative error"
    eval "set yrange ".yrange_rel
  } else {
    set title "worst absolute error over cos in [0, 1]"
    set ylabel "absolute error"
    eval "set yrange ".yrange_abs
  }
  f_hx8k = "front_".e."_".cost."_hx8k.csv"
  f_up5k = "front_".e."_".cost."_up5k.csv"
  pt_hx8k = "points_hx8k.csv"
  pt_up5k = "points_up5k.csv"
  pw_hx8k = "points_pow_hx8k.csv"
  pw_up5k = "points_pow_up5k.csv"
  sg_hx8k = "points_seg_hx8k.csv"
  sg_up5k = "points_seg_up5k.csv"
  eval plot_of( \
    add(f_hx8k, 'datadir."/".f_hx8k using "x":"y" with steps lw 2 lc rgb hx dt 2 title "HX8K front"') . \
    add(f_up5k, 'datadir."/".f_up5k using "x":"y" with steps lw 2 lc rgb up dt 2 title "UP5K front"') . \
    add(pt_hx8k, 'datadir."/".pt_hx8k using xcol:e with points pt 7 ps 1.6 lc rgb hx title "HX8K (LUT multipliers)"') . \
    add(pt_up5k, 'datadir."/".pt_up5k using xcol:e with points pt 5 ps 1.6 lc rgb up title up_title') . \
    add(pw_hx8k, 'datadir."/".pw_hx8k using xcol:e with points pt 9 ps 1.8 lc rgb hx_pow title "HX8K, log2/exp2 pow unit"') . \
    add(pw_up5k, 'datadir."/".pw_up5k using xcol:e with points pt 11 ps 1.8 lc rgb up_pow title "UP5K, log2/exp2 pow unit"') . \
    add(sg_hx8k, 'datadir."/".sg_hx8k using xcol:e with points pt 13 ps 2.0 lc rgb hx_seg title "HX8K, segmented quadratic"') . \
    add(sg_up5k, 'datadir."/".sg_up5k using xcol:e with points pt 13 ps 2.0 lc rgb up_seg title "UP5K, segmented quadratic"') . \
    add(f_hx8k, 'datadir."/".f_hx8k using "x":"y":"label" with labels offset char 0.7,0.6 left font ",9" tc rgb hx noenhanced notitle') . \
    add(f_up5k, 'datadir."/".f_up5k using "x":"y":"label" with labels offset char -0.7,-0.7 right font ",9" tc rgb up noenhanced notitle'))
}
