// The shell of the timing harness (brdf_timing_harness.v), written once for
// every design the sweep places and routes: it puts a design behind
// registers on both sides, so that every path of the design runs from a
// register to a register and the whole of it needs four pins (clk_i,
// rst_ni, din_i, dout_o), whatever its ports: the block has 31 inputs
// (clock and reset included) and 19 outputs, the UP5K's SG48 package 39 I/O
// pins.
//
//   din_i   shifted into a register of InW bits every clock: ins_o, which
//           drives the design's inputs
//   outs_i  the design's outputs, OutW bits: their XOR, registered, is dout_o
//
// Both sides are shallow (a shift register; a tree of three LUT levels for
// the block's 19 outputs), so the critical path is the design's own. The
// shell adds InW + 1 flip-flops and about OutW / 3 LUTs. InW >= 2.
`default_nettype none

module brdf_timing_shell #(
  parameter integer InW  = 2,
  parameter integer OutW = 1
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire            din_i,
  output wire [InW-1:0]  ins_o,
  input  wire [OutW-1:0] outs_i,
  output wire            dout_o
);

  reg  [InW-1:0] shift_q;
  reg            dout_q;
  wire [InW-1:0] shift_d = {shift_q[InW-2:0], din_i};
  wire           dout_d  = ^outs_i;

  // Both registers in one: the shift register above the output bit.
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) {shift_q, dout_q} <= {(InW + 1){1'b0}};
    else         {shift_q, dout_q} <= {shift_d, dout_d};
  end

  assign ins_o  = shift_q;
  assign dout_o = dout_q;

endmodule

`default_nettype wire
