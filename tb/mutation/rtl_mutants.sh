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
source "$(dirname "${BASH_SOURCE[0]}")/yosys_mutants.sh"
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
mutants_check_count_seed "$count" "$seed"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
image=a_coeffs.hex
[ "$k" -eq 0 ] || image=a_coeffs_k$k.hex
prom=$root/rom/$image
[ -r "$prom" ] || die "cannot read the PROM image $prom"
mutants_out_dir

# Everything is built here and renamed into DIR only when complete.
tmp=$(mktemp -d "$out/.rtl_mutants_k$k.XXXXXX") || die "cannot create a temporary directory in $out"
trap 'rm -rf "$tmp"' EXIT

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

mutants_parse <"$tmp/all.lst" >"$tmp/all.tsv" || die "cannot parse the mutate list"
for p in $parts; do
  mutants_parse <"$tmp/part_$p.lst" >"$tmp/part_$p.tsv" || die "cannot parse the mutate list of part $p"
done
# mutate's order, the parts topped up from their own lists.
mutants_choose "$count" "$parts" $(for p in $parts; do echo part_$p.tsv; done)

# 3. Every mutant in one design, active when mutsel == its number.
mutants_apply brdf_block mutants_k$k.ys brdf_block_mutants_k$k.v
net=$tmp/brdf_block_mutants_k$k.v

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
mutants_check_ports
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
EOF
mutants_ports >>"$tmp/brdf_block_k$k.v"
cat >>"$tmp/brdf_block_k$k.v" <<EOF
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

EOF
mutants_select_and_instance brdf_block "brdf_block_k$k.v" >>"$tmp/brdf_block_k$k.v"

# 5. The CSV: one line per mutant, numbered as mutsel counts.
mutants_csv "rtl_k$k" "mutants_k$k.csv"
cp "$tmp/src.txt" "$tmp/mutants_k${k}_src.txt"

# 6. Complete: into place, the netlist last.
mutants_finish "Squarings=$k" mutants_k$k.ys mutants_k$k.csv mutants_k${k}_src.txt \
  brdf_block_k$k.v brdf_block_mutants_k$k.v
