# What tb/mutation/rtl_mutants.sh (brdf_block) and pow_mutants.sh (the pow
# unit) share: drawing mutants from Yosys's `mutate -list`, one per part at
# least twice, and building them all into ONE netlist whose mutsel input
# picks the mutant (0 = the unmutated design). Sourced, not run; the caller
# sets prog, root, out and tmp and defines die().

# pathok PATH: the paths go into Yosys command lines unquoted.
pathok() { [[ $1 =~ ^[A-Za-z0-9_./+-]+$ ]] || die "path '$1' has characters Yosys commands cannot take"; }

# mutants_check_count_seed COUNT SEED: mutsel is 8 bits wide, 0 the
# unmutated design.
mutants_check_count_seed() {
  [[ $1 =~ ^[0-9]{1,3}$ ]] && [ "$1" -ge 1 ] && [ "$1" -le 255 ] ||
    die "--count: expected 1..255, got '$1'"
  [[ $2 =~ ^[0-9]{1,9}$ ]] || die "--seed: expected a non-negative integer, got '$2'"
  command -v yosys >/dev/null || die "yosys not found in PATH"
}

# mutants_out_dir: creates $out and makes it absolute.
mutants_out_dir() {
  pathok "$root"
  pathok "$out"
  mkdir -p -- "$out" 2>/dev/null || die "cannot create the output directory '$out'"
  out=$(cd -- "$out" && pwd)
  pathok "$out"
}

# ys STEP SCRIPT: run it, or fail with the first error line of the log.
ys() {
  if ! (cd "$root" && yosys -q -l "$tmp/$1.log" -s "$2" >/dev/null 2>&1); then
    msg=$(grep -m1 -E 'ERROR|rror:' "$tmp/$1.log" 2>/dev/null || true)
    die "Yosys failed ($1 step): ${msg:-see yosys -s $2}"
  fi
}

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

# mutants_choose COUNT PARTS [PART_LIST...]: $tmp/chosen.tsv from
# $tmp/all.tsv in mutate's order (best spread first), but a slot is left
# for every mutant still missing from a part (2 each), taken from the
# part's own list (files in $tmp) where one is given. Sets total.
mutants_choose() {
  local count=$1 parts=$2
  shift 2
  (cd "$tmp" && awk -F'\t' -v n="$count" -v parts="$parts" '
    BEGIN { np = split(parts, P, " "); for (i = 1; i <= np; i++) need[P[i]] = 2; d = 2 * np; r = n }
    ($1 in seen) || !($2 in need) { next }
    FILENAME == "all.tsv" && (r <= 0 || (need[$2] == 0 && r <= d)) { next }
    FILENAME != "all.tsv" && need[$2] == 0 { next }
    { print; seen[$1] = 1; r--; if (need[$2] > 0) { need[$2]--; d-- } }
    END { for (p in need) if (need[p] > 0) { print "part " p ": fewer than 2 mutants" > "/dev/stderr"; exit 1 } }
  ' all.tsv "$@") >"$tmp/chosen.tsv" 2>"$tmp/chosen.err" || die "$(cat "$tmp/chosen.err")"
  total=$(wc -l <"$tmp/chosen.tsv")
}

# mutants_apply MODULE YS NETLIST: every chosen mutant in one design, active
# when mutsel == its number (the commands written to $tmp/YS), module MODULE
# renamed MODULE_mutants, written to $tmp/NETLIST.
mutants_apply() {
  local module=$1 script=$2 net=$tmp/$3
  awk -F'\t' '{ line = $12; sub(/^mutate /, "mutate -ctrl mutsel 8 " NR " ", line); print line }' \
    "$tmp/chosen.tsv" >"$tmp/$script"
  # A cnot mutant feeds one bit of a net from another bit of the same net,
  # and the net can be driven through aliases (which splitnets -driver
  # misses): splitnets makes every net but the ports one wire per bit, or
  # Verilator sees a word-level loop (UNOPTFLAT). No opt_clean: it would
  # drop a mutant's logic on a bit nothing reads, and leave the net undriven.
  cat >"$tmp/apply.ys" <<EOF
read_rtlil $tmp/base.il
script $tmp/$script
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
}

# mutants_csv ID_PREFIX CSV: one line per mutant, numbered as mutsel counts,
# ids ID_PREFIX_01, ID_PREFIX_02, ...
mutants_csv() {
  awk -F'\t' -v prefix="$1" '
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
    }' "$tmp/chosen.tsv" >"$tmp/$2"
}

# width PORT: the netlist $net's width of PORT ("[W:0] ", or nothing).
width() { awk -v p="$1" '$1 ~ /^(input|output)$/ && $NF == p ";" { print (NF == 3 ? $2 " " : "") }' "$net"; }

# mutants_check_ports: the netlist $net has the block's ports and mutsel.
mutants_check_ports() {
  local p
  for p in clk_i rst_ni in_valid_i n_i cos_i out_valid_o spec_o range_err_o mutsel; do
    grep -q -E "^ *(input|output) (\[[0-9]+:0\] )?$p;" "$net" || die "netlist lacks port $p"
  done
}

# mutants_ports: the wrapper's ports, brdf_block's, with the netlist's widths.
mutants_ports() {
  cat <<EOF
  input  wire $(width clk_i)clk_i,
  input  wire $(width rst_ni)rst_ni,
  input  wire $(width in_valid_i)in_valid_i,
  input  wire $(width n_i)n_i,
  input  wire $(width cos_i)cos_i,
  output wire $(width out_valid_o)out_valid_o,
  output wire $(width spec_o)spec_o,
  output wire $(width range_err_o)range_err_o
EOF
}

# mutants_select_and_instance MODULE FILE: the wrapper's end, which picks
# the mutant (DPI under Verilator, +brdf_mutant=N under Icarus, which has no
# DPI) and instantiates MODULE_mutants with it; FILE names the wrapper in
# the message. The caller has declared the ports and Mutants.
mutants_select_and_instance() {
  cat <<EOF
  reg $(width mutsel)mutsel = 8'd0;

  initial begin : select_mutant
    integer sel;
\`ifdef VERILATOR
    sel = brdf_mutant_select();
\`else
    // Icarus has no DPI: +brdf_mutant=N on vvp's command line.
    if (!\$value\$plusargs("brdf_mutant=%d", sel)) sel = 0;
\`endif
    if (sel > Mutants) \$fatal(1, "BRDF_MUTANT = %0d: $2 has mutants 1 .. %0d", sel, Mutants);
    mutsel = sel[7:0];
  end

  $1_mutants mutants (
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
}

# mutants_finish LABEL FILE...: into place in $out, the netlist (the last
# FILE) last; then the count per part.
mutants_finish() {
  local label=$1 f
  shift
  for f in "$@"; do
    mv -f "$tmp/$f" "$out/$f"
  done
  echo "$prog: $label: $total mutants in $out/${!#}" \
    "($(awk -F'\t' '{ c[$2]++ } END { for (p in c) printf "%s%s:%d", s++ ? " " : "", p, c[p] }' "$tmp/chosen.tsv"))"
}
