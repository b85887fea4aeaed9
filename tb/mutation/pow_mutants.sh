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
[[ $count =~ ^[0-9]{1,3}$ ]] && [ "$count" -ge 1 ] && [ "$count" -le 255 ] ||
  die "--count: expected 1..255, got '$count'"
[[ $seed =~ ^[0-9]{1,9}$ ]] || die "--seed: expected a non-negative integer, got '$seed'"
command -v yosys >/dev/null || die "yosys not found in PATH"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
manifest=$root/rom/pow/$id.json
log2_hex=$root/rom/pow/${id}_log2.hex
exp2_hex=$root/rom/pow/${id}_exp2.hex
for f in "$manifest" "$log2_hex" "$exp2_hex"; do
  [ -r "$f" ] || die "cannot read $f (configurations: rom/pow/configs.txt)"
done
pathok() { [[ $1 =~ ^[A-Za-z0-9_./+-]+$ ]] || die "path '$1' has characters Yosys commands cannot take"; }
pathok "$root"
pathok "$out"
mkdir -p -- "$out" 2>/dev/null || die "cannot create the output directory '$out'"
out=$(cd -- "$out" && pwd)
pathok "$out"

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

ys() {
  if ! (cd "$root" && yosys -q -l "$tmp/$1.log" -s "$2" >/dev/null 2>&1); then
    msg=$(grep -m1 -E 'ERROR|rror:' "$tmp/$1.log" 2>/dev/null || true)
    die "Yosys failed ($1 step): ${msg:-see yosys -s $2}"
  fi
}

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

# As rtl_mutants.sh: key (mode cell port portbit ctrlbit), part, then the
# CSV's fields; an async $memrd's CLK and EN are no logic (dropped).
awk -v cells="$tmp/cells.tsv" '
  BEGIN { FS = "\t"; while ((getline l < cells) > 0) { split(l, f, "\t"); ty[f[1]] = f[2]; pt[f[1]] = f[3]; lc[f[1]] = f[4] } FS = " " }
  /^mutate / {
    mode = cell = port = wire = ""; pb = cb = wb = -1
    for (i = 2; i <= NF; i++) {
      if ($i == "-mode") mode = $(++i); else if ($i == "-cell") cell = $(++i)
      else if ($i == "-port") port = $(++i); else if ($i == "-portbit") pb = $(++i)
      else if ($i == "-ctrlbit") cb = $(++i); else if ($i == "-wire") wire = $(++i)
      else if ($i == "-wirebit") wb = $(++i); else if ($i == "-module" || $i == "-src") i++
    }
    if (!(cell in ty)) { print "unknown cell " cell > "/dev/stderr"; exit 1 }
    if (ty[cell] == "$memrd" && (port == "CLK" || port == "EN")) next
    print mode "|" cell "|" port "|" pb "|" cb "\t" pt[cell] "\t" mode "\t" ty[cell] "\t" lc[cell] "\t" cell "\t" port "\t" pb "\t" cb "\t" wire "\t" wb "\t" $0
  }' <"$tmp/all.lst" >"$tmp/all.tsv" || die "cannot parse the mutate list"
# mutate's order, but a slot is kept for every mutant a part still lacks (2 each).
awk -F'\t' -v n="$count" -v parts="$parts" '
  BEGIN { np = split(parts, P, " "); for (i = 1; i <= np; i++) need[P[i]] = 2; d = 2 * np; r = n }
  ($1 in seen) || !($2 in need) || r <= 0 { next }
  need[$2] == 0 && r <= d { next }
  { print; seen[$1] = 1; r--; if (need[$2] > 0) { need[$2]--; d-- } }
  END { for (p in need) if (need[p] > 0) { print "part " p ": fewer than 2 mutants" > "/dev/stderr"; exit 1 } }
' "$tmp/all.tsv" >"$tmp/chosen.tsv" 2>"$tmp/chosen.err" || die "$(cat "$tmp/chosen.err")"
total=$(wc -l <"$tmp/chosen.tsv")

# 3. Every mutant in one design, active when mutsel == its number (see
#    rtl_mutants.sh for splitnets and the absent opt_clean).
awk -F'\t' '{ line = $12; sub(/^mutate /, "mutate -ctrl mutsel 8 " NR " ", line); print line }' \
  "$tmp/chosen.tsv" >"$tmp/pow_mutants_$id.ys"
cat >"$tmp/apply.ys" <<EOF
read_rtlil $tmp/base.il
script $tmp/pow_mutants_$id.ys
rename brdf_pow brdf_pow_mutants
splitnets
check -assert
write_verilog -noattr $tmp/brdf_pow_mutants_$id.v
EOF
ys apply "$tmp/apply.ys"
net=$tmp/brdf_pow_mutants_$id.v
{
  echo '/* verilator lint_off UNUSEDSIGNAL */'
  echo '/* verilator lint_off DECLFILENAME */'
  cat "$net"
  echo '/* verilator lint_on DECLFILENAME */'
  echo '/* verilator lint_on UNUSEDSIGNAL */'
} >"$net.lint" && mv "$net.lint" "$net"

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
width() { awk -v p="$1" '$1 ~ /^(input|output)$/ && $NF == p ";" { print (NF == 3 ? $2 " " : "") }' "$net"; }
for p in clk_i rst_ni in_valid_i n_i cos_i out_valid_o spec_o range_err_o mutsel; do
  grep -q -E "^ *(input|output) (\[[0-9]+:0\] )?$p;" "$net" || die "netlist lacks port $p"
done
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
  input  wire $(width clk_i)clk_i,
  input  wire $(width rst_ni)rst_ni,
  input  wire $(width in_valid_i)in_valid_i,
  input  wire $(width n_i)n_i,
  input  wire $(width cos_i)cos_i,
  output wire $(width out_valid_o)out_valid_o,
  output wire $(width spec_o)spec_o,
  output wire $(width range_err_o)range_err_o
);
/* verilator lint_on UNUSEDPARAM */

\`ifdef VERILATOR
  import "DPI-C" function int brdf_mutant_select();
\`endif

  localparam integer Mutants = $total;

  if ($checks) begin : parameters_mismatch
    brdf_pow_${id}_has_only_the_parameters_of_$id u_error ();
  end

  reg $(width mutsel)mutsel = 8'd0;

  initial begin : select_mutant
    integer sel;
\`ifdef VERILATOR
    sel = brdf_mutant_select();
\`else
    if (!\$value\$plusargs("brdf_mutant=%d", sel)) sel = 0;
\`endif
    if (sel > Mutants) \$fatal(1, "BRDF_MUTANT = %0d: brdf_pow_$id.v has mutants 1 .. %0d", sel, Mutants);
    mutsel = sel[7:0];
  end

  brdf_pow_mutants mutants (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .in_valid_i  (in_valid_i),
    .n_i         (n_i),
    .cos_i       (cos_i),
    .mutsel      (mutsel),
    .out_valid_o (out_valid_o),
    .spec_o      (spec_o),
    .range_err_o (range_err_o)
  );

endmodule
/* verilator lint_on DECLFILENAME */

\`default_nettype wire
EOF

# 5. The CSV: one line per mutant, numbered as mutsel counts.
awk -F'\t' -v id="$id" '
  function q(s) { gsub(/"/, "\"\"", s); return "\"" s "\"" }
  BEGIN {
    print "id,part,kind,description,yosys_command"
    what["inv"] = "inverted"; what["const0"] = "stuck at 0"; what["const1"] = "stuck at 1"
    what["cnot0"] = "XNORed with bit"; what["cnot1"] = "XORed with bit"
  }
  {
    mode = $3; type = $4; loc = $5; cell = $6; port = $7; pb = $8; cb = $9; wire = $10; wb = $11
    dir = (port == "Y" || port == "Q" || (type == "$memrd" && port == "DATA")) ? "output" : "input"
    inst = ""
    if (sub(/^\$flatten\\/, "", cell)) { inst = substr(cell, 1, index(cell, ".$") - 1); gsub(/\\/, "", inst) }
    d = dir " " port "[" pb "] of " type " cell " (inst == "" ? "" : "in " inst " ") "at " loc " " what[mode]
    if (mode ~ /^cnot/) d = d " " port "[" cb "] of the same port"
    if (wire != "") d = d "; net " wire "[" wb "]"
    cmd = $12; sub(/^mutate /, "mutate -ctrl mutsel 8 " NR " ", cmd)
    printf "rtl_pow_%s_%02d,%s,%s,%s,%s\n", id, NR, $2, mode, q(d), q(cmd)
  }' "$tmp/chosen.tsv" >"$tmp/pow_mutants_$id.csv"
cp "$tmp/src.txt" "$tmp/pow_mutants_${id}_src.txt"

# 6. Complete: into place, the netlist last.
for f in pow_mutants_$id.ys pow_mutants_$id.csv pow_mutants_${id}_src.txt brdf_pow_$id.v brdf_pow_mutants_$id.v; do
  mv -f "$tmp/$f" "$out/$f"
done
echo "$prog: $id: $total mutants in $out/brdf_pow_mutants_$id.v" \
  "($(awk -F'\t' '{ c[$2]++ } END { for (p in c) printf "%s%s:%d", s++ ? " " : "", p, c[p] }' "$tmp/chosen.tsv"))"
