#!/usr/bin/env bash
# RTL mutants of brdf_block from Yosys's own `mutate` pass: every mutant of
# one Squarings in ONE netlist, brdf_block_mutants, whose mutsel input picks
# the mutant (0 = the unmutated design). The wrapper brdf_block_kK.v has the
# original ports and takes mutsel from the DPI function brdf_mutant_select()
# (tb/mutation/mutant_select.cpp, environment variable BRDF_MUTANT).
#
#   tb/mutation/rtl_mutants.sh --squarings K --count N --seed S --out DIR
#
# Writes to DIR (K = 0 .. 3):
#   brdf_block_mutants_kK.v  the netlist with all mutants (write_verilog -noattr)
#   brdf_block_kK.v          the wrapper: module brdf_block, original ports
#   mutants_kK.ys            the mutate commands applied, one per mutant
#   mutants_kK.csv           id,part,kind,description,yosys_command
#   mutants_kK_src.txt       the src tags of the design (mutate -s)
#
# `mutate -list N` spreads the mutants over src tags and wires, not over the
# parts of the block, so every part (source file under brdf_block) is given
# at least 2, from a `mutate -list` of its own cells when the design-wide
# list has fewer; the total stays N (at least 2 per part).
set -euo pipefail

prog=rtl_mutants.sh
die() { echo "$prog: $*" >&2; exit 1; }
usage() { die "usage: $prog --squarings 0..3 --count N --seed S --out DIR"; }

k='' count='' seed='' out=''
while [ $# -gt 0 ]; do
  case $1 in
    --squarings|--count|--seed|--out)
      [ $# -ge 2 ] || usage
      case $1 in
        --squarings) k=$2 ;; --count) count=$2 ;; --seed) seed=$2 ;; --out) out=$2 ;;
      esac
      shift 2 ;;
    -h|--help) echo "usage: $prog --squarings 0..3 --count N --seed S --out DIR"; exit 0 ;;
    *) die "unknown argument '$1' (usage: --squarings 0..3 --count N --seed S --out DIR)" ;;
  esac
done
[ -n "$k" ] && [ -n "$count" ] && [ -n "$seed" ] && [ -n "$out" ] || usage
[[ $k =~ ^[0-3]$ ]] || die "--squarings: expected 0..3, got '$k'"
# mutsel is 8 bits wide, 0 the unmutated design.
[[ $count =~ ^[0-9]{1,3}$ ]] && [ "$count" -ge 1 ] && [ "$count" -le 255 ] ||
  die "--count: expected 1..255, got '$count'"
[[ $seed =~ ^[0-9]{1,9}$ ]] || die "--seed: expected a non-negative integer, got '$seed'"
command -v yosys >/dev/null || die "yosys not found in PATH"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
image=a_coeffs.hex
[ "$k" -eq 0 ] || image=a_coeffs_k$k.hex
prom=$root/rom/$image
[ -r "$prom" ] || die "cannot read the PROM image $prom"
# The paths go into Yosys command lines unquoted.
pathok() { [[ $1 =~ ^[A-Za-z0-9_./+-]+$ ]] || die "path '$1' has characters Yosys commands cannot take"; }
pathok "$root"
pathok "$out"
mkdir -p -- "$out" 2>/dev/null || die "cannot create the output directory '$out'"
out=$(cd -- "$out" && pwd)
pathok "$out"

# Everything is built here and renamed into DIR only when complete.
tmp=$(mktemp -d "$out/.rtl_mutants_k$k.XXXXXX") || die "cannot create a temporary directory in $out"
trap 'rm -rf "$tmp"' EXIT

# yosys STEP SCRIPT: run it, or fail with the first error line of the log.
ys() {
  if ! (cd "$root" && yosys -q -l "$tmp/$1.log" -s "$2" >/dev/null 2>&1); then
    msg=$(grep -m1 -E 'ERROR|rror:' "$tmp/$1.log" 2>/dev/null || true)
    die "Yosys failed ($1 step): ${msg:-see yosys -s $2}"
  fi
}

# 1. The design as it is mutated: elaborated, flattened, nothing optimised
#    but unused wires and cells (opt_clean), so every mutant is of the RTL.
cat >"$tmp/prepare.ys" <<EOF
read_verilog -DSYNTHESIS -I rtl $(cd "$root" && echo rtl/*.v)
chparam -set Squarings $k -set PromFile "$prom" brdf_block
hierarchy -check -top brdf_block
proc
flatten
opt_clean
check -assert
write_rtlil $tmp/base.il
EOF
ys prepare "$tmp/prepare.ys"

# Cell table: name, type, part, source location. The src tags of a
# flattened cell name brdf_block.v (the instance) and its part's file, in no
# set order; MUL1 inside a squaring stage names brdf_square.v too and is
# part square. No file but brdf_block.v: brdf_block's own registers, block.
awk '
  $1 == "attribute" && $2 == "\\src" { src = $3; gsub(/"/, "", src); next }
  $1 == "cell" {
    name = $3; sub(/^\\/, "", name)
    n = split(src, tag, "|"); part = ""; ploc = nloc = bloc = ""
    for (i = 1; i <= n; i++) {
      f = tag[i]; sub(/:.*/, "", f); sub(/.*\//, "", f); sub(/^brdf_/, "", f); sub(/\.v$/, "", f)
      if (f != "block" && (part == "" || f == "square")) part = f
    }
    if (part == "") part = "block"
    for (i = 1; i <= n; i++) {  # own line: the innermost file
      l = tag[i]; sub(/.*\//, "", l); sub(/\.[0-9]+-.*$/, "", l)
      if (l ~ "^brdf_" part "\\.v:") ploc = l; else if (l ~ /^brdf_block\.v:/) bloc = l; else nloc = l
    }
    print name "\t" $2 "\t" part "\t" (nloc != "" ? nloc : ploc != "" ? ploc : bloc)
  }
  $1 != "attribute" { src = "" }
' "$tmp/base.il" >"$tmp/cells.tsv"

parts="rg1 rg2 prom mul1 add1 mul2 add2 clamp"
[ "$k" -eq 0 ] || parts="$parts square"
parts="$parts block"
for p in $parts; do
  awk -F'\t' -v p="$p" '$3 == p { f = 1 } END { exit !f }' "$tmp/cells.tsv" || die "no cells of part $p in the design (cells.tsv)"
done

# 2. The lists: N over the whole design, and a few of each part for the
#    top-up. $meminit's ports must stay constant, so it is never mutated.
{
  echo "read_rtlil $tmp/base.il"
  echo "mutate -list $((count + 20)) -seed $seed -o $tmp/all.lst -s $tmp/src.txt * t:\$meminit* %d"
  for p in $parts; do
    case $p in
      block)  sel='c:* a:src=*|* %d' ;;
      square) sel='c:* a:src=*/brdf_square.v:* %i' ;;
      *)      sel="c:* a:src=*/brdf_$p.v:* %i a:src=*/brdf_square.v:* %d" ;;
    esac
    echo "mutate -list 6 -seed $seed -o $tmp/part_$p.lst $sel t:\$meminit* %d w:* %u"
  done
} >"$tmp/list.ys"
ys list "$tmp/list.ys"

# Parse a mutate line into: key (mode cell port portbit ctrlbit), part,
# then the fields the CSV needs. Async $memrd's CLK and EN are no logic in
# the netlist (equivalent mutants), so those lines are dropped.
parse() {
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
    }'
}
parse <"$tmp/all.lst" >"$tmp/all.tsv" || die "cannot parse the mutate list"
for p in $parts; do
  parse <"$tmp/part_$p.lst" >"$tmp/part_$p.tsv" || die "cannot parse the mutate list of part $p"
done
# mutate's order (best spread first), but a slot is left for every mutant
# still missing from a part (2 each), taken from that part's own list.
(cd "$tmp" && awk -F'\t' -v n="$count" -v parts="$parts" '
  BEGIN { np = split(parts, P, " "); for (i = 1; i <= np; i++) need[P[i]] = 2; d = 2 * np; r = n }
  ($1 in seen) || !($2 in need) { next }
  FILENAME == "all.tsv" && (r <= 0 || (need[$2] == 0 && r <= d)) { next }
  FILENAME != "all.tsv" && need[$2] == 0 { next }
  { print; seen[$1] = 1; r--; if (need[$2] > 0) { need[$2]--; d-- } }
  END { for (p in need) if (need[p] > 0) { print "part " p ": fewer than 2 mutants" > "/dev/stderr"; exit 1 } }
' all.tsv $(for p in $parts; do echo part_$p.tsv; done)) >"$tmp/chosen.tsv" 2>"$tmp/chosen.err" ||
  die "$(cat "$tmp/chosen.err")"
total=$(wc -l <"$tmp/chosen.tsv")

# 3. Every mutant in one design, active when mutsel == its number.
awk -F'\t' '{ line = $12; sub(/^mutate /, "mutate -ctrl mutsel 8 " NR " ", line); print line }' \
  "$tmp/chosen.tsv" >"$tmp/mutants_k$k.ys"
# A cnot mutant feeds one bit of a net from another bit of the same net, and
# the net can be driven through aliases (which splitnets -driver misses):
# splitnets makes every net but the ports one wire per bit, or Verilator
# sees a word-level loop (UNOPTFLAT). No opt_clean: it would drop a mutant's
# logic on a bit nothing reads, and leave the net undriven.
cat >"$tmp/apply.ys" <<EOF
read_rtlil $tmp/base.il
script $tmp/mutants_k$k.ys
rename brdf_block brdf_block_mutants
splitnets
check -assert
write_verilog -noattr $tmp/brdf_block_mutants_k$k.v
EOF
ys apply "$tmp/apply.ys"
net=$tmp/brdf_block_mutants_k$k.v
# A flattened netlist keeps the parts' unused port wires; its module is not
# named after its file. Verilator -Wall would report both, nothing else.
{
  echo '/* verilator lint_off UNUSEDSIGNAL */'
  echo '/* verilator lint_off DECLFILENAME */'
  cat "$net"
  echo '/* verilator lint_on DECLFILENAME */'
  echo '/* verilator lint_on UNUSEDSIGNAL */'
} >"$net.lint" && mv "$net.lint" "$net"

# The PROM image must be in the netlist word for word (not zeros, not x).
awk '
  FILENAME == ARGV[1] { w = tolower($1); sub(/^0+/, "", w); img[n++] = w; next }
  /prom_a\.(g_file\.)?mem \[[0-9]+\] = / {
    a = $0; sub(/.*mem \[/, "", a); sub(/\].*/, "", a)
    v = $0; sub(/.*'"'"'h/, "", v); sub(/;.*/, "", v); v = tolower(v); sub(/^0+/, "", v)
    got[a] = v; m++
  }
  END {
    if (m != n) { print "netlist has " m + 0 " PROM words, image " n; exit 1 }
    for (i = 0; i < n; i++) if (got[i] != img[i]) { print "PROM word " i " differs from the image"; exit 1 }
  }' "$prom" "$net" >"$tmp/prom.chk" || die "PROM init check failed: $(cat "$tmp/prom.chk")"

# 4. The wrapper, with the netlist's own port widths.
width() { awk -v p="$1" '$1 ~ /^(input|output)$/ && $NF == p ";" { print (NF == 3 ? $2 " " : "") }' "$net"; }
for p in clk_i rst_ni in_valid_i n_i cos_i out_valid_o spec_o range_err_o mutsel; do
  grep -q -E "^ *(input|output) (\[[0-9]+:0\] )?$p;" "$net" || die "netlist lacks port $p"
done
cat >"$tmp/brdf_block_k$k.v" <<EOF
// Generated by tb/mutation/rtl_mutants.sh --squarings $k --count $count --seed $seed:
// brdf_block with its $total Yosys mutants (mutants_k$k.csv) baked in. The
// mutant is BRDF_MUTANT, read once through DPI (tb/mutation/mutant_select.cpp),
// or +brdf_mutant=N under Icarus; 0 is the unmutated design.
\`default_nettype none

/* verilator lint_off DECLFILENAME */
module brdf_block #(
  // The image $image is in the netlist; a PromFile given here is ignored,
  // and so is PromStyle (the netlist's PROM is that of the "file" style).
  /* verilator lint_off UNUSEDPARAM */
  parameter         PromFile  = "",
  parameter         PromStyle = "file",
  /* verilator lint_on UNUSEDPARAM */
  parameter integer Squarings = $k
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

\`ifdef VERILATOR
  import "DPI-C" function int brdf_mutant_select();
\`endif

  localparam integer Mutants = $total;

  // The netlist is of Squarings = $k only: another value instantiates a module
  // that does not exist, an error (Verilator takes \$error here as a warning).
  if (Squarings != $k) begin : squarings_mismatch
    brdf_block_k${k}_is_for_squarings_$k u_error ();
  end

  reg $(width mutsel)mutsel = 8'd0;

  initial begin : select_mutant
    integer sel;
\`ifdef VERILATOR
    sel = brdf_mutant_select();
\`else
    // Icarus has no DPI: +brdf_mutant=N on vvp's command line.
    if (!\$value\$plusargs("brdf_mutant=%d", sel)) sel = 0;
\`endif
    if (sel > Mutants) \$fatal(1, "BRDF_MUTANT = %0d: brdf_block_k$k.v has mutants 1 .. %0d", sel, Mutants);
    mutsel = sel[7:0];
  end

  brdf_block_mutants mutants (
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
awk -F'\t' -v k="$k" '
  function q(s) { gsub(/"/, "\"\"", s); return "\"" s "\"" }
  BEGIN {
    print "id,part,kind,description,yosys_command"
    what["inv"] = "inverted"; what["const0"] = "stuck at 0"; what["const1"] = "stuck at 1"
    what["cnot0"] = "XNORed with bit"; what["cnot1"] = "XORed with bit"
  }
  {
    mode = $3; type = $4; loc = $5; cell = $6; port = $7; pb = $8; cb = $9; wire = $10; wb = $11
    dir = (port == "Y" || port == "Q" || (type == "$memrd" && port == "DATA")) ? "output" : "input"
    inst = ""  # the instance path of a flattened cell: $flatten\INST.$type$...
    if (sub(/^\$flatten\\/, "", cell)) { inst = substr(cell, 1, index(cell, ".$") - 1); gsub(/\\/, "", inst) }
    d = dir " " port "[" pb "] of " type " cell " (inst == "" ? "" : "in " inst " ") "at " loc " " what[mode]
    if (mode ~ /^cnot/) d = d " " port "[" cb "] of the same port"
    if (wire != "") d = d "; net " wire "[" wb "]"
    cmd = $12; sub(/^mutate /, "mutate -ctrl mutsel 8 " NR " ", cmd)
    printf "rtl_k%d_%02d,%s,%s,%s,%s\n", k, NR, $2, mode, q(d), q(cmd)
  }' "$tmp/chosen.tsv" >"$tmp/mutants_k$k.csv"
cp "$tmp/src.txt" "$tmp/mutants_k${k}_src.txt"

# 6. Complete: into place, the netlist last.
for f in mutants_k$k.ys mutants_k$k.csv mutants_k${k}_src.txt brdf_block_k$k.v brdf_block_mutants_k$k.v; do
  mv -f "$tmp/$f" "$out/$f"
done
echo "$prog: Squarings=$k: $total mutants in $out/brdf_block_mutants_k$k.v" \
  "($(awk -F'\t' '{ c[$2]++ } END { for (p in c) printf "%s%s:%d", s++ ? " " : "", p, c[p] }' "$tmp/chosen.tsv"))"
