// The pipelined block's registers (docs/pipeline.md): a line of N registers
// of W bits, q_o[i*W +: W] = d_i delayed i + 1 clock edges, each loading
// every cycle and reset asynchronously to 0, as every register of the
// block. One always block for every stage register of the pipelined path.
`default_nettype none

module brdf_delay #(parameter integer W = 1, parameter integer N = 1) (
  input  wire           clk_i,
  input  wire           rst_ni,
  input  wire [W-1:0]   d_i,
  output wire [N*W-1:0] q_o
);

  reg  [N*W-1:0]     q;
  // The line with its input below: its low N*W bits are the next state.
  wire [(N+1)*W-1:0] line = {q, d_i};

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) q <= {(N * W){1'b0}};
    else         q <= line[N*W-1:0];
  end

  assign q_o = q;

  // The oldest stage leaves the line.
  wire unused_oldest = ^line[(N+1)*W-1:N*W];

endmodule

`default_nettype wire
