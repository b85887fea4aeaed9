// The log2/exp2 pow unit's RTL (docs/pow.md), paths from the repository root:
//   verilator --lint-only -Wall -f rtl/brdf_pow.f --top-module brdf_pow
//   iverilog -g2012 -c rtl/brdf_pow.f your_tb.v
// Set the precision parameters and the table images (rom/pow/<id>_log2.hex,
// <id>_exp2.hex) of one configuration of model/golden/brdf/pow_unit.h;
// rom/pow/<id>.json lists them.
+incdir+rtl
rtl/brdf_pow.v
rtl/brdf_rg1.v
rtl/brdf_rg2.v
rtl/brdf_prom.v
rtl/brdf_pow_norm.v
rtl/brdf_pow_log2.v
rtl/brdf_pow_exp2.v
rtl/brdf_pow_interp.v
