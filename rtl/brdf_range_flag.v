// The pipelined block's range flag of n (docs/pipeline.md): n outside
// BRDF_N_MIN .. BRDF_N_MAX, once `loaded_i` says that n_i holds a
// sample (RG1's reset value raises no flag).
//
// Compared bit by bit, not with < and >: Yosys maps those to a carry
// chain, which behind RG1's register set the UP5K's clock (13.7 ns); as
// plain logic abc finds a tree of a few LUTs.
`default_nettype none
`include "brdf_format.vh"

module brdf_range_flag #(
  parameter integer NW = `BRDF_N_BITS
) (
  input  wire [NW-1:0] n_i,
  input  wire          loaded_i,  // n_i holds a sample
  output wire          range_err_o
);

  // The limits of brdf_format.vh as NW-bit codes, of n_i's width.
  localparam [NW-1:0] N_MIN = `BRDF_N_MIN;
  localparam [NW-1:0] N_MAX = `BRDF_N_MAX;

  // v > limit and v < limit, from the least significant bit up: above the
  // bits seen so far, bit b decides where it differs from the limit's.
  function automatic above(input [NW-1:0] v, input [NW-1:0] limit);
    integer b;
    begin
      above = 1'b0;
      for (b = 0; b < NW; b = b + 1) above = limit[b] ? (v[b] & above) : (v[b] | above);
    end
  endfunction

  function automatic below(input [NW-1:0] v, input [NW-1:0] limit);
    integer b;
    begin
      below = 1'b0;
      for (b = 0; b < NW; b = b + 1) below = limit[b] ? (~v[b] | below) : (~v[b] & below);
    end
  endfunction

  assign range_err_o = loaded_i && (below(n_i, N_MIN) || above(n_i, N_MAX));

endmodule

`default_nettype wire
