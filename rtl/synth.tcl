# Synthesis of brdf_block with Yosys:  yosys -c rtl/synth.tcl
#
# Environment (all optional):
#   BRDF_SYNTH      generic (default): synth; check -assert  (the ctest rtl_synth_yosys)
#                   ice40: synth_ice40 -dsp, ice40-nodsp: synth_ice40 without DSPs
#   BRDF_SQUARINGS  the Squarings parameter, 0 (default) .. 3
#   BRDF_PROM_FILE  the $readmemh image; default rom/a_coeffs.hex beside rtl/
#                   (rom/a_coeffs_k<K>.hex with BRDF_SQUARINGS=K > 0)
#   BRDF_SYNTH_JSON write the synthesized netlist there (e.g. for nextpnr-ice40)
#
# The image path is made absolute and set with chparam: Yosys 0.23 cannot
# parse a non-empty relative default path in a parameter, so PromFile
# defaults to "" in the RTL.
yosys -import

set rtl_dir [file dirname [file normalize [info script]]]
set flow generic
if {[info exists ::env(BRDF_SYNTH)] && $::env(BRDF_SYNTH) ne ""} { set flow $::env(BRDF_SYNTH) }
set squarings 0
if {[info exists ::env(BRDF_SQUARINGS)] && $::env(BRDF_SQUARINGS) ne ""} { set squarings $::env(BRDF_SQUARINGS) }
if {![string is integer -strict $squarings] || $squarings < 0 || $squarings > 3} {
  error "BRDF_SQUARINGS: expected 0..3, got $squarings"
}
set image a_coeffs.hex
if {$squarings > 0} { set image a_coeffs_k${squarings}.hex }
set prom [file join [file dirname $rtl_dir] rom $image]
if {[info exists ::env(BRDF_PROM_FILE)] && $::env(BRDF_PROM_FILE) ne ""} { set prom $::env(BRDF_PROM_FILE) }
set prom [file normalize $prom]
if {![file readable $prom]} { error "BRDF_PROM_FILE: cannot read $prom; expected the PROM image" }

# One module per file: every .v of rtl/ is part of the design.
foreach f [lsort [glob -directory $rtl_dir *.v]] {
  yosys "read_verilog -I$rtl_dir $f"
}
yosys "chparam -set PromFile \"$prom\" -set Squarings $squarings brdf_block"

switch -- $flow {
  generic     { yosys "synth -top brdf_block" }
  ice40       { yosys "synth_ice40 -dsp -top brdf_block" }
  ice40-nodsp { yosys "synth_ice40 -top brdf_block" }
  default     { error "BRDF_SYNTH: expected generic, ice40 or ice40-nodsp, got $flow" }
}
yosys "check -assert"
yosys "stat"
if {[info exists ::env(BRDF_SYNTH_JSON)] && $::env(BRDF_SYNTH_JSON) ne ""} {
  yosys "write_json $::env(BRDF_SYNTH_JSON)"
}
