// One segment of a pow-unit table evaluated (docs/pow.md): the word of the
// segment (c0 in the low C0W bits, c1 above, c2 above that for Degree 2,
// c2 the magnitude of the negative square coefficient) at x = r / 2^RemW,
// rounded once, half up:
//   Degree 1: y = c0 + floor((c1 r + 2^(RemW-1)) / 2^RemW)
//   Degree 2: y = c0 + floor((c1 r 2^RemW - c2 r^2 + 2^(2 RemW - 1)) / 2^(2 RemW))
// One register stage: the products (and c0) load at the clock edge after
// word_i and r_i; y_o is the sum of those registers, combinational.
// The table generator guarantees c1 >= 2 c2, so the Degree 2 sum is never
// negative and y never exceeds c0 + c1.
`default_nettype none

module brdf_pow_interp #(
  parameter  integer Degree = 1,    // 1 or 2
  parameter  integer RemW   = 8,    // bits of r
  parameter  integer C0W    = 16,
  parameter  integer C1W    = 12,
  parameter  integer C2W    = 1,    // Degree 2: the width of c2; ignored for Degree 1
  localparam integer WORD_W = C0W + C1W + (Degree == 2 ? C2W : 0),
  localparam integer YW     = C0W + 1  // y <= c0 + c1 = the next segment's c0 <= 2^C0W
) (
  input  wire              clk_i,
  input  wire              rst_ni,
  input  wire [WORD_W-1:0] word_i,
  input  wire [RemW-1:0]   r_i,
  output wire [YW-1:0]     y_o
);

  localparam integer LIN_W = C1W + RemW;  // c1 r

  wire [C0W-1:0]   c0 = word_i[C0W-1:0];
  wire [C1W-1:0]   c1 = word_i[C0W +: C1W];
  wire [LIN_W-1:0] lin_d = {{RemW{1'b0}}, c1} * {{C1W{1'b0}}, r_i};
  reg  [C0W-1:0]   c0_q;
  reg  [LIN_W-1:0] lin_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      c0_q  <= {C0W{1'b0}};
      lin_q <= {LIN_W{1'b0}};
    end else begin
      c0_q  <= c0;
      lin_q <= lin_d;
    end
  end

  if (Degree == 1) begin : g_linear
    // c1 r + 1/2 in LIN_W + 1 bits, then the integer part.
    localparam [LIN_W:0] HALF = {{LIN_W{1'b0}}, 1'b1} << (RemW - 1);
    wire [LIN_W:0] sum  = {1'b0, lin_q} + HALF;
    wire [C1W:0]   frac = sum[LIN_W:RemW];

    assign y_o = {1'b0, c0_q} + {{(YW - C1W - 1){1'b0}}, frac};

    // Below the binary point: dropped by the rounding.
    wire unused_bits = ^sum[RemW-1:0];
  end else if (Degree == 2) begin : g_square
    localparam integer SQ_W  = 2 * RemW;          // r^2
    localparam integer T2_W  = C2W + SQ_W;        // c2 r^2
    localparam integer NUM_W = LIN_W + RemW + 1;  // c1 r 2^RemW + 1/2, one bit of carry

    wire [C2W-1:0]  c2 = word_i[C0W + C1W +: C2W];
    wire [SQ_W-1:0] sq_d = {{RemW{1'b0}}, r_i} * {{RemW{1'b0}}, r_i};
    reg  [C2W-1:0]  c2_q;
    reg  [SQ_W-1:0] sq_q;

    always @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        c2_q <= {C2W{1'b0}};
        sq_q <= {SQ_W{1'b0}};
      end else begin
        c2_q <= c2;
        sq_q <= sq_d;
      end
    end

    localparam [NUM_W-1:0] HALF = {{(NUM_W - 1){1'b0}}, 1'b1} << (SQ_W - 1);
    wire [T2_W-1:0]  t2   = {{SQ_W{1'b0}}, c2_q} * {{C2W{1'b0}}, sq_q};
    wire [NUM_W-1:0] lin  = {1'b0, lin_q, {RemW{1'b0}}};
    // c2 r^2 < 2^(C2W + SQ_W) <= 2^NUM_W: the widths fit (C2W <= C1W).
    wire [NUM_W-1:0] num  = lin - {{(NUM_W - T2_W){1'b0}}, t2} + HALF;
    wire [C1W:0]     frac = num[NUM_W-1:SQ_W];

    assign y_o = {1'b0, c0_q} + {{(YW - C1W - 1){1'b0}}, frac};

    // Below the binary point: dropped by the rounding.
    wire unused_bits = ^num[SQ_W-1:0];
  end else begin : g_bad_degree
    // Elaboration stops here, naming the fault, in every tool.
    brdf_pow_degree_must_be_1_or_2 bad_degree ();
  end

endmodule

`default_nettype wire
