// RG of the segmented quadratic (docs/seg.md; seg_unit.h's RG stage): the
// registers of n and cos, holding what ADDR's multiplier takes, so that the
// clamp of n and 1 - c stay out of edge 2's path to the PROM:
//   n_q = n mapped to 1..1000 (0 as 1, above 1000 as 1000), the range flag
//   s_q = 1.0 - c, c = cos saturated to [0, 1.0] as brdf_rg2 saturates it (one
//   subtraction: off the critical path, it needs no chunked form)
// Every register resets to 0 but s_q, to 1.0: the c = 0 that brdf_rg2
// resets to, so that the outputs are 0 after a reset as brdf_block's.
`default_nettype none
`include "brdf_format.vh"

module brdf_seg_rg #(
  localparam integer NW   = `BRDF_N_BITS,
  localparam integer CosW = `BRDF_COS_BITS,
  localparam integer CW   = `BRDF_COS_FRAC + 1   // c and s: UQ1.16
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire [NW-1:0]   n_i,
  input  wire [CosW-1:0] cos_i,
  output wire [NW-1:0]   n_o,
  output wire [CW-1:0]   s_o,
  output wire            range_err_o
);

  localparam [NW-1:0] N_MIN = `BRDF_N_MIN;
  localparam [NW-1:0] N_MAX = `BRDF_N_MAX;
  localparam [CW-1:0] ONE   = {1'b1, {(CW - 1){1'b0}}};

  wire          below = n_i < N_MIN;
  wire          above = n_i > N_MAX;
  wire [NW-1:0] n_d   = below ? N_MIN : above ? N_MAX : n_i;
  // cos < 0 (the sign bit) gives 0, cos >= 1.0 (the integer bit) 1.0.
  wire [CW-1:0] c_d   = cos_i[CosW-1] ? {CW{1'b0}} : cos_i[CosW-2] ? ONE : cos_i[CW-1:0];
  wire [CW-1:0] s_d   = ONE - c_d;

  reg [NW-1:0] n_q;
  reg [CW-1:0] s_q;
  reg          range_err_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      n_q         <= {NW{1'b0}};
      s_q         <= ONE;  // 1 - c of brdf_rg2's reset c = 0: the zero flag, spec 0
      range_err_q <= 1'b0;
    end else begin
      n_q         <= n_d;
      s_q         <= s_d;
      range_err_q <= below || above;
    end
  end

  assign n_o         = n_q;
  assign s_o         = s_q;
  assign range_err_o = range_err_q;

endmodule

`default_nettype wire
