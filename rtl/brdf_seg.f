// The segmented quadratic's RTL (docs/seg.md), paths from the repository root:
//   verilator --lint-only -Wall -f rtl/brdf_seg.f --top-module brdf_seg -GPromFile='"rom/seg/seg8.hex"'
//   iverilog -g2012 -Pyour_tb.PromFile='"rom/seg/seg8.hex"' -c rtl/brdf_seg.f your_tb.v
// With PromStyle = "case", add rom/seg/seg8.v (module brdf_prom_case).
+incdir+rtl
rtl/brdf_seg.v
rtl/brdf_seg_addr.v
rtl/brdf_seg_mul2.v
rtl/brdf_seg_rg.v
rtl/brdf_prom.v
