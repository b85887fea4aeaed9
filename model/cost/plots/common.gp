# Shared by the cost sweep's plots, which brdf-cost report runs with datadir
# (the CSV files), outfile (the PNG) and plotdir (this folder) set.
set terminal pngcairo size 1400,700 font "DejaVu Sans,11" linewidth 1.5
set output outfile
set datafile separator ","
set datafile missing NaN
set datafile columnheaders
set grid lc rgb "#dddddd"
set key box opaque
hx = "#d95f02"
up = "#1b9e77"
# The log2/exp2 pow unit's points, beside the block's on each device.
hx_pow = "#7570b3"
up_pow = "#e7298a"
# The segmented quadratic's, a third family.
hx_seg = "#a6761d"
up_seg = "#e6ab02"
# datadir/plot_vars.gp, written with the CSV files, names the files that
# hold points (series) and the ranges of the axes where all points have one
# value (xrange_ns, xrange_lc, yrange_rel, yrange_abs; "[*:*]" otherwise),
# and the cos fraction bits of the RTL's own steps (rtl_fracs). A plot is a
# string of elements, each added only when its file holds points (gnuplot
# reads the file of an element even in an empty iteration), then eval'd:
# gnuplot then meets no file without points and no empty range to warn of.
load datadir."/plot_vars.gp"
has(file) = strstrt(series, " ".file." ") > 0
# ", element" when file holds points, else nothing; plot_of() drops the
# first ", ".
add(file, element) = has(file) ? ", ".element : ""
plot_of(elements) = "plot ".elements[3:]
