# Proves with Yosys that the PROM's two styles are one circuit:
#   yosys -c tb/rtl/prom_style_equiv.tcl
# brdf_prom #(.Style("file"), .MemInitFile(image)) against
# brdf_prom #(.Style("case")) with the generated ROM module, for one
# Squarings, or for the segmented quadratic. brdf_block and brdf_seg pass
# PromStyle to their PROM and to nothing else, so this is the proof for the
# whole unit (the exhaustive run of the "case" unit checks the rest by
# simulation).
#
# Environment:
#   BRDF_SQUARINGS  0 (default) .. 3: the image set rom/a_coeffs[_kK].*
#   BRDF_PROM_SET   seg8: the segmented quadratic's rom/seg/seg8.* instead
#                   (its address width from the manifest's depth)
#   BRDF_ROM_V      the case ROM to prove; default that set's .v (a test
#                   plants a faulty copy here)
#
# The proof: both designs flattened, their ROMs mapped to logic and reduced
# to AND-inverter graphs (the same passes on both), joined in a miter, and
# SAT shows that from the second clock edge on, from any state and under any
# inputs, reset included, the two data outputs never differ. The first edge
# is skipped because the registers start in any state.
yosys -import

set root [file dirname [file dirname [file dirname [file normalize [info script]]]]]
set squarings 0
if {[info exists ::env(BRDF_SQUARINGS)] && $::env(BRDF_SQUARINGS) ne ""} { set squarings $::env(BRDF_SQUARINGS) }
if {![string is integer -strict $squarings] || $squarings < 0 || $squarings > 3} {
  error "BRDF_SQUARINGS: expected 0..3, got $squarings"
}
set base a_coeffs
if {$squarings > 0} { set base a_coeffs_k${squarings} }
set dir [file join $root rom]
if {[info exists ::env(BRDF_PROM_SET)] && $::env(BRDF_PROM_SET) ne ""} {
  if {$::env(BRDF_PROM_SET) ne "seg8"} { error "BRDF_PROM_SET: expected seg8, got $::env(BRDF_PROM_SET)" }
  set dir [file join $root rom seg]
  set base seg8
}
set image [file join $dir $base.hex]
set manifest [file join $dir $base.json]
set rom_v [file join $dir $base.v]
if {[info exists ::env(BRDF_ROM_V)] && $::env(BRDF_ROM_V) ne ""} { set rom_v [file normalize $::env(BRDF_ROM_V)] }
foreach f [list $image $manifest $rom_v] {
  if {![file readable $f]} { error "cannot read $f" }
}
# The word width (j above a) is the manifest's, and so is the address
# width where it names a depth (the block's PROM has the default, n's bits).
set fh [open $manifest]
set text [read $fh]
close $fh
if {![regexp {"word_bits": ([0-9]+)} $text -> word_bits]} {
  error "$manifest: field word_bits: expected an integer"
}
set addr_param ""
if {[regexp {"depth": ([0-9]+)} $text -> depth]} {
  set addr_bits 0
  while {(1 << $addr_bits) < $depth} { incr addr_bits }
  set addr_param "-set AddrW $addr_bits"
}

proc style_design {name style_params} {
  global root rom_v word_bits addr_param
  yosys "read_verilog -DSYNTHESIS -I$root/rtl $root/rtl/brdf_prom.v"
  yosys "read_verilog $rom_v"
  yosys "chparam -set DataW $word_bits $addr_param $style_params brdf_prom"
  yosys "hierarchy -check -top brdf_prom"
  yosys "proc; flatten; opt_clean"
  yosys "memory -nomap; memory_map; opt -full; techmap; abc -g AND; opt_clean"
  yosys "rename brdf_prom $name"
  yosys "design -stash $name"
}

style_design file_style "-set Style \"file\" -set MemInitFile \"$image\""
style_design case_style "-set Style \"case\""
design -copy-from file_style -as file_style file_style
design -copy-from case_style -as case_style case_style
async2sync
miter -equiv -flatten -make_outputs file_style case_style miter
hierarchy -top miter
sat -verify -prove trigger 0 -seq 2 -prove-skip 1 miter
