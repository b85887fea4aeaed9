# Shared by the figure scripts, which brdf-figures and brdf-methods run with
# datadir (the CSV files), outfile (the PNG) and plotdir (this folder) set.
set terminal pngcairo size 1200,800 font "DejaVu Sans,11" linewidth 1.5
set output outfile
set datafile separator ","
set datafile missing NaN
set grid lc rgb "#dddddd"
set key box opaque
