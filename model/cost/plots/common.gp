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
