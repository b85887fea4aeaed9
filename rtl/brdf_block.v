// The specular block of the paper's Fig. 1: cos^n(gamma) approximated by
// a*t^2 + (1 - a)*t, t = cos(gamma), a = a(n) from a PROM.
//
//   stage 1  rg1: n, range flag           rg2: c = saturate(cos)
//   stage 2  prom_a: a = PROM[n]          mul1: c^2            c copy
//   stage 3  add1: c^2 - c (comb.)        mul2: a * (c^2 - c)  c copy
//   stage 4  add2: + c + 1/2 LSB (comb.)  spec: round, clamp at 0
//   stage 4+i (i = 1 .. Squarings)  g_sq[i]: y^2 rounded when j >= i, else y
//
// The squarings (docs/accuracy.md) are the accuracy knob: Squarings = 0 is
// the paper's block, signal for signal; with Squarings = k the PROM word
// holds j (0..k, $clog2(k + 1) bits) above a, j is delayed alongside the
// data, and the latency is `BRDF_LATENCY + k.
//
// Latency `BRDF_LATENCY (+ Squarings) clock edges. Every register, data included, loads
// every cycle whether the sample is valid or not and resets asynchronously
// to 0, so the outputs are exactly the function of the inputs `BRDF_LATENCY
// cycles earlier, or 0 and not valid while a reset lies in between.
// model/golden/brdf/fixed.h is the bit-exact specification.
`default_nettype none
`include "brdf_format.vh"

module brdf_block #(
  parameter integer NW       = `BRDF_N_BITS,    // n: unsigned integer
  parameter integer CosW     = `BRDF_COS_BITS,  // cos: SQ1.f
  parameter integer AW       = `BRDF_A_WORD,    // PROM word a: UQ(AW-AF).AF
  parameter integer AFrac    = `BRDF_A_FRAC,
  parameter integer OutW     = `BRDF_OUT_BITS,  // spec: UQ1.f
  parameter         PromFile = "",              // $readmemh image: a(n), j above it;
                                                // required by the "file" style
  // Out of the waveforms, like the localparams they set, so that a block
  // without squarings traces exactly the paper's signals, in either style.
  /* verilator tracing_off */
  parameter integer Squarings = 0,              // squaring stages, 0 .. 3
  // "file": the PROM reads PromFile; "case": the PROM is the module
  // brdf_prom_case of rom/a_coeffs*.v (that of this Squarings), no file.
  parameter         PromStyle = "file"
  /* verilator tracing_on */
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire            in_valid_i,
  input  wire [NW-1:0]   n_i,
  input  wire [CosW-1:0] cos_i,
  output wire            out_valid_o,
  output wire [OutW-1:0] spec_o,
  output wire            range_err_o
);

  localparam integer COS_FRAC = CosW - 2;                // f: sign + 1 integer bit
  localparam integer RG2_W    = COS_FRAC + 1;            // c: UQ1.f
  localparam integer SQ_W     = 2 * RG2_W;               // c^2: UQ2.2f
  localparam integer DIFF_W   = 2 * COS_FRAC - 1;        // c^2 - c: SQ0.2f in [-1/4, 0]
  localparam integer PROD_W   = 1 + AW + DIFF_W;         // a (c^2 - c): signed product
  /* verilator tracing_off */
  localparam integer J_W      = $clog2(Squarings + 1);   // j: 0 .. Squarings
  localparam integer WORD_W   = AW + J_W;                // the PROM word: j above a
  /* verilator tracing_on */

  // A "file" PROM without an image holds undefined words, which every
  // simulator would pass on silently as x or 0: elaboration stops here,
  // naming the parameter, in every tool (Icarus 11 has no elaboration-time
  // $error). Left out where the PROM's words legitimately come from
  // elsewhere: the project's Verilated drivers name the image at run time
  // (BRDF_PROM_RUN_TIME_IMAGE, rtl/brdf_prom.v), and the formal proofs
  // (FORMAL, which read_verilog -formal defines) hold for any word. Yosys
  // elaborates each module it reads with its defaults, so a design that
  // instantiates the block reads it with read_verilog -defer (README).
`ifndef BRDF_PROM_RUN_TIME_IMAGE
`ifndef FORMAL
  if (PromStyle == "file" && PromFile == "") begin : g_no_prom_file
    brdf_block_PromFile_must_name_a_prom_image no_prom_file ();
  end
`endif
`endif

  // Stage 1
  wire [NW-1:0]    n_q;
  wire             range_err_q1;
  wire [RG2_W-1:0] c_q;
  reg              valid_q1;

  brdf_rg1 #(
    .NW (NW)
  ) rg1 (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .n_i         (n_i),
    .n_o         (n_q),
    .range_err_o (range_err_q1)
  );

  brdf_rg2 #(
    .CosW (CosW)
  ) rg2 (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .cos_i  (cos_i),
    .c_o    (c_q)
  );

  // Stage 2
  wire [WORD_W-1:0] a_q;  // the PROM word: a in [AW-1:0], j above it
  wire [SQ_W-1:0]  sq_d;
  reg  [SQ_W-1:0]  sq_q;
  reg  [RG2_W-1:0] c_q2;
  reg              valid_q2;
  reg              range_err_q2;

  brdf_prom #(
    .AddrW       (NW),
    .DataW       (WORD_W),
    .MemInitFile (PromFile),
    .Style       (PromStyle)
  ) prom_a (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .addr_i (n_q),
    .data_o (a_q)
  );

  brdf_mul1 #(
    .CW (RG2_W)
  ) mul1 (
    .c_i  (c_q),
    .sq_o (sq_d)
  );

  // Stage 3
  wire [DIFF_W-1:0] diff;
  wire [PROD_W-1:0] prod_d;
  reg  [PROD_W-1:0] prod_q;
  reg  [RG2_W-1:0]  c_q3;
  reg               valid_q3;
  reg               range_err_q3;

  brdf_add1 #(
    .CW (RG2_W)
  ) add1 (
    .sq_i   (sq_q),
    .c_i    (c_q2),
    .diff_o (diff)
  );

  brdf_mul2 #(
    .AW    (AW),
    .DiffW (DIFF_W)
  ) mul2 (
    .a_i    (a_q[AW-1:0]),
    .diff_i (diff),
    .prod_o (prod_d)
  );

  // Stage 4
  wire [PROD_W-1:0] sum;
  wire [OutW-1:0]   spec_d;
  reg  [OutW-1:0]   spec_q;
  reg               valid_q4;
  reg               range_err_q4;

  brdf_add2 #(
    .ProdW (PROD_W),
    .CW    (RG2_W),
    .AFrac (AFrac)
  ) add2 (
    .prod_i (prod_q),
    .c_i    (c_q3),
    .sum_o  (sum)
  );

  brdf_clamp #(
    .ProdW (PROD_W),
    .CW    (RG2_W),
    .AFrac (AFrac),
    .OutW  (OutW)
  ) spec (
    .sum_i  (sum),
    .spec_o (spec_d)
  );

  // The pipeline registers between the parts, and the valid and range
  // flags travelling alongside the data.
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q1     <= 1'b0;
      sq_q         <= {SQ_W{1'b0}};
      c_q2         <= {RG2_W{1'b0}};
      valid_q2     <= 1'b0;
      range_err_q2 <= 1'b0;
      prod_q       <= {PROD_W{1'b0}};
      c_q3         <= {RG2_W{1'b0}};
      valid_q3     <= 1'b0;
      range_err_q3 <= 1'b0;
      spec_q       <= {OutW{1'b0}};
      valid_q4     <= 1'b0;
      range_err_q4 <= 1'b0;
    end else begin
      valid_q1     <= in_valid_i;
      sq_q         <= sq_d;
      c_q2         <= c_q;
      valid_q2     <= valid_q1;
      range_err_q2 <= range_err_q1;
      prod_q       <= prod_d;
      c_q3         <= c_q2;
      valid_q3     <= valid_q2;
      range_err_q3 <= range_err_q2;
      spec_q       <= spec_d;
      valid_q4     <= valid_q3;
      range_err_q4 <= range_err_q3;
    end
  end

  // Simulation-only range checks (docs/stability.md): every intermediate of
  // the datapath within the range docs/arithmetic.md derives, sampled at the
  // clock edge (the values are settled then) in every simulator; synthesis
  // does not see them. They add no signal: the wide values are the parts'
  // own (add1.diff_full, add2.c_and_half). The registers and the
  // combinational adders are checked, not the parts' outputs that load the
  // registers: a value out of range shows a cycle later, and checking both
  // slows the bare Verilated block by about 16 % instead of 5 %. An x (Icarus before the first reset) fails no
  // check: the x/z checks of the testbenches cover x.
`ifndef SYNTHESIS
  always @(posedge clk_i) begin
    // RG2: 0 .. 1.0 (its copies c_q2, c_q3 load from it).
    if (c_q > {1'b1, {COS_FRAC{1'b0}}}) $error("RG2 c_q = 0x%h above 1.0", c_q);
    // MUL1: c^2 in 0 .. 1.0 (2^2f).
    if (sq_q > {2'b01, {(2 * COS_FRAC){1'b0}}}) $error("MUL1 sq_q = 0x%h above 1.0", sq_q);
    // ADD1: the full difference in [-1/4, 0], so that the DIFF_W bits kept
    // are exact: 0, or negative with every bit from DIFF_W - 1 up set.
    if (!(add1.diff_full == 0 || &add1.diff_full[SQ_W:DIFF_W-1]))
      $error("ADD1 diff = 0x%h (full 0x%h) outside [-1/4, 0]", diff, add1.diff_full);
    // MUL2: a (c^2 - c) in [-2^(PROD_W-2), 0], i.e. |a| < 2^AW times
    // |c^2 - c| <= 2^(2f-2): 0, or negative with the top two bits set.
    if (!(prod_q == 0 || &prod_q[PROD_W-1:PROD_W-2]))
      $error("MUL2 prod_q = 0x%h outside [-2^%0d, 0]", prod_q, PROD_W - 2);
    // ADD2: at most c + 1/2 LSB (prod <= 0), at least the product's minimum.
    if (sum[PROD_W-1] ? !(&sum[PROD_W-1:PROD_W-2]) : (sum > add2.c_and_half))
      $error("ADD2 sum = 0x%h outside [-2^%0d, c + 1/2 LSB]", sum, PROD_W - 2);
    // CLAMP, the output register: 0 .. 1.0.
    if (spec_q > {1'b1, {(OutW - 1){1'b0}}}) $error("CLAMP spec_q = 0x%h above 1.0", spec_q);
  end
`endif

  // Stages 5 .. 4 + Squarings: one block g_sq[i] per squaring stage, each
  // with its part and its registers (none for Squarings = 0). Stage i reads
  // stage i - 1's registers; stage 1 reads stage 4's and holds the j field's
  // copy beside stage 3 (g_first.j_q3). The genvar is declared apart and
  // counted with i + 1: the RTL is Verilog-2005, which Yosys reads without -sv.
  genvar i;
  for (i = 1; i <= Squarings; i = i + 1) begin : g_sq
    reg  [J_W-1:0]  j_q;  // beside this stage's input
    wire [OutW-1:0] y_d;
    reg  [OutW-1:0] y_q;
    reg             valid_q;
    reg             range_err_q;
    // The previous stage's registers: names only, the waveforms show them
    // where they are held.
    /* verilator tracing_off */
    wire [J_W-1:0]  j_prev;
    wire [OutW-1:0] y_prev;
    wire            valid_prev;
    wire            range_err_prev;
    /* verilator tracing_on */

    if (i == 1) begin : g_first
      reg [J_W-1:0] j_q3;

      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) j_q3 <= {J_W{1'b0}};
        else         j_q3 <= a_q[AW +: J_W];
      end

      assign j_prev         = j_q3;
      assign y_prev         = spec_q;
      assign valid_prev     = valid_q4;
      assign range_err_prev = range_err_q4;
    end else begin : g_next
      assign j_prev         = g_sq[i-1].j_q;
      assign y_prev         = g_sq[i-1].y_q;
      assign valid_prev     = g_sq[i-1].valid_q;
      assign range_err_prev = g_sq[i-1].range_err_q;
    end

    brdf_square #(
      .CW    (OutW),
      .JW    (J_W),
      .Stage (i)
    ) square (
      .y_i (y_prev),
      .j_i (j_q),
      .y_o (y_d)
    );

    always @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        j_q         <= {J_W{1'b0}};
        y_q         <= {OutW{1'b0}};
        valid_q     <= 1'b0;
        range_err_q <= 1'b0;
      end else begin
        j_q         <= j_prev;
        y_q         <= y_d;
        valid_q     <= valid_prev;
        range_err_q <= range_err_prev;
      end
    end

`ifndef SYNTHESIS
    // The squarer (docs/stability.md): y^2 + 1/2 LSB below 2^(2f+1), its
    // top bit 0, and the stage's register within 0 .. 1.0.
    always @(posedge clk_i) begin
      if (square.sq_half[2 * OutW - 1])
        $error("sq%0d square.sq_half = 0x%h, top bit set", i, square.sq_half);
      if (y_q > {1'b1, {(OutW - 1){1'b0}}}) $error("sq%0d y_q = 0x%h above 1.0", i, y_q);
    end
`endif
  end

  // The outputs: the last stage's registers. A Squarings above 3, beyond
  // the models, leaves them undriven, which lint and synthesis refuse.
  if (Squarings == 0) begin : g_out_paper
    assign out_valid_o = valid_q4;
    assign spec_o      = spec_q;
    assign range_err_o = range_err_q4;
  end else if (Squarings <= 3) begin : g_out_sq
    assign out_valid_o = g_sq[Squarings].valid_q;
    assign spec_o      = g_sq[Squarings].y_q;
    assign range_err_o = g_sq[Squarings].range_err_q;
  end

endmodule

`default_nettype wire
