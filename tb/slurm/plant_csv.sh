#!/usr/bin/env bash
# plant_csv.sh SWEEP_CSV OUTDIR: doctored copies of a sweep.csv for the tests
# of scripts/compare-sweep (tb/slurm/CMakeLists.txt):
#
#   timings.csv   every timing column of every row changed: still the same figures
#   figure.csv    the first row's up5k_fmax_mhz one MHz higher: differs
#   short.csv     the second line one field short: bad input
#   not_csv.csv   not a sweep.csv: bad input
set -euo pipefail
src=$1
out=$2
mkdir -p "${out}"
# Column COLUMN of FILE's header, 1-based.
column() { awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) print i; exit }' "$1"; }
fmax=$(column "${src}" up5k_fmax_mhz)
[ -n "${fmax}" ] || { echo "plant_csv: ${src}: no column up5k_fmax_mhz" >&2; exit 2; }
cols=""
for name in sw_fixed_ns sw_double_ns sw_ref_pow_ns verilator_cycles_per_s golden_samples_per_s; do
  c=$(column "${src}" "${name}")
  [ -n "${c}" ] || { echo "plant_csv: ${src}: no column ${name}" >&2; exit 2; }
  cols="${cols} ${c}"
done
awk -F, -v OFS=, -v cols="${cols}" 'BEGIN { n = split(cols, c, " ") }
  NR > 1 { for (i = 1; i <= n; i++) $c[i] = ($c[i] == "" ? "1" : $c[i] * 3 + 1) } { print }' \
  "${src}" >"${out}/timings.csv"
awk -F, -v OFS=, -v c="${fmax}" 'NR == 2 { $c = $c + 1 } { print }' "${src}" >"${out}/figure.csv"
awk -F, -v OFS=, 'NR == 2 { NF = NF - 1 } { print }' "${src}" >"${out}/short.csv"
printf 'config,rel\npaper,0.03\n' >"${out}/not_csv.csv"
