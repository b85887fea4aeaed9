// The PROM words of the datapath proof (brdf_datapath_formal.sv): in place
// of rom/a_coeffs.v's module, a = the low BRDF_FORMAL_AW bits of the
// address, so that a free n reaches every a word.
`default_nettype none

/* verilator lint_off DECLFILENAME */
module brdf_prom_case (
  input  wire [`BRDF_N_BITS-1:0]     addr_i,
  output wire [`BRDF_FORMAL_AW-1:0] data_o
);

  assign data_o = addr_i[`BRDF_FORMAL_AW-1:0];

endmodule
/* verilator lint_on DECLFILENAME */

`default_nettype wire
