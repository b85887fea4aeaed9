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
// Pipeline = 1 is the block at full speed (docs/pipeline.md): the same
// output bits from registers placed inside the arithmetic, so that no
// carry chain but ADD1's is longer than 10 bits, none has logic behind it
// before its register, and no multiplier is wider than 16 x 12:
//
//   stage 1  rg1, rg2 as above
//   stage 2  prom_a: a      e_q2: 1 - c                (ADD1 first)
//   stage 3  m_lo_q3, m_hi_q3: c (1 - c) in two pieces  (MUL1)
//   stage 4  m_low_q4, m_top0_q4, m_top1_q4: the pieces' sum in two chunks,
//            the upper one for either carry in
//   stage 5  p00_q5 .. p11_q5: the upper chunk picked, a c (1 - c) in four
//            pieces (MUL2)
//   stage 6  sum_q6, carry_q6: c + 1/2 LSB - a c (1 - c), carry-save (ADD2)
//   stage 7  the chunks of that sum, for either carry in
//   stage 8  the true carry into the output bits, both candidates
//   stage 9  spec: the candidate of the carry, clamped at 0 (CLAMP)
//   stage 9 + 2i - 1, 9 + 2i (i = 1 .. Squarings)  g_sq[i]: y^2 in two
//            pieces, then joined, rounded, and used when j >= i
//
// The latency is `BRDF_LATENCY_PIPELINED (+ 2 Squarings); the paper's
// registers of stages 2 and 3 (sq_q .. range_err_q3) stay 0, and spec_q,
// valid_q4 and range_err_q4 hold stage 9's results. Pipeline = 1 takes
// the default widths only.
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
  // 0: the paper's block; 1: registers inside the arithmetic (see above).
  parameter integer Pipeline  = 0,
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

  if (Pipeline != 0 && Pipeline != 1) begin : g_bad_pipeline
    brdf_block_Pipeline_must_be_0_or_1 bad_pipeline ();
  end
  if (Pipeline == 1 && (NW != `BRDF_N_BITS || CosW != `BRDF_COS_BITS || AW != `BRDF_A_WORD ||
                        AFrac != `BRDF_A_FRAC || OutW != `BRDF_OUT_BITS)) begin : g_bad_widths
    brdf_block_Pipeline_needs_the_default_widths bad_widths ();
  end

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
  // flags travelling alongside the data. Stages 2 and 3 are the paper's
  // alone: with Pipeline = 1 they keep their reset value.
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q1     <= 1'b0;
    end else begin
      valid_q1     <= in_valid_i;
    end
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sq_q         <= {SQ_W{1'b0}};
      c_q2         <= {RG2_W{1'b0}};
      valid_q2     <= 1'b0;
      range_err_q2 <= 1'b0;
      prod_q       <= {PROD_W{1'b0}};
      c_q3         <= {RG2_W{1'b0}};
      valid_q3     <= 1'b0;
      range_err_q3 <= 1'b0;
    end else if (Pipeline == 0) begin
      sq_q         <= sq_d;
      c_q2         <= c_q;
      valid_q2     <= valid_q1;
      range_err_q2 <= range_err_q1;
      prod_q       <= prod_d;
      c_q3         <= c_q2;
      valid_q3     <= valid_q2;
      range_err_q3 <= range_err_q2;
    end
  end

  // Stage 4 of the paper, stage 9 of the pipelined block: the quadratic's
  // result, from either path (g_pipe drives the wires with Pipeline = 1).
  /* verilator tracing_off */
  wire [OutW-1:0] spec_in;
  wire            valid_in;
  wire            range_err_in;
  /* verilator tracing_on */

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      spec_q       <= {OutW{1'b0}};
      valid_q4     <= 1'b0;
      range_err_q4 <= 1'b0;
    end else begin
      spec_q       <= spec_in;
      valid_q4     <= valid_in;
      range_err_q4 <= range_err_in;
    end
  end

  if (Pipeline == 0) begin : g_paper_out
    assign spec_in      = spec_d;
    assign valid_in     = valid_q3;
    assign range_err_in = range_err_q3;
  end else begin : g_pipe
    // Stages 2 .. 8 (see the top): each part's result in a brdf_delay
    // register named after it, and beside it in lines the copies of c, of
    // the PROM word, of j and of the flags; stage 9 is spec_q above.
    //
    // The range flag of n from RG1's register, a stage later than the
    // paper's: the comparison of n_i in stage 1 sits behind the input
    // routing, 17 ns on the UP5K (docs/pipeline.md). n_loaded: n_q holds a
    // sample, not its reset value (whose flag is 0, as RG1's).
    wire               n_loaded, range_err_n;
    brdf_range_flag #(
      .NW (NW)
    ) range_flag (.n_i (n_q), .loaded_i (n_loaded), .range_err_o (range_err_n));
    // The lines: after stage s, bits (s - 2) W +: W (c: stages 2 .. 5, the
    // word: 3 and 4, the flags: 2 .. 8).
    wire [4*RG2_W-1:0] c_line;
    wire [2*WORD_W-1:0] a_line;
    wire [6:0]         valid_line, range_err_line;
    wire [RG2_W-1:0]   c_q5 = c_line[3*RG2_W +: RG2_W];
    wire [WORD_W-1:0]  a_q4 = a_line[WORD_W +: WORD_W];

    brdf_delay #(.W (1)) n_loaded_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (1'b1), .q_o (n_loaded));
    brdf_delay #(.W (RG2_W), .N (4)) c_line_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (c_q), .q_o (c_line));
    brdf_delay #(.W (WORD_W), .N (2)) a_line_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (a_q), .q_o (a_line));
    brdf_delay #(.W (1), .N (7)) valid_line_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i (valid_q1), .q_o (valid_line)
    );
    brdf_delay #(.W (1), .N (7)) range_err_line_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i (range_err_n), .q_o (range_err_line)
    );

    // Stage 2, ADD1: 1 - c.
    wire [RG2_W-1:0] e_d, e_q2;
    brdf_one_minus #(.CW (RG2_W)) add1 (.c_i (c_q), .e_o (e_d));
    brdf_delay #(.W (RG2_W)) e_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (e_d), .q_o (e_q2));

    // Stage 3, MUL1: c (1 - c) in two pieces. c = 1.0 or e = 1.0 leaves
    // the other 0 below 1.0: 16 bits hold both factors, and their product
    // is c (1 - c) (docs/pipeline.md).
    wire [27:0] m_lo_d, m_lo_q3;
    wire [19:0] m_hi_d, m_hi_q3;
    brdf_mul_split #(.F (COS_FRAC), .Split (12)) mul1 (
      .x_i (c_line[COS_FRAC-1:0]), .y_i (e_q2[COS_FRAC-1:0]), .lo_o (m_lo_d), .hi_o (m_hi_d)
    );
    brdf_delay #(.W (28)) m_lo_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (m_lo_d), .q_o (m_lo_q3));
    brdf_delay #(.W (20)) m_hi_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (m_hi_d), .q_o (m_hi_q3));

    // Stage 4: the pieces' sum in two chunks, the upper one for either
    // carry in (m = c (1 - c) <= 1/4: 2f - 1 bits hold it); stage 5 picks
    // it in front of MUL2.
    localparam integer M_LOW_W = 12 + 10, M_TOP_W = DIFF_W - M_LOW_W;
    wire [M_LOW_W:0]   m_low_d, m_low_q4;
    wire [M_TOP_W-1:0] m_top0_d, m_top0_q4, m_top1_d, m_top1_q4;
    brdf_join_chunks #(.F (COS_FRAC), .Split (12), .PW (DIFF_W)) mul1_join (
      .lo_i (m_lo_q3), .hi_i (m_hi_q3), .low_o (m_low_d), .top0_o (m_top0_d), .top1_o (m_top1_d)
    );
    brdf_delay #(.W (M_LOW_W + 1)) m_low_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i (m_low_d), .q_o (m_low_q4)
    );
    brdf_delay #(.W (M_TOP_W)) m_top0_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i (m_top0_d), .q_o (m_top0_q4)
    );
    brdf_delay #(.W (M_TOP_W)) m_top1_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i (m_top1_d), .q_o (m_top1_q4)
    );

    // Stage 5, MUL2: m's upper chunk picked, then a c (1 - c) in four
    // pieces, a register each: each a waveform signal of its own, and one
    // word of the Verilated model (at most 64 bits).
    wire [DIFF_W-1:0] m;
    brdf_join_select #(.LowW (M_LOW_W), .TopW (M_TOP_W)) mul1_select (
      .low_i (m_low_q4), .top0_i (m_top0_q4), .top1_i (m_top1_q4), .prod_o (m)
    );
    wire [27:0] p00_d, p00_q5, p10_d, p10_q5;
    wire [26:0] p01_d, p01_q5, p11_d, p11_q5;
    brdf_mul2_split #(.AW (AW), .MW (DIFF_W)) mul2 (
      .a_i (a_q4[AW-1:0]), .m_i (m),
      .p00_o (p00_d), .p01_o (p01_d), .p10_o (p10_d), .p11_o (p11_d)
    );
    brdf_delay #(.W (28)) p00_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (p00_d), .q_o (p00_q5));
    brdf_delay #(.W (27)) p01_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (p01_d), .q_o (p01_q5));
    brdf_delay #(.W (28)) p10_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (p10_d), .q_o (p10_q5));
    brdf_delay #(.W (27)) p11_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (p11_d), .q_o (p11_q5));

    // Stage 6, ADD2: c + 1/2 LSB - a c (1 - c) as a carry-save pair.
    wire [PROD_W-1:0] sum_d, sum_q6, carry_d, carry_q6;
    brdf_add2_csa #(.AW (AW), .CW (RG2_W), .AFrac (AFrac)) add2 (
      .p00_i (p00_q5), .p01_i (p01_q5), .p10_i (p10_q5), .p11_i (p11_q5),
      .c_i (c_q5), .sum_o (sum_d), .carry_o (carry_d)
    );
    brdf_delay #(.W (PROD_W)) sum_q (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (sum_d), .q_o (sum_q6));
    brdf_delay #(.W (PROD_W)) carry_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i (carry_d), .q_o (carry_q6)
    );

    // Stage 7: the pair's chunks, for either carry in, one register.
    localparam integer CHUNKS_W = 1 + 2 + 2 + 2 * 11 + 2 * (OutW - 9) + 2;
    wire               l0_fit;
    wire [1:0]         l1_fit, l2_fit, sign;
    wire [10:0]        u0_sum0, u0_sum1;
    wire [OutW-10:0]   u1_sum0, u1_sum1;
    wire [CHUNKS_W-1:0] chunks_q7;
    brdf_add2_chunks #(.ProdW (PROD_W), .S (AFrac + COS_FRAC), .OutW (OutW)) add2_chunks (
      .sum_i (sum_q6), .carry_i (carry_q6),
      .l0_fit_o (l0_fit), .l1_fit_o (l1_fit), .l2_fit_o (l2_fit),
      .u0_sum0_o (u0_sum0), .u0_sum1_o (u0_sum1), .u1_sum0_o (u1_sum0), .u1_sum1_o (u1_sum1),
      .sign_o (sign)
    );
    brdf_delay #(.W (CHUNKS_W)) chunks_q (
      .clk_i (clk_i), .rst_ni (rst_ni),
      .d_i ({sign, u1_sum1, u1_sum0, u0_sum1, u0_sum0, l2_fit, l1_fit, l0_fit}),
      .q_o (chunks_q7)
    );

    // Stage 8: the carry into the output bits, and both candidates.
    localparam integer U1 = 27;  // u1_sum0's first bit in chunks_q7
    localparam integer U1_W = OutW - 9;
    wire            carry;
    wire [1:0]      neg;
    wire [OutW-1:0] bits0, bits1;
    wire [2*OutW+2:0] candidates_q8;  // {bits1, bits0, neg, carry}
    brdf_add2_resolve #(.OutW (OutW)) add2_resolve (
      .l0_fit_i (chunks_q7[0]), .l1_fit_i (chunks_q7[2:1]), .l2_fit_i (chunks_q7[4:3]),
      .u0_sum0_i (chunks_q7[15:5]), .u0_sum1_i (chunks_q7[26:16]),
      .u1_sum0_i (chunks_q7[U1 +: U1_W]), .u1_sum1_i (chunks_q7[U1 + U1_W +: U1_W]),
      .sign_i (chunks_q7[CHUNKS_W-1 -: 2]),
      .carry_o (carry), .neg_o (neg), .bits0_o (bits0), .bits1_o (bits1)
    );
    brdf_delay #(.W (2 * OutW + 3)) candidates_q (
      .clk_i (clk_i), .rst_ni (rst_ni), .d_i ({bits1, bits0, neg, carry}), .q_o (candidates_q8)
    );

    // Stage 9, CLAMP: the candidate of the carry, into spec_q.
    brdf_spec_select #(.OutW (OutW)) spec_select (
      .carry_i (candidates_q8[0]), .neg_i (candidates_q8[2:1]),
      .bits0_i (candidates_q8[3 +: OutW]), .bits1_i (candidates_q8[3 + OutW +: OutW]),
      .spec_o (spec_in)
    );
    assign valid_in     = valid_line[6];
    assign range_err_in = range_err_line[6];

    // e = 1.0 has c = 0 (the product is 0 without e's top bit); the paper's
    // stage 3 and 4 values are unused here.
    wire unused_bits = ^{e_q2[COS_FRAC], c_line[3*RG2_W-1:COS_FRAC],
                         a_line[WORD_W-1:0], valid_line[5:0], range_err_line[5:0], valid_q3,
                         range_err_q3, spec_d, range_err_q1};

    // j beside stages 5 .. 7 (the word's copy holds it beside stage 4); the
    // squaring stages take it from there as the paper's from the PROM word.
    if (Squarings > 0) begin : g_j
      wire [3*J_W-1:0] j_line;
      wire [J_W-1:0]   j_q7 = j_line[2*J_W +: J_W];
      wire             unused_j = ^j_line[2*J_W-1:0];  // the line's taps before j_q7
      brdf_delay #(.W (J_W), .N (3)) j_q (
        .clk_i (clk_i), .rst_ni (rst_ni), .d_i (a_q4[AW +: J_W]), .q_o (j_line)
      );
    end

`ifndef SYNTHESIS
    // The pipelined path's range (docs/stability.md): m = c (1 - c) within
    // 0 .. 1/4, so that 2f - 1 bits hold it.
    always @(posedge clk_i) begin
      if (m > {1'b1, {(DIFF_W - 1){1'b0}}}) $error("MUL1 m = 0x%h above 1/4", m);
    end
`endif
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
    // where they are held. And what loads this stage's registers: the
    // paper's squarer's result and the previous stage's flags, or with
    // Pipeline = 1 the second half's (g_split).
    /* verilator tracing_off */
    wire [J_W-1:0]  j_prev;
    wire [OutW-1:0] y_prev;
    wire            valid_prev;
    wire            range_err_prev;
    wire [OutW-1:0] y_whole;
    wire [OutW-1:0] y_split;
    wire            valid_d;
    wire            range_err_d;
    /* verilator tracing_on */

    if (i == 1) begin : g_first
      // j beside stage 3 (Pipeline = 1: beside stage 8), before the first squaring.
      reg [J_W-1:0] j_q3;
      /* verilator tracing_off */
      wire [J_W-1:0] j_d;
      /* verilator tracing_on */

      if (Pipeline == 0) begin : g_from_prom
        assign j_d = a_q[AW +: J_W];
      end else begin : g_from_pipe
        assign j_d = g_pipe.g_j.j_q7;
      end

      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) j_q3 <= {J_W{1'b0}};
        else         j_q3 <= j_d;
      end

      assign j_prev         = j_q3;
      assign y_prev         = spec_q;
      assign valid_prev     = valid_q4;
      assign range_err_prev = range_err_q4;
    end else begin : g_next
      // j beside the previous stage's y_q: held by its first half when pipelined.
      if (Pipeline == 0) begin : g_j_whole
        assign j_prev = g_sq[i-1].j_q;
      end else begin : g_j_split
        assign j_prev = g_sq[i-1].g_split.j_in_q;
      end
      assign y_prev         = g_sq[i-1].y_q;
      assign valid_prev     = g_sq[i-1].valid_q;
      assign range_err_prev = g_sq[i-1].range_err_q;
    end

    brdf_square #(
      .CW    (OutW),
      .JW    (J_W),
      .Stage (i)
    ) square (
      .y_i (y_whole),
      .j_i (j_q),
      .y_o (y_d)
    );

    // Pipeline = 1: the square in two stages, y^2 in two pieces
    // (brdf_mul_split, the first half's registers), then joined and rounded
    // (brdf_square_join); the paper's squarer above sees 0 and is unused.
    if (Pipeline == 0) begin : g_whole
      assign y_whole     = y_prev;
      assign y_split     = {OutW{1'b0}};
      assign valid_d     = valid_prev;
      assign range_err_d = range_err_prev;
    end else begin : g_split
      // The first half's registers: y'^2's pieces (y' = y below 1.0), and
      // beside them y, j and the flags.
      wire [OutW+10:0]    lo_d, lo_q;  // y' * y'[11:0]
      wire [OutW+2:0]     hi_d, hi_q;  // y' * y'[15:12]
      wire [OutW+J_W+1:0] in_q;        // {range_err, valid, j, y}
      wire [OutW-1:0]     y_in_q         = in_q[OutW-1:0];
      wire [J_W-1:0]      j_in_q         = in_q[OutW +: J_W];
      wire                valid_in_q     = in_q[OutW+J_W];
      wire                range_err_in_q = in_q[OutW+J_W+1];

      brdf_mul_split #(.F (OutW - 1), .Split (12)) square_split (
        .x_i (y_prev[OutW-2:0]), .y_i (y_prev[OutW-2:0]), .lo_o (lo_d), .hi_o (hi_d)
      );
      brdf_delay #(.W (OutW + 11)) lo_reg (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (lo_d), .q_o (lo_q));
      brdf_delay #(.W (OutW + 3)) hi_reg (.clk_i (clk_i), .rst_ni (rst_ni), .d_i (hi_d), .q_o (hi_q));
      brdf_delay #(.W (OutW + J_W + 2)) in_reg (
        .clk_i (clk_i), .rst_ni (rst_ni), .d_i ({range_err_prev, valid_prev, j_q, y_prev}),
        .q_o (in_q)
      );

      brdf_square_join #(
        .CW    (OutW),
        .JW    (J_W),
        .Stage (i)
      ) square_join (
        .lo_i (lo_q),
        .hi_i (hi_q),
        .y_i  (y_in_q),
        .j_i  (j_in_q),
        .y_o  (y_split)
      );

      assign y_whole     = {OutW{1'b0}};
      assign valid_d     = valid_in_q;
      assign range_err_d = range_err_in_q;
    end

    always @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        j_q         <= {J_W{1'b0}};
        y_q         <= {OutW{1'b0}};
        valid_q     <= 1'b0;
        range_err_q <= 1'b0;
      end else begin
        j_q         <= j_prev;
        y_q         <= Pipeline == 0 ? y_d : y_split;
        valid_q     <= valid_d;
        range_err_q <= range_err_d;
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
