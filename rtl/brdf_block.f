// The block's RTL for any simulator or flow, paths from the repository root:
//   verilator --lint-only -Wall -f rtl/brdf_block.f --top-module brdf_block -GPromFile='"rom/a_coeffs.hex"'
//   verilator --binary --timing -f rtl/brdf_block.f -GPromFile='"rom/a_coeffs.hex"' your_tb.sv
//   iverilog -g2012 -Pyour_tb.PromFile='"rom/a_coeffs.hex"' -c rtl/brdf_block.f your_tb.v
// (your_tb passes its PromFile on: the "file" PROM requires one).
// One module per file: this list names every .v of rtl/ but the stream
// wrapper's (brdf_stream.f adds it) and the pow unit's (brdf_pow.f). ctest
// checks all three lists (tb/rtl/check_file_list.cmake), and the CMake build
// reads its sources from it (rtl/CMakeLists.txt). With PromStyle = "case",
// add the case ROM of the block's Squarings, rom/a_coeffs*.v.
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
rtl/brdf_join_chunks.v
rtl/brdf_join_select.v
rtl/brdf_chunk_add.v
rtl/brdf_mul2_split.v
rtl/brdf_add2_csa.v
rtl/brdf_add2_chunks.v
rtl/brdf_add2_resolve.v
rtl/brdf_spec_select.v
rtl/brdf_square_join.v
rtl/brdf_delay.v
rtl/brdf_range_flag.v
