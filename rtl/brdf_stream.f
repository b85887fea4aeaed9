// brdf_stream (docs/stream.md), paths from the repository root:
//   verilator --lint-only -Wall -f rtl/brdf_stream.f --top-module brdf_stream -GPromFile='"rom/a_coeffs.hex"'
//   verilator --binary --timing -f rtl/brdf_stream.f -GPromFile='"rom/a_coeffs.hex"' your_tb.sv
//   iverilog -g2012 -Pyour_tb.PromFile='"rom/a_coeffs.hex"' -c rtl/brdf_stream.f your_tb.v
// (your_tb passes its PromFile on: the "file" PROM requires one).
// brdf_block.f's files and brdf_stream.v, written out: Icarus reads a nested
// -f/-c relative to the including list, Verilator relative to the working
// directory, so no one nested line serves both. ctest checks that this list
// is brdf_block.f's plus brdf_stream.v (tb/rtl/check_file_list.cmake).
+incdir+rtl
rtl/brdf_block.v
rtl/brdf_rg1.v
rtl/brdf_rg2.v
rtl/brdf_prom.v
rtl/brdf_mul1.v
rtl/brdf_add1.v
rtl/brdf_mul2.v
rtl/brdf_add2.v
rtl/brdf_clamp.v
rtl/brdf_square.v
rtl/brdf_one_minus.v
rtl/brdf_mul_split.v
rtl/brdf_mul_join.v
rtl/brdf_chunk_add.v
rtl/brdf_mul2_split.v
rtl/brdf_add2_csa.v
rtl/brdf_add2_chunks.v
rtl/brdf_add2_resolve.v
rtl/brdf_spec_select.v
rtl/brdf_square_join.v
rtl/brdf_delay.v
rtl/brdf_stream.v
