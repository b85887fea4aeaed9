#!/usr/bin/env bash
# One formal proof with Yosys and yosys-smtbmc (z3), from the repository root:
#
#   tb/formal/prove.sh --proof NAME --squarings K --mode bmc|prove --depth D
#                      --out DIR [--mutate FILE --from TEXT --to TEXT]
#                      [--interface-only] [--widths COSW,AW,AFRAC] [--out-reg 0|1]
#                      [--pipeline 0|1]
#
# NAME is one of:
#   block   brdf_block under tb/formal/brdf_block_formal.sv (any PROM word)
#   seg     brdf_seg, the segmented quadratic, under the same properties
#           (brdf_block_formal.sv with Unit = "seg"; --squarings 0)
#   stream  brdf_stream with tb/formal/brdf_stream_props.vh included into a
#           copy of it made in DIR (the properties read its registers), its
#           OutReg from --out-reg (default 0)
#   datapath  brdf_block at the reduced --widths (default 8,8,4; k = 0) under
#           tb/formal/brdf_datapath_formal.sv, its PROM a = the low AW bits
#           of n (tb/formal/brdf_prom_case_formal.v): spec_o against a
#           reference expression, every a word and cos code
# bmc: a bounded check of D cycles from reset. prove: the same base case and
# then the k-induction step of depth D (yosys-smtbmc -i). --mutate replaces
# TEXT of --from (a fixed string that occurs exactly once in rtl/FILE) by
# that of --to in DIR's copy: a planted fault, never a switch of the RTL. Exit 0 when the
# properties hold, 1 when they fail (DIR/trace.vcd holds the counterexample),
# 2 on a bad command line or a tool failure. --interface-only (stream)
# leaves out the invariants that only the induction needs, so that a planted
# fault shows which interface property it breaks.
set -euo pipefail
prog=prove.sh
die() { echo "$prog: $*" >&2; exit 2; }

proof='' k='' mode='' depth='' out='' mutate='' mfrom='' mto=''
iface='' widths=8,8,4 out_reg=0 pipeline=0
while [ $# -gt 0 ]; do
  if [ "$1" = --interface-only ]; then iface=-DBRDF_FORMAL_INTERFACE_ONLY; shift; continue; fi
  [ $# -ge 2 ] || die "$1: expected a value"
  case $1 in
    --proof) proof=$2 ;; --squarings) k=$2 ;; --mode) mode=$2 ;; --depth) depth=$2 ;;
    --out) out=$2 ;; --mutate) mutate=$2 ;; --from) mfrom=$2 ;; --to) mto=$2 ;;
    --widths) widths=$2 ;; --out-reg) out_reg=$2 ;; --pipeline) pipeline=$2 ;;
    *) die "unknown argument '$1'" ;;
  esac
  shift 2
done
case $proof in block|seg|stream|datapath) ;; *) die "--proof: expected block, seg, stream or datapath" ;; esac
[[ $widths =~ ^([0-9]+),([0-9]+),([0-9]+)$ ]] || die "--widths: expected COSW,AW,AFRAC"
cos_w=${BASH_REMATCH[1]} a_w=${BASH_REMATCH[2]} a_frac=${BASH_REMATCH[3]}
[ "$proof" != datapath ] || [ "$a_w" -le 10 ] || die "--widths: AW must be at most 10 (n's bits)"
[ "$proof" != datapath ] || [ "$k" = 0 ] || die "--proof datapath: expected --squarings 0" 
[ "$proof" != seg ] || [ "$k" = 0 ] || die "--proof seg: expected --squarings 0"
[[ $k =~ ^[0-3]$ ]] || die "--squarings: expected 0..3"
[[ $out_reg =~ ^[01]$ ]] || die "--out-reg: expected 0 or 1"
[[ $pipeline =~ ^[01]$ ]] || die "--pipeline: expected 0 or 1"
[ "$proof" = block ] || [ "$pipeline" = 0 ] || die "--pipeline: the block's parameter (--proof block)"
[ "$proof" = stream ] || [ "$out_reg" = 0 ] || die "--out-reg: the stream's parameter (--proof stream)"
case $mode in bmc|prove) ;; *) die "--mode: expected bmc or prove" ;; esac
[[ $depth =~ ^[1-9][0-9]?$ ]] || die "--depth: expected 1..99"
[ -n "$out" ] || die "--out: required"
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
mkdir -p -- "$out" && out=$(cd -- "$out" && pwd)
[[ $root$out =~ ^[A-Za-z0-9_./+-]+$ ]] || die "paths with characters Yosys commands cannot take"
rm -f "$out/trace.vcd" "$out/model.smt2"


# The RTL, copied so that a planted fault and the included properties touch
# only the copy.
mkdir -p "$out/rtl"
cp "$root"/rtl/*.v "$root"/rtl/brdf_format.vh "$out/rtl/"
mkdir -p "$out/formal"
cp "$root"/tb/formal/*.sv "$root"/tb/formal/*.vh "$root"/tb/formal/*.v "$out/formal/"
if [ -n "$mutate" ]; then
  mfile=$mutate
  [ -f "$out/rtl/$mfile" ] || die "--mutate: no rtl/$mfile"
  [ -n "$mfrom" ] || die "--mutate: --from is required"
  hits=$(grep -cF -- "$mfrom" "$out/rtl/$mfile" || true)
  [ "$hits" = 1 ] || die "--mutate: '$mfrom' occurs $hits times in rtl/$mfile, expected once"
  MFROM=$mfrom MTO=$mto perl -pi -e 's/\Q$ENV{MFROM}\E/$ENV{MTO}/' "$out/rtl/$mfile"
fi
sources=$(cd "$out" && ls rtl/brdf_*.v | grep -v brdf_stream.v | tr '\n' ' ')
case $proof in
  block|seg)
    top=brdf_block_formal
    reads="read_verilog -formal -DSYNTHESIS -I rtl $sources
read_verilog -formal -sv -DSYNTHESIS -I rtl -I formal formal/brdf_block_formal.sv"
    params="chparam -set Unit \"$proof\" -set Squarings $k -set Pipeline $pipeline $top" ;;
  datapath)
    top=brdf_datapath_formal
    reads="read_verilog -formal -DSYNTHESIS -DBRDF_FORMAL_AW=$a_w -I rtl $sources formal/brdf_prom_case_formal.v
read_verilog -formal -sv -DSYNTHESIS -I rtl -I formal formal/brdf_datapath_formal.sv"
    params="chparam -set CosW $cos_w -set AW $a_w -set AFrac $a_frac $top" ;;
  stream)
    top=brdf_stream
    # The properties go in before the copy's endmodule.
    perl -0pi -e 's/\nendmodule\n/\n`include "brdf_stream_props.vh"\nendmodule\n/' "$out/rtl/brdf_stream.v"
    grep -q 'brdf_stream_props.vh' "$out/rtl/brdf_stream.v" || die "cannot include the properties"
    reads="read_verilog -formal -DSYNTHESIS -I rtl $sources
read_verilog -formal -sv -DSYNTHESIS $iface -I rtl -I formal rtl/brdf_stream.v"
    params="chparam -set Squarings $k -set OutReg $out_reg $top" ;;
esac

cat >"$out/model.ys" <<YS
$reads
$params
prep -top $top
async2sync
dffunmap
write_smt2 -wires model.smt2
YS
# Read from DIR by relative paths: the source locations in the model, and so
# the solver's search and its first counterexample, are then the same in
# every work tree.
(cd "$out" && yosys -q -l yosys.log model.ys >/dev/null 2>&1) || die "yosys failed: $out/yosys.log"

label="$proof k=$k"
[ "$out_reg" = 0 ] || label="$label OutReg=1"
[ "$pipeline" = 0 ] || label="$label Pipeline=1"
smtbmc() { yosys-smtbmc -s z3 --unroll "$@" "$out/model.smt2"; }
set +e
smtbmc -t "$depth" --dump-vcd "$out/trace.vcd" >"$out/bmc.log" 2>&1
rc=$?
set -e
grep -a 'Status' "$out/bmc.log" | sed 's/^##  *[0-9:]*  */bmc: /'
if [ $rc -ne 0 ]; then
  grep -q 'Assert failed\|FAILED' "$out/bmc.log" || die "yosys-smtbmc failed: $out/bmc.log"
  grep -a 'Assert failed' "$out/bmc.log" | sed 's/^.*Assert failed in /failed: /'
  [ -s "$out/trace.vcd" ] || die "no counterexample written to $out/trace.vcd"
  echo "$prog: $label: base case FAILED within $depth cycles, counterexample $out/trace.vcd ($(wc -c <"$out/trace.vcd") bytes)"
  exit 1
fi
echo "$prog: $label: bounded check of $depth cycles PASSED"
[ "$mode" = prove ] || exit 0
set +e
smtbmc -i -t "$depth" --dump-vcd "$out/induction.vcd" >"$out/induction.log" 2>&1
rc=$?
set -e
grep -a 'Status' "$out/induction.log" | sed 's/^##  *[0-9:]*  */induction: /'
if [ $rc -ne 0 ]; then
  grep -q 'Assert failed\|FAILED' "$out/induction.log" || die "yosys-smtbmc failed: $out/induction.log"
  echo "$prog: $label: induction step of depth $depth FAILED (unproven, not a counterexample): $out/induction.vcd"
  exit 1
fi
echo "$prog: $label: k-induction of depth $depth PASSED: proven"
