# cmake -DSRC=<fig3.csv> -DOUT_DIR=<dir> -P make_bad_csv.cmake
# Writes doctored copies of a good fig3.csv: one RTL value changed (line
# 101, n = 100), the header renamed, the last rows cut.
file(READ ${SRC} text)
string(REPLACE "\n" ";" lines "${text}")
list(LENGTH lines count)
file(MAKE_DIRECTORY ${OUT_DIR})

list(GET lines 100 row)
string(REGEX REPLACE ",[^,]*$" ",0.5" row "${row}")
set(wrong ${lines})
list(REMOVE_AT wrong 100)
list(INSERT wrong 100 "${row}")
string(REPLACE ";" "\n" out "${wrong}")
file(WRITE ${OUT_DIR}/wrong_value.csv "${out}")

set(header ${lines})
list(REMOVE_AT header 0)
list(INSERT header 0 "n,max_rel_err_double,max_rel_err_golden")
string(REPLACE ";" "\n" out "${header}")
file(WRITE ${OUT_DIR}/wrong_header.csv "${out}")

list(SUBLIST lines 0 200 short)
string(REPLACE ";" "\n" out "${short}")
file(WRITE ${OUT_DIR}/short.csv "${out}\n")
