// Timing harness for place and route: brdf_block behind registers on both
// sides, so that every path of the block runs from a register to a register
// and the whole design needs four pins: the block has 31 inputs (clock and
// reset included) and 19 outputs, and the UP5K's SG48 package 39 I/O pins.
//
//   din_i   shifted into a register of 1 + NW + CosW bits every clock, which
//           drives in_valid_i, n_i and cos_i
//   dout_o  the XOR of every output bit of the block, registered
//
// Both sides are shallow (a shift register; a tree of three LUT levels), so
// the critical path is the block's own. The harness adds 1 + NW + CosW + 1
// flip-flops and about (OutW + 2) / 3 LUTs.
//
// brdf_stream_timing_harness.v does the same for the stream wrapper.
`default_nettype none
`include "brdf_format.vh"

module brdf_timing_harness #(
  parameter integer NW        = `BRDF_N_BITS,
  parameter integer CosW      = `BRDF_COS_BITS,
  parameter integer AW        = `BRDF_A_WORD,
  parameter integer AFrac     = `BRDF_A_FRAC,
  parameter integer OutW      = `BRDF_OUT_BITS,
  parameter integer Squarings = 0,
  parameter         PromFile  = ""
) (
  input  wire clk_i,
  input  wire rst_ni,
  input  wire din_i,
  output wire dout_o
);

  localparam integer IN_W  = 1 + NW + CosW;  // in_valid_i, n_i, cos_i
  localparam integer OUT_W = 2 + OutW;       // out_valid_o, range_err_o, spec_o

  reg  [IN_W-1:0]  shift_q;
  wire [IN_W-1:0]  shift_d = {shift_q[IN_W-2:0], din_i};
  wire             out_valid;
  wire             range_err;
  wire [OutW-1:0]  spec;
  wire [OUT_W-1:0] outs = {out_valid, range_err, spec};
  wire             dout_d = ^outs;
  reg              dout_q;

  brdf_block #(
    .NW        (NW),
    .CosW      (CosW),
    .AW        (AW),
    .AFrac     (AFrac),
    .OutW      (OutW),
    .PromFile  (PromFile),
    .Squarings (Squarings)
  ) dut (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .in_valid_i  (shift_q[IN_W-1]),
    .n_i         (shift_q[NW+CosW-1:CosW]),
    .cos_i       (shift_q[CosW-1:0]),
    .out_valid_o (out_valid),
    .spec_o      (spec),
    .range_err_o (range_err)
  );

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      shift_q <= {IN_W{1'b0}};
      dout_q  <= 1'b0;
    end else begin
      shift_q <= shift_d;
      dout_q  <= dout_d;
    end
  end

  assign dout_o = dout_q;

endmodule

`default_nettype wire
