// brdf_stream (docs/stream.md), paths from the repository root:
//   verilator --lint-only -Wall -f rtl/brdf_stream.f --top-module brdf_stream -GPromFile='"rom/a_coeffs.hex"'
//   verilator --binary --timing -f rtl/brdf_stream.f -GPromFile='"rom/a_coeffs.hex"' your_tb.sv
//   iverilog -g2012 -Pyour_tb.PromFile='"rom/a_coeffs.hex"' -c rtl/brdf_stream.f your_tb.v
// (your_tb passes its PromFile on: the "file" PROM requires one).
// brdf_stream.v, and the block's parts found by their module names in rtl/
// (-y, one module per file named after it) rather than listed again:
// brdf_block.f cannot be nested, as Icarus reads a nested -f/-c relative to
// the including list, Verilator relative to the working directory, so no
// one nested line serves both. ctest checks that this list names
// brdf_stream.v alone, with rtl/ as its library (tb/rtl/check_file_list.cmake).
+incdir+rtl
-y rtl
+libext+.v
rtl/brdf_stream.v
