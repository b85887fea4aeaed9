#!/usr/bin/env bash
# RTL mutants of the log2/exp2 pow unit (rtl/brdf_pow.v, docs/pow.md) from
# Yosys's own `mutate` pass, as tb/mutation/rtl_mutants.sh draws those of
# brdf_block: every mutant of one configuration in ONE netlist,
# brdf_pow_mutants, whose mutsel input picks the mutant (0 = the unmutated
# design), with the configuration's parameters (rom/pow/ID.json,
# rtl_parameters) and its two tables (rom/pow/ID_log2.hex, ID_exp2.hex)
# baked in. The wrapper brdf_pow_ID.v, module brdf_pow_ID, has brdf_pow's
# ports and parameters and takes mutsel from the DPI function
# brdf_mutant_select() (tb/mutation/mutant_select.cpp, BRDF_MUTANT).
#
#   tb/mutation/pow_mutants.sh --config ID --count N --seed S --out DIR
#
# Writes to DIR:
#   brdf_pow_mutants_ID.v  the netlist with all mutants (write_verilog -noattr)
#   brdf_pow_ID.v          the wrapper: module brdf_pow_ID, brdf_pow's ports
#   pow_mutants_ID.ys      the mutate commands applied, one per mutant
#   pow_mutants_ID.csv     id,part,kind,description,yosys_command
#   pow_mutants_ID_src.txt the src tags of the design (mutate -s)
#
# The parts: rg1, rg2 (the block's input registers), norm, log2 (LOG2 but
# its ROM and interpolator), exp2 (EXP2 but those and OUT), rom (both
# tables' ROMs), interp (both interpolators), mul (MUL and RND, brdf_pow.v's
# p_d and p_half), out (EXP2's final shift, rounding and live gate) and top
# (brdf_pow's own registers, n's map, the valid and range flags). Every part
# is given at least 2 mutants; the total stays N (at least 2 per part).
set -euo pipefail

prog=pow_mutants.sh
die() { echo "$prog: $*" >&2; exit 1; }
source "$(dirname "${BASH_SOURCE[0]}")/yosys_mutants.sh"
usage() { die "usage: $prog --config ID --count N --seed S --out DIR"; }

id='' count='' seed='' out=''
while [ $# -gt 0 ]; do
  case $1 in
    --config|--count|--seed|--out)
      [ $# -ge 2 ] || usage
      case $1 in
        --config) id=$2 ;; --count) count=$2 ;; --seed) seed=$2 ;; --out) out=$2 ;;
      esac
      shift 2 ;;
    -h|--help) echo "usage: $prog --config ID --count N --seed S --out DIR"; exit 0 ;;
    *) die "unknown argument '$1' (usage: --config ID --count N --seed S --out DIR)" ;;
  esac
done
[ -n "$id" ] && [ -n "$count" ] && [ -n "$seed" ] && [ -n "$out" ] || usage
[[ $id =~ ^[A-Za-z0-9_]+$ ]] || die "--config: expected a configuration id, got '$id'"
mutants_check_count_seed "$count" "$seed"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
manifest=$root/rom/pow/$id.json
log2_hex=$root/rom/pow/${id}_log2.hex
exp2_hex=$root/rom/pow/${id}_exp2.hex
for f in "$manifest" "$log2_hex" "$exp2_hex"; do
  [ -r "$f" ] || die "cannot read $f (configurations: rom/pow/configs.txt)"
done
mutants_out_dir

# The rtl_parameters of the manifest: "Name": value lines, as -set pairs.
params=$(awk '
  /"rtl_parameters" *: *\{/ { on = 1; next }
  on && /\}/ { exit }
  on { gsub(/[",]/, ""); sub(/:/, ""); if (NF == 2 && $1 ~ /^[A-Za-z0-9]+$/ && $2 ~ /^[0-9]+$/) printf "%s %s ", $1, $2 }
' "$manifest")
[ -n "$params" ] || die "$manifest: no rtl_parameters"
set_args='' ; set -- $params
while [ $# -ge 2 ]; do set_args="$set_args -set $1 $2"; shift 2; done

tmp=$(mktemp -d "$out/.pow_mutants_$id.XXXXXX") || die "cannot create a temporary directory in $out"
trap 'rm -rf "$tmp"' EXIT

# 1. The design as it is mutated: the files of rtl/brdf_pow.f, elaborated
#    with the configuration's parameters and tables, flattened, nothing
#    optimised but unused wires and cells.
sources=$(cd "$root" && grep -E '^rtl/[A-Za-z0-9_]+\.v$' rtl/brdf_pow.f | paste -sd ' ')
[ -n "$sources" ] || die "rtl/brdf_pow.f lists no sources"
cat >"$tmp/prepare.ys" <<EOF
read_verilog -DSYNTHESIS -I rtl $sources
chparam$set_args -set Log2File "$log2_hex" -set Exp2File "$exp2_hex" brdf_pow
hierarchy -check -top brdf_pow
proc
flatten
opt_clean
check -assert
write_rtlil $tmp/base.il
EOF
ys prepare "$tmp/prepare.ys"

# The source lines of the parts that share a file with another: MUL and RND
# in brdf_pow.v, OUT in brdf_pow_exp2.v.
lines_of() { grep -n -E "$2" "$root/rtl/$1" | cut -d: -f1 | paste -sd ' '; }
mul_lines=$(lines_of brdf_pow.v '^ *wire \[P_W-1:0\] p_(d|half) =')
out_lines=$(lines_of brdf_pow_exp2.v '(shifted|rounded) =|spec_d = ')
[ -n "$mul_lines" ] && [ -n "$out_lines" ] || die "cannot find MUL's or OUT's lines in the RTL"

# Cell table: name, type, part, source location (the innermost file's line).
awk -v mul="$mul_lines" -v outl="$out_lines" '
  BEGIN { n = split(mul, a, " "); for (i = 1; i <= n; i++) ml[a[i]] = 1
          n = split(outl, a, " "); for (i = 1; i <= n; i++) ol[a[i]] = 1 }
  $1 == "attribute" && $2 == "\\src" { src = $3; gsub(/"/, "", src); next }
  $1 == "cell" {
    name = $3; sub(/^\\/, "", name)
    n = split(src, tag, "|"); delete has; delete line
    for (i = 1; i <= n; i++) {
      f = tag[i]; sub(/:.*/, "", f); sub(/.*\//, "", f); sub(/^brdf_/, "", f); sub(/\.v$/, "", f)
      l = tag[i]; sub(/^[^:]*:/, "", l); sub(/\..*/, "", l)
      has[f] = 1; line[f] = l
    }
    if ("pow_interp" in has) { part = "interp"; f = "pow_interp" }
    else if ("prom" in has) { part = "rom"; f = "prom" }
    else if ("pow_norm" in has) { part = "norm"; f = "pow_norm" }
    else if ("rg1" in has) { part = "rg1"; f = "rg1" }
    else if ("rg2" in has) { part = "rg2"; f = "rg2" }
    else if ("pow_log2" in has) { part = "log2"; f = "pow_log2" }
    else if ("pow_exp2" in has) { f = "pow_exp2"; part = (line[f] in ol) ? "out" : "exp2" }
    else { f = "pow"; part = (line[f] in ml) ? "mul" : "top" }
    print name "\t" $2 "\t" part "\t" "brdf_" f ".v:" line[f]
  }
  $1 != "attribute" { src = "" }
' "$tmp/base.il" >"$tmp/cells.tsv"

parts="rg1 rg2 norm log2 interp rom mul exp2 out top"
for p in $parts; do
  awk -F'\t' -v p="$p" '$3 == p { f = 1 } END { exit !f }' "$tmp/cells.tsv" || die "no cells of part $p in the design (cells.tsv)"
done

# 2. One long list in mutate's order (its spread over src tags and wires);
#    the parts are taken from it. $meminit's ports must stay constant.
cat >"$tmp/list.ys" <<EOF
read_rtlil $tmp/base.il
mutate -list $((count * 30)) -seed $seed -o $tmp/all.lst -s $tmp/src.txt * t:\$meminit* %d
EOF
ys list "$tmp/list.ys"

mutants_parse <"$tmp/all.lst" >"$tmp/all.tsv" || die "cannot parse the mutate list"
# mutate's order, a slot kept for every mutant a part still lacks (2 each).
mutants_choose "$count" "$parts"

# 3. Every mutant in one design, active when mutsel == its number.
mutants_apply brdf_pow pow_mutants_$id.ys brdf_pow_mutants_$id.v
net=$tmp/brdf_pow_mutants_$id.v

# Both tables must be in the netlist word for word (Yosys writes a word in
# hex or decimal; compared as numbers, exact below 2^53).
for t in log2 exp2; do
  hex=$root/rom/pow/${id}_$t.hex
  awk -v t="$t" '
    function hexval(s,   i, v) { v = 0; s = tolower(s)
      for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
      return v }
    FILENAME == ARGV[1] { img[n++] = hexval($1); next }
    $0 ~ t "\\.rom\\.(g_file\\.)?mem \\[[0-9]+\\] = " {
      a = $0; sub(/.*mem \[/, "", a); sub(/\].*/, "", a)
      v = $0; sub(/.*= [0-9]+'"'"'/, "", v); sub(/;.*/, "", v)
      got[a] = substr(v, 1, 1) == "h" ? hexval(substr(v, 2)) : substr(v, 2) + 0; m++
    }
    END {
      if (m != n) { print t ": netlist has " m + 0 " words, the table " n; exit 1 }
      for (i = 0; i < n; i++) if (got[i] != img[i]) { print t ": word " i " differs from the table"; exit 1 }
    }' "$hex" "$net" >"$tmp/rom.chk" || die "table check failed: $(cat "$tmp/rom.chk")"
done

# 4. The wrapper, with the netlist's own port widths and brdf_pow's parameters.
mutants_check_ports
checks='' plist=''
set -- $params
while [ $# -ge 2 ]; do
  plist="$plist  parameter integer $1 = $2,
"
  checks="$checks${checks:+ || }$1 != $2"
  shift 2
done
cat >"$tmp/brdf_pow_$id.v" <<EOF
// Generated by tb/mutation/pow_mutants.sh --config $id --count $count --seed $seed:
// brdf_pow of configuration $id with its $total Yosys mutants
// (pow_mutants_$id.csv) baked in, and its tables. The mutant is BRDF_MUTANT,
// read once through DPI (tb/mutation/mutant_select.cpp), or +brdf_mutant=N
// under Icarus; 0 is the unmutated design.
\`default_nettype none

/* verilator lint_off DECLFILENAME */
/* verilator lint_off UNUSEDPARAM */
module brdf_pow_$id #(
  // brdf_pow's parameters: those of $id, or elaboration stops. The
  // tables are in the netlist; files given here are ignored.
  parameter integer NW = 10,
  parameter integer CosW = 18,
  parameter integer OutW = 17,
$plist  parameter         Log2File = "",
  parameter         Exp2File = ""
) (
EOF
mutants_ports >>"$tmp/brdf_pow_$id.v"
cat >>"$tmp/brdf_pow_$id.v" <<EOF
);
/* verilator lint_on UNUSEDPARAM */

\`ifdef VERILATOR
  import "DPI-C" function int brdf_mutant_select();
\`endif

  localparam integer Mutants = $total;

  if ($checks) begin : parameters_mismatch
    brdf_pow_${id}_has_only_the_parameters_of_$id u_error ();
  end

EOF
mutants_select_and_instance brdf_pow "brdf_pow_$id.v" >>"$tmp/brdf_pow_$id.v"

# 5. The CSV: one line per mutant, numbered as mutsel counts.
mutants_csv "rtl_pow_$id" "pow_mutants_$id.csv"
cp "$tmp/src.txt" "$tmp/pow_mutants_${id}_src.txt"

# 6. Complete: into place, the netlist last.
mutants_finish "$id" pow_mutants_$id.ys pow_mutants_$id.csv pow_mutants_${id}_src.txt \
  brdf_pow_$id.v brdf_pow_mutants_$id.v
