#!/usr/bin/env bash
# RTL mutants from Yosys's own `mutate` pass, for either datapath with RTL:
# every mutant of one configuration in ONE netlist, <top>_mutants, whose
# mutsel input picks the mutant (0 = the unmutated design), with the
# configuration's parameters and images baked in. The wrapper has the top's
# ports and parameters and takes mutsel from the DPI function
# brdf_mutant_select() (tb/mutation/mutant_select.cpp, environment
# variable BRDF_MUTANT), or +brdf_mutant=N under Icarus.
#
#   tb/mutation/rtl_mutants.sh --squarings K [--pipeline P] --count N --seed S --out DIR
#   tb/mutation/rtl_mutants.sh --config ID --count N --seed S --out DIR
#   tb/mutation/rtl_mutants.sh --config seg8 --count N --seed S --out DIR
#
# --squarings K (0 .. 3): brdf_block with Squarings = K, Pipeline = P (0,
# the default: the paper's block; 1: the pipelined one, docs/pipeline.md)
# and its image rom/a_coeffs[_kK].hex; the sources are rtl/*.v. Writes to
# DIR (X: kK, or p1_kK with --pipeline 1; ids rtl_X_NN):
#   brdf_block_mutants_X.v   the netlist with all mutants (write_verilog -noattr)
#   brdf_block_X.v           the wrapper: module brdf_block, original ports
#   mutants_X.ys             the mutate commands applied, one per mutant
#   mutants_X.csv            id,part,kind,description,yosys_command
#   mutants_X_src.txt        the src tags of the design (mutate -s)
# The parts: each source file under brdf_block, a cell counting to the
# innermost file it is in (but anything inside a squaring stage's
# brdf_square.v is part square), and block (brdf_block's own logic). Those
# of Pipeline = 1 are its path's: rg1, rg2, prom, range_flag (n's flag
# from RG1's register), then one_minus, mul_split, join_chunks,
# join_select, chunk_add, mul2_split, add2_csa, add2_chunks, add2_resolve,
# spec_select, square_join (Squarings > 0; its mul_join is join_chunks and
# join_select), delay (the stage registers) and block; the paper's
# arithmetic is unused there, and elaborated away.
#
# --config ID: the log2/exp2 pow unit (rtl/brdf_pow.v, docs/pow.md), the
# files of rtl/brdf_pow.f, with the configuration's parameters
# (rom/pow/ID.json, rtl_parameters) and its two tables (rom/pow/ID_log2.hex,
# ID_exp2.hex). Writes to DIR:
#   brdf_pow_mutants_ID.v  the netlist with all mutants (write_verilog -noattr)
#   brdf_pow_ID.v          the wrapper: module brdf_pow_ID, brdf_pow's ports
#   pow_mutants_ID.ys      the mutate commands applied, one per mutant
#   pow_mutants_ID.csv     id,part,kind,description,yosys_command
#   pow_mutants_ID_src.txt the src tags of the design (mutate -s)
# The parts: rg1, rg2 (the block's input registers), norm, log2 (LOG2 but
# its ROM and interpolator), exp2 (EXP2 but those and OUT), rom (both
# tables' ROMs), interp (both interpolators), mul (MUL and RND, brdf_pow.v's
# p_d and p_half), out (EXP2's final shift, rounding and live gate) and top
# (brdf_pow's own registers, n's map, the valid and range flags).
#
# --config seg8: the segmented quadratic (rtl/brdf_seg.v, docs/seg.md), the
# files of rtl/brdf_seg.f, with its image rom/seg/seg8.hex. Writes to DIR
# the same files with seg for pow (brdf_seg_mutants_seg8.v, the wrapper
# brdf_seg_seg8.v, seg_mutants_seg8.csv, ...; ids rtl_seg_seg8_NN). The
# parts: rg (RG with its 1 - c), addr (ADDR), prom, mul1 (brdf_seg.v's
# qm_d), mul2 (MUL2, the rounding and the clamp) and top (brdf_seg's own
# registers).
#
# `mutate -list N` spreads the mutants over src tags and wires, not over the
# parts, so every part is given at least 2: the block's from a `mutate
# -list` of the part's own cells when the design-wide list has fewer, the
# pow unit's and the segmented quadratic's from a design-wide list long
# enough to hold them. The total stays N, or 2 per part if that is more.
set -euo pipefail

prog=rtl_mutants.sh
die() { echo "$prog: $*" >&2; exit 1; }
synopsis="(--squarings 0..3 [--pipeline 0..1] | --config ID) --count N --seed S --out DIR"
usage() { die "usage: $prog $synopsis"; }

k='' pipeline='' id='' count='' seed='' out=''
while [ $# -gt 0 ]; do
  case $1 in
    --squarings|--pipeline|--config|--count|--seed|--out)
      [ $# -ge 2 ] || usage
      case $1 in
        --squarings) k=$2 ;; --pipeline) pipeline=$2 ;; --config) id=$2 ;; --count) count=$2 ;;
        --seed) seed=$2 ;; --out) out=$2 ;;
      esac
      shift 2 ;;
    -h|--help) echo "usage: $prog $synopsis"; exit 0 ;;
    *) die "unknown argument '$1' (usage: $synopsis)" ;;
  esac
done
[ -n "$k$id" ] && [ -n "$count" ] && [ -n "$seed" ] && [ -n "$out" ] || usage
[ -z "$k" ] || [ -z "$id" ] || die "--squarings and --config: expected one of them"
if [ -n "$k" ]; then
  [[ $k =~ ^[0-3]$ ]] || die "--squarings: expected 0..3, got '$k'"
  [[ ${pipeline:=0} =~ ^[01]$ ]] || die "--pipeline: expected 0..1, got '$pipeline'"
else
  [ -z "$pipeline" ] || die "--pipeline: brdf_block's parameter, expected with --squarings"
  [[ $id =~ ^[A-Za-z0-9_]+$ ]] || die "--config: expected a configuration id, got '$id'"
fi
# mutsel is 8 bits wide, 0 the unmutated design.
[[ $count =~ ^[0-9]{1,3}$ ]] && [ "$count" -ge 1 ] && [ "$count" -le 255 ] ||
  die "--count: expected 1..255, got '$count'"
[[ $seed =~ ^[0-9]{1,9}$ ]] || die "--seed: expected a non-negative integer, got '$seed'"
command -v yosys >/dev/null || die "yosys not found in PATH"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# pathok PATH: the paths go into Yosys command lines unquoted.
pathok() { [[ $1 =~ ^[A-Za-z0-9_./+-]+$ ]] || die "path '$1' has characters Yosys commands cannot take"; }

# A --config run's sources (those its file list names) and the names of
# what it writes and of its ids, UNIT pow or seg.
listed_sources() {
  sources=$(cd "$root" && grep -E '^rtl/[A-Za-z0-9_]+\.v$' "rtl/brdf_$1.f" | paste -sd ' ')
  [ -n "$sources" ] || die "rtl/brdf_$1.f lists no sources"
}
config_names() {
  list_count=$((count * 30))
  part_lists=no
  label=$id csv_prefix=rtl_$1_$id tmp_name=.$1_mutants_$id
  ys=$1_mutants_$id.ys csv=$1_mutants_$id.csv src=$1_mutants_${id}_src.txt
  wrapper=brdf_$1_$id.v netlist=brdf_$1_mutants_$id.v
}

# The datapath's data: its top module, its sources and parameters, the
# images (memory name, file) that must be in the netlist word for word, its
# parts, how many mutants the design-wide list has, and the names of what
# is written.
if [ -n "$k" ]; then
  unit=block
  module=brdf_block
  image=a_coeffs.hex
  [ "$k" -eq 0 ] || image=a_coeffs_k$k.hex
  prom=$root/rom/$image
  [ -r "$prom" ] || die "cannot read the PROM image $prom"
  images=("prom_a" "$prom")
  sources=$(cd "$root" && echo rtl/*.v)
  chparams="-set Squarings $k -set PromFile \"$prom\""
  if [ "$pipeline" -eq 0 ]; then
    parts="rg1 rg2 prom mul1 add1 mul2 add2 clamp"
    [ "$k" -eq 0 ] || parts="$parts square"
    x=k$k label=Squarings=$k
  else
    chparams="$chparams -set Pipeline 1"
    parts="rg1 rg2 prom range_flag one_minus mul_split join_chunks join_select chunk_add mul2_split"
    parts="$parts add2_csa add2_chunks add2_resolve spec_select"
    [ "$k" -eq 0 ] || parts="$parts square_join"
    parts="$parts delay"
    x=p1_k$k label="Pipeline=1 Squarings=$k"
  fi
  parts="$parts block"
  list_count=$((count + 20))
  part_lists=yes
  csv_prefix=rtl_$x tmp_name=.rtl_mutants_$x
  ys=mutants_$x.ys csv=mutants_$x.csv src=mutants_${x}_src.txt
  wrapper=brdf_block_$x.v netlist=brdf_block_mutants_$x.v
elif [ "$id" = seg8 ]; then
  unit=seg
  module=brdf_seg
  prom=$root/rom/seg/seg8.hex
  [ -r "$prom" ] || die "cannot read the PROM image $prom"
  images=("prom" "$prom")
  listed_sources seg
  chparams="-set PromFile \"$prom\""
  parts="rg addr prom mul1 mul2 top"
  config_names seg
else
  unit=pow
  module=brdf_pow
  manifest=$root/rom/pow/$id.json
  log2_hex=$root/rom/pow/${id}_log2.hex
  exp2_hex=$root/rom/pow/${id}_exp2.hex
  for f in "$manifest" "$log2_hex" "$exp2_hex"; do
    [ -r "$f" ] || die "cannot read $f (configurations: rom/pow/configs.txt)"
  done
  images=("log2.rom" "$log2_hex" "exp2.rom" "$exp2_hex")
  listed_sources pow
  # The rtl_parameters of the manifest: "Name": value lines, as -set pairs.
  params=$(awk '
    /"rtl_parameters" *: *\{/ { on = 1; next }
    on && /\}/ { exit }
    on { gsub(/[",]/, ""); sub(/:/, ""); if (NF == 2 && $1 ~ /^[A-Za-z0-9]+$/ && $2 ~ /^[0-9]+$/) printf "%s %s ", $1, $2 }
  ' "$manifest")
  [ -n "$params" ] || die "$manifest: no rtl_parameters"
  chparams=''
  set -- $params
  while [ $# -ge 2 ]; do chparams="$chparams-set $1 $2 "; shift 2; done
  chparams="$chparams-set Log2File \"$log2_hex\" -set Exp2File \"$exp2_hex\""
  parts="rg1 rg2 norm log2 interp rom mul exp2 out top"
  config_names pow
fi

pathok "$root"
pathok "$out"
mkdir -p -- "$out" 2>/dev/null || die "cannot create the output directory '$out'"
out=$(cd -- "$out" && pwd)
pathok "$out"

# Everything is built here and renamed into DIR only when complete.
tmp=$(mktemp -d "$out/$tmp_name.XXXXXX") || die "cannot create a temporary directory in $out"
trap 'rm -rf "$tmp"' EXIT

# ys STEP SCRIPT: run it, or fail with the first error line of the log.
ys() {
  if ! (cd "$root" && yosys -q -l "$tmp/$1.log" -s "$2" >/dev/null 2>&1); then
    msg=$(grep -m1 -E 'ERROR|rror:' "$tmp/$1.log" 2>/dev/null || true)
    die "Yosys failed ($1 step): ${msg:-see yosys -s $2}"
  fi
}

# 1. The design as it is mutated: elaborated with the configuration's
#    parameters and images, flattened, nothing optimised but unused wires
#    and cells (opt_clean), so every mutant is of the RTL.
cat >"$tmp/prepare.ys" <<EOF
read_verilog -DSYNTHESIS -I rtl $sources
chparam $chparams $module
hierarchy -check -top $module
proc
flatten
opt_clean
check -assert
write_rtlil $tmp/base.il
EOF
ys prepare "$tmp/prepare.ys"

# Cell table: name, type, part, source location.
if [ "$unit" = block ]; then
  # Which part instantiates which (brdf_mul_join.v: brdf_chunk_add, ...),
  # from the sources' instance lines, as "outer:inner" pairs.
  nests=$(cd "$root" && for f in $sources; do
    p=${f##*/brdf_} p=${p%.v}
    [ "$p" = block ] || sed -n -E "s/^ *brdf_([a-z0-9_]+)( |\$).*/$p:\1/p" "$f"
  done | sort -u | paste -sd ' ')
  # The src tags of a flattened cell name brdf_block.v (the instance) and
  # its part's file, and the files of the parts around it, in no set order:
  # the part is the innermost file, the one that instantiates none of the
  # others, but MUL1 inside a squaring stage names brdf_square.v too and is
  # part square. No file but brdf_block.v: brdf_block's own logic, block.
  # The location: the innermost file's.
  awk -v nests="$nests" '
    BEGIN { n = split(nests, a, " "); for (i = 1; i <= n; i++) nest[a[i]] = 1 }
    $1 == "attribute" && $2 == "\\src" { src = $3; gsub(/"/, "", src); next }
    $1 == "cell" {
      name = $3; sub(/^\\/, "", name)
      n = split(src, tag, "|"); delete in_file; inner = loc = bloc = ""
      for (i = 1; i <= n; i++) {
        f = tag[i]; sub(/:.*/, "", f); sub(/.*\//, "", f); sub(/^brdf_/, "", f); sub(/\.v$/, "", f)
        if (f != "block") in_file[f] = 1
      }
      for (f in in_file) {
        innermost = 1
        for (g in in_file) if ((f ":" g) in nest) innermost = 0
        if (innermost) inner = f
      }
      part = ("square" in in_file) ? "square" : inner != "" ? inner : "block"
      for (i = 1; i <= n; i++) {  # own line: the innermost file
        l = tag[i]; sub(/.*\//, "", l); sub(/\.[0-9]+-.*$/, "", l)
        if (inner != "" && l ~ "^brdf_" inner "\\.v:") loc = l; else if (l ~ /^brdf_block\.v:/) bloc = l
      }
      # Line 0: Yosys gives an indexed select (a[i]) no line; the file, then.
      if (loc ~ /:0$/) sub(/:0$/, "", loc)
      print name "\t" $2 "\t" part "\t" (loc != "" ? loc : bloc)
    }
    $1 != "attribute" { src = "" }
  ' "$tmp/base.il" >"$tmp/cells.tsv"
else
  # The pow unit's and the segmented quadratic's parts, by the files a
  # cell's src tags name: the first rule whose file is among them (the last
  # rule, the top's file, takes the rest). A rule FILE=PART, or
  # FILE=IN/OUT for a file that two parts share: IN where the cell's line
  # there is one of FILE's lines in splits (FILE:L,L,...), else OUT. The
  # location: that file's line.
  lines_of() { grep -n -E "$2" "$root/rtl/$1" | cut -d: -f1 | paste -sd ','; }
  if [ "$unit" = seg ]; then
    # MUL1 shares brdf_seg.v with the registers; RG holds its 1 - c.
    mul1_lines=$(lines_of brdf_seg.v '^ *wire \[QW-1:0\] +qm_d ')
    [ -n "$mul1_lines" ] || die "cannot find MUL1's line in rtl/brdf_seg.v"
    rules="seg_rg=rg seg_addr=addr seg_mul2=mul2 prom=prom seg=mul1/top"
    splits="seg:$mul1_lines"
  else
    # MUL and RND share brdf_pow.v, OUT brdf_pow_exp2.v.
    mul_lines=$(lines_of brdf_pow.v '^ *wire \[P_W-1:0\] p_(d|half) =')
    out_lines=$(lines_of brdf_pow_exp2.v '(shifted|rounded) =|spec_d = ')
    [ -n "$mul_lines" ] && [ -n "$out_lines" ] || die "cannot find MUL's or OUT's lines in the RTL"
    rules="pow_interp=interp prom=rom pow_norm=norm rg1=rg1 rg2=rg2 pow_log2=log2 pow_exp2=out/exp2"
    rules="$rules pow=mul/top"
    splits="pow:$mul_lines pow_exp2:$out_lines"
  fi
  awk -v rules="$rules" -v splits="$splits" '
    BEGIN {
      nr = split(rules, R, " ")
      ns = split(splits, S, " ")
      for (i = 1; i <= ns; i++) {
        f = S[i]; sub(/:.*/, "", f); l = S[i]; sub(/^[^:]*:/, "", l)
        m = split(l, L, ","); for (j = 1; j <= m; j++) in_split[f ":" L[j]] = 1
      }
    }
    $1 == "attribute" && $2 == "\\src" { src = $3; gsub(/"/, "", src); next }
    $1 == "cell" {
      name = $3; sub(/^\\/, "", name)
      n = split(src, tag, "|"); delete has; delete line
      for (i = 1; i <= n; i++) {
        f = tag[i]; sub(/:.*/, "", f); sub(/.*\//, "", f); sub(/^brdf_/, "", f); sub(/\.v$/, "", f)
        l = tag[i]; sub(/^[^:]*:/, "", l); sub(/\..*/, "", l)
        has[f] = 1; line[f] = l
      }
      for (i = 1; i <= nr; i++) {
        f = R[i]; sub(/=.*/, "", f); part = R[i]; sub(/^[^=]*=/, "", part)
        if (i == nr || (f in has)) break
      }
      if (split(part, two, "/") == 2) part = ((f ":" line[f]) in in_split) ? two[1] : two[2]
      print name "\t" $2 "\t" part "\t" "brdf_" f ".v:" line[f]
    }
    $1 != "attribute" { src = "" }
  ' "$tmp/base.il" >"$tmp/cells.tsv"
fi

for p in $parts; do
  awk -F'\t' -v p="$p" '$3 == p { f = 1 } END { exit !f }' "$tmp/cells.tsv" || die "no cells of part $p in the design (cells.tsv)"
done

# 2. The lists: one over the whole design, in mutate's order (its spread
#    over src tags and wires), and, where the datapath takes them, a few of
#    each part for the top-up. $meminit's ports must stay constant, so it
#    is never mutated.
{
  echo "read_rtlil $tmp/base.il"
  echo "mutate -list $list_count -seed $seed -o $tmp/all.lst -s $tmp/src.txt * t:\$meminit* %d"
  if [ "$part_lists" = yes ]; then
    for p in $parts; do
      case $p in
        block)  sel='c:* a:src=*|* %d' ;;
        square) sel='c:* a:src=*/brdf_square.v:* %i' ;;
        *)      sel="c:* a:src=*/brdf_$p.v:* %i a:src=*/brdf_square.v:* %d"
                # Less the cells of the parts inside it.
                for pair in $nests; do
                  [ "${pair%%:*}" != "$p" ] || sel="$sel a:src=*/brdf_${pair#*:}.v:* %d"
                done ;;
      esac
      echo "mutate -list 6 -seed $seed -o $tmp/part_$p.lst $sel t:\$meminit* %d w:* %u"
    done
  fi
} >"$tmp/list.ys"
ys list "$tmp/list.ys"

# mutants_parse < LIST: a mutate line into key (mode cell port portbit
# ctrlbit), part (from $tmp/cells.tsv: name, type, part, location), then
# the fields the CSV needs. Async $memrd's CLK and EN are no logic in the
# netlist (equivalent mutants), so those lines are dropped.
mutants_parse() {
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

mutants_parse <"$tmp/all.lst" >"$tmp/all.tsv" || die "cannot parse the mutate list"
lists=()
if [ "$part_lists" = yes ]; then
  for p in $parts; do
    mutants_parse <"$tmp/part_$p.lst" >"$tmp/part_$p.tsv" || die "cannot parse the mutate list of part $p"
    lists+=("part_$p.tsv")
  done
fi

# $tmp/chosen.tsv from $tmp/all.tsv in mutate's order (best spread first),
# but a slot is left for every mutant still missing from a part (2 each),
# taken from the part's own list where there is one.
(cd "$tmp" && awk -F'\t' -v n="$count" -v parts="$parts" '
  BEGIN { np = split(parts, P, " "); for (i = 1; i <= np; i++) need[P[i]] = 2; d = 2 * np; r = n }
  ($1 in seen) || !($2 in need) { next }
  FILENAME == "all.tsv" && (r <= 0 || (need[$2] == 0 && r <= d)) { next }
  FILENAME != "all.tsv" && need[$2] == 0 { next }
  { print; seen[$1] = 1; r--; if (need[$2] > 0) { need[$2]--; d-- } }
  END { for (p in need) if (need[p] > 0) { print "part " p ": fewer than 2 mutants" > "/dev/stderr"; exit 1 } }
' all.tsv "${lists[@]}") >"$tmp/chosen.tsv" 2>"$tmp/chosen.err" || die "$(cat "$tmp/chosen.err")"
total=$(wc -l <"$tmp/chosen.tsv")

# 3. Every mutant in one design, active when mutsel == its number (the
#    commands written to $tmp/$ys), the top renamed <top>_mutants. A cnot
#    mutant feeds one bit of a net from another bit of the same net, and
#    the net can be driven through aliases (which splitnets -driver
#    misses): splitnets makes every net but the ports one wire per bit, or
#    Verilator sees a word-level loop (UNOPTFLAT). No opt_clean: it would
#    drop a mutant's logic on a bit nothing reads, and leave the net
#    undriven.
net=$tmp/$netlist
awk -F'\t' '{ line = $12; sub(/^mutate /, "mutate -ctrl mutsel 8 " NR " ", line); print line }' \
  "$tmp/chosen.tsv" >"$tmp/$ys"
cat >"$tmp/apply.ys" <<EOF
read_rtlil $tmp/base.il
script $tmp/$ys
rename $module ${module}_mutants
splitnets
check -assert
write_verilog -noattr $net
EOF
ys apply "$tmp/apply.ys"
# A flattened netlist keeps the parts' unused port wires; its module is
# not named after its file. Verilator -Wall would report both, nothing else.
{
  echo '/* verilator lint_off UNUSEDSIGNAL */'
  echo '/* verilator lint_off DECLFILENAME */'
  cat "$net"
  echo '/* verilator lint_on DECLFILENAME */'
  echo '/* verilator lint_on UNUSEDSIGNAL */'
} >"$net.lint" && mv "$net.lint" "$net"

# Every image must be in the netlist word for word (not zeros, not x; Yosys
# writes a word in hex, compared as digits, whatever its width, or in
# decimal, compared as a number, exact below 2^53).
set -- "${images[@]}"
while [ $# -ge 2 ]; do
  awk -v t="$1" '
    function hexval(s,   i, v) { v = 0; s = tolower(s)
      for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
      return v }
    function digits(s) { s = tolower(s); sub(/^0+/, "", s); return s }
    BEGIN { mem = t; gsub(/\./, "[.]", mem); mem = mem "[.](g_file[.])?mem \\[[0-9]+\\] = " }
    FILENAME == ARGV[1] { img[n++] = digits($1); next }
    $0 ~ mem {
      a = $0; sub(/.*mem \[/, "", a); sub(/\].*/, "", a)
      v = $0; sub(/.*= [0-9]+'"'"'/, "", v); sub(/;.*/, "", v)
      got[a] = substr(v, 1, 1) == "h" ? "h" digits(substr(v, 2)) : "d" substr(v, 2); m++
    }
    END {
      if (m != n) { print t ": netlist has " m + 0 " words, the image " n; exit 1 }
      for (i = 0; i < n; i++)
        if (substr(got[i], 1, 1) == "h" ? substr(got[i], 2) != img[i] : substr(got[i], 2) + 0 != hexval(img[i])) {
          print t ": word " i " differs from the image"; exit 1
        }
    }' "$2" "$net" >"$tmp/rom.chk" || die "image check failed: $(cat "$tmp/rom.chk")"
  shift 2
done

# 4. The wrapper, with the netlist's own port widths and the top's
#    parameters. width PORT: the netlist's width of PORT ("[W:0] ", or
#    nothing).
width() { awk -v p="$1" '$1 ~ /^(input|output)$/ && $NF == p ";" { print (NF == 3 ? $2 " " : "") }' "$net"; }
for p in clk_i rst_ni in_valid_i n_i cos_i out_valid_o spec_o range_err_o mutsel; do
  grep -q -E "^ *(input|output) (\[[0-9]+:0\] )?$p;" "$net" || die "netlist lacks port $p"
done
if [ "$unit" = block ]; then
  cat >"$tmp/$wrapper" <<EOF
// Generated by tb/mutation/rtl_mutants.sh --squarings $k --pipeline $pipeline --count $count --seed $seed:
// brdf_block with its $total Yosys mutants ($csv) baked in. The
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
  parameter integer Squarings = $k,
  parameter integer Pipeline  = $pipeline
) (
EOF
elif [ "$unit" = seg ]; then
  cat >"$tmp/$wrapper" <<EOF
// Generated by tb/mutation/rtl_mutants.sh --config $id --count $count --seed $seed:
// brdf_seg with its $total Yosys mutants ($csv) baked in, and its
// image. The mutant is BRDF_MUTANT, read once through DPI
// (tb/mutation/mutant_select.cpp), or +brdf_mutant=N under Icarus; 0 is the
// unmutated design.
\`default_nettype none

/* verilator lint_off DECLFILENAME */
/* verilator lint_off UNUSEDPARAM */
module brdf_seg_$id #(
  // brdf_seg's parameters: Config $id, or elaboration stops. The image
  // rom/seg/seg8.hex is in the netlist; a PromFile given here is ignored, and
  // so is PromStyle (the netlist's PROM is that of the "file" style).
  parameter         Config    = "$id",
  parameter         PromFile  = "",
  parameter         PromStyle = "file"
) (
EOF
else
  checks='' plist=''
  set -- $params
  while [ $# -ge 2 ]; do
    plist="$plist  parameter integer $1 = $2,
"
    checks="$checks${checks:+ || }$1 != $2"
    shift 2
  done
  cat >"$tmp/$wrapper" <<EOF
// Generated by tb/mutation/rtl_mutants.sh --config $id --count $count --seed $seed:
// brdf_pow of configuration $id with its $total Yosys mutants
// ($csv) baked in, and its tables. The mutant is BRDF_MUTANT,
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
fi
cat >>"$tmp/$wrapper" <<EOF
  input  wire $(width clk_i)clk_i,
  input  wire $(width rst_ni)rst_ni,
  input  wire $(width in_valid_i)in_valid_i,
  input  wire $(width n_i)n_i,
  input  wire $(width cos_i)cos_i,
  output wire $(width out_valid_o)out_valid_o,
  output wire $(width spec_o)spec_o,
  output wire $(width range_err_o)range_err_o
);
EOF
if [ "$unit" = block ]; then
  cat >>"$tmp/$wrapper" <<EOF

\`ifdef VERILATOR
  import "DPI-C" function int brdf_mutant_select();
\`endif

  localparam integer Mutants = $total;

  // The netlist is of Squarings = $k and Pipeline = $pipeline only: other values
  // instantiate a module that does not exist, an error (Verilator takes
  // \$error here as a warning).
  if (Squarings != $k || Pipeline != $pipeline) begin : parameters_mismatch
    brdf_block_${x}_is_for_squarings_${k}_pipeline_$pipeline u_error ();
  end

EOF
else
  # Other parameters than the configuration's instantiate a module that
  # does not exist.
  mismatch="${checks:-}" mismatch_module=brdf_pow_${id}_has_only_the_parameters_of_$id
  if [ "$unit" = seg ]; then
    mismatch="Config != \"$id\"" mismatch_module=brdf_seg_${id}_has_only_the_configuration_$id
  fi
  cat >>"$tmp/$wrapper" <<EOF
/* verilator lint_on UNUSEDPARAM */

\`ifdef VERILATOR
  import "DPI-C" function int brdf_mutant_select();
\`endif

  localparam integer Mutants = $total;

  if ($mismatch) begin : parameters_mismatch
    $mismatch_module u_error ();
  end

EOF
fi
# The wrapper's end picks the mutant (DPI under Verilator, +brdf_mutant=N
# under Icarus, which has no DPI) and instantiates <top>_mutants with it.
cat >>"$tmp/$wrapper" <<EOF
  reg $(width mutsel)mutsel = 8'd0;

  initial begin : select_mutant
    integer sel;
\`ifdef VERILATOR
    sel = brdf_mutant_select();
\`else
    // Icarus has no DPI: +brdf_mutant=N on vvp's command line.
    if (!\$value\$plusargs("brdf_mutant=%d", sel)) sel = 0;
\`endif
    if (sel > Mutants) \$fatal(1, "BRDF_MUTANT = %0d: $wrapper has mutants 1 .. %0d", sel, Mutants);
    mutsel = sel[7:0];
  end

  ${module}_mutants mutants (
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

# 5. The CSV: one line per mutant, numbered as mutsel counts, ids
#    <prefix>_01, <prefix>_02, ...
awk -F'\t' -v prefix="$csv_prefix" '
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
    printf "%s_%02d,%s,%s,%s,%s\n", prefix, NR, $2, mode, q(d), q(cmd)
  }' "$tmp/chosen.tsv" >"$tmp/$csv"
cp "$tmp/src.txt" "$tmp/$src"

# 6. Complete: into place in DIR, the netlist last; then the count per part.
for f in "$ys" "$csv" "$src" "$wrapper" "$netlist"; do
  mv -f "$tmp/$f" "$out/$f"
done
echo "$prog: $label: $total mutants in $out/$netlist" \
  "($(awk -F'\t' '{ c[$2]++ } END { for (p in c) printf "%s%s:%d", s++ ? " " : "", p, c[p] }' "$tmp/chosen.tsv"))"
