// RG1 of the paper's Fig. 1: holds the specular exponent n, which addresses
// the PROM as it is (the PROM maps n = 0 and n > NMax itself), and the range
// flag raised for those n.
`default_nettype none
`include "brdf_format.vh"

module brdf_rg1 #(
  parameter integer NW   = `BRDF_N_BITS,
  parameter integer NMin = `BRDF_N_MIN,
  parameter integer NMax = `BRDF_N_MAX
) (
  input  wire          clk_i,
  input  wire          rst_ni,
  input  wire [NW-1:0] n_i,
  output wire [NW-1:0] n_o,
  output wire          range_err_o
);

  // NMin and NMax as NW-bit codes, so the comparisons are of equal width.
  localparam [NW-1:0] N_MIN = NMin[NW-1:0];
  localparam [NW-1:0] N_MAX = NMax[NW-1:0];

  wire          range_err_d = (n_i < N_MIN) || (n_i > N_MAX);
  reg  [NW-1:0] n_q;
  reg           range_err_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      n_q         <= {NW{1'b0}};
      range_err_q <= 1'b0;
    end else begin
      n_q         <= n_i;
      range_err_q <= range_err_d;
    end
  end

  assign n_o         = n_q;
  assign range_err_o = range_err_q;

endmodule

`default_nettype wire
