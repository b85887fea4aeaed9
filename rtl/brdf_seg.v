// The segmented quadratic (docs/seg.md): cos^n(gamma) as a quadratic in
// u = n (1 - cos), in one of eight segments of u, with coefficients per set
// of n and segment from a PROM. Exactly brdf_block's ports; its bit-exact
// specification is model/golden/brdf/seg_unit.h, which also fits the PROM
// (rom/seg/seg8.hex, brdf-promgen --seg).
//
//   edge 1  rg: n mapped to 1..1000, range flag; s = 1 - saturate(cos)
//   edge 2  addr: x = n s, segment, v;  the PROM word read at
//           set(n) * 8 + segment; zero and one flags
//   edge 3  mul1: qm = (Bm << 13) - A v       UQ1.31 (the slope's magnitude)
//   edge 4  mul2: P = (C << 28) - qm v + 2^29, spec = clamp(P >> 30, 0, 1.0),
//           1.0 for one, 0 for zero
//
// Everything before the last shift is exact, and the PROM's fit makes each
// segment non-increasing and no higher at its start than the previous
// segment at its end: the output is monotonic in cos. The flags give 0 and
// 1.0 at the ends and the clamp keeps spec in [0, 1.0] for any PROM word.
//
// Latency LATENCY = 4 clock edges, one result per clock. Every register
// loads every cycle and resets asynchronously to 0 (RG's s_q to 1.0, the
// 1 - c of c = 0), as brdf_block's.
`default_nettype none
`include "brdf_format.vh"

module brdf_seg #(
  parameter         Config    = "seg8",  // the one configuration, rom/seg/seg8.json
  parameter         PromFile  = "",      // $readmemh image, rom/seg/seg8.hex
  /* verilator tracing_off */
  parameter         PromStyle = "file",  // "file" (PromFile) or "case" (rom/seg/seg8.v)
  /* verilator tracing_on */
  localparam integer NW       = `BRDF_N_BITS,
  localparam integer CosW     = `BRDF_COS_BITS,
  localparam integer OutW     = `BRDF_OUT_BITS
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

  localparam integer LATENCY = `BRDF_SEG_LATENCY;
  localparam integer RG2_W   = `BRDF_COS_FRAC + 1;
  localparam integer AddrW   = `BRDF_SEG_ADDR_BITS;
  localparam integer WordW   = `BRDF_SEG_WORD;
  localparam integer VW      = `BRDF_SEG_V_BITS;
  localparam integer QW      = `BRDF_SEG_Q_BITS;
  localparam integer CBW     = `BRDF_SEG_C_BITS;
  localparam integer BBW     = `BRDF_SEG_B_BITS;
  localparam integer ABW     = `BRDF_SEG_A_BITS;

  // As brdf_block: no image stops elaboration, naming the parameter, but
  // where the words legitimately come from elsewhere.
`ifndef BRDF_PROM_RUN_TIME_IMAGE
`ifndef FORMAL
  if (PromStyle == "file" && PromFile == "") begin : g_no_prom_file
    brdf_seg_PromFile_must_name_a_prom_image no_prom_file ();
  end
`endif
`endif
  if (Config != "seg8") begin : g_bad_config
    brdf_seg_Config_must_be_seg8 bad_config ();
  end
  // brdf_seg_addr's segment and set logic is written for these formats.
  if (`BRDF_SEG_SEGMENTS != 8 || `BRDF_SEG_EXACT_SETS != 64 || `BRDF_SEG_GROUP_BITS != 3)
  begin : g_bad_format
    brdf_seg_addr_needs_8_segments_64_sets_3_group_bits bad_format ();
  end

  // Edge 1: RG, n' and 1 - c
  wire [NW-1:0]    n_q;
  wire [RG2_W-1:0] s_q;
  wire             range_err_q1;
  reg              valid_q1;

  brdf_seg_rg rg (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .n_i         (n_i),
    .cos_i       (cos_i),
    .n_o         (n_q),
    .s_o         (s_q),
    .range_err_o (range_err_q1)
  );

  // Edge 2: ADDR and the PROM read
  wire [AddrW-1:0] addr_d;
  wire [VW-1:0]    v_d;
  wire             zero_d, one_d;
  wire [WordW-1:0] word_q;
  reg  [VW-1:0]    v_q2;
  reg              zero_q2, one_q2, valid_q2, range_err_q2;

  brdf_seg_addr addr (
    .n_i    (n_q),
    .s_i    (s_q),
    .addr_o (addr_d),
    .v_o    (v_d),
    .zero_o (zero_d),
    .one_o  (one_d)
  );

  brdf_prom #(
    .AddrW       (AddrW),
    .DataW       (WordW),
    .MemInitFile (PromFile),
    .Style       (PromStyle)
  ) prom (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .addr_i (addr_d),
    .data_o (word_q)
  );

  // Edge 3: MUL1, qm = (Bm << 13) - A v mod 2^32
  wire [CBW-1:0] coef_c  = word_q[CBW-1:0];
  wire [BBW-1:0] coef_bm = word_q[CBW +: BBW];
  wire [ABW-1:0] coef_a  = word_q[CBW + BBW +: ABW];
  wire [QW-1:0]  qm_d    = ({coef_bm, {`BRDF_SEG_B_SHIFT{1'b0}}}) - coef_a * v_q2;
  reg  [QW-1:0]  qm_q3;
  reg  [VW-1:0]  v_q3;
  reg  [CBW-1:0] c0_q3;
  reg            zero_q3, one_q3, valid_q3, range_err_q3;

  // Edge 4: MUL2, the rounding and the clamp
  wire [OutW-1:0] spec_d;
  reg  [OutW-1:0] spec_q;
  reg             valid_q4, range_err_q4;

  brdf_seg_mul2 mul2 (
    .qm_i   (qm_q3),
    .v_i    (v_q3),
    .c0_i   (c0_q3),
    .zero_i (zero_q3),
    .one_i  (one_q3),
    .spec_o (spec_d)
  );

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q1     <= 1'b0;
      v_q2         <= {VW{1'b0}};
      zero_q2      <= 1'b0;
      one_q2       <= 1'b0;
      valid_q2     <= 1'b0;
      range_err_q2 <= 1'b0;
      qm_q3        <= {QW{1'b0}};
      v_q3         <= {VW{1'b0}};
      c0_q3        <= {CBW{1'b0}};
      zero_q3      <= 1'b0;
      one_q3       <= 1'b0;
      valid_q3     <= 1'b0;
      range_err_q3 <= 1'b0;
      spec_q       <= {OutW{1'b0}};
      valid_q4     <= 1'b0;
      range_err_q4 <= 1'b0;
    end else begin
      valid_q1     <= in_valid_i;
      v_q2         <= v_d;
      zero_q2      <= zero_d;
      one_q2       <= one_d;
      valid_q2     <= valid_q1;
      range_err_q2 <= range_err_q1;
      qm_q3        <= qm_d;
      v_q3         <= v_q2;
      c0_q3        <= coef_c;
      zero_q3      <= zero_q2;
      one_q3       <= one_q2;
      valid_q3     <= valid_q2;
      range_err_q3 <= range_err_q2;
      spec_q       <= spec_d;
      valid_q4     <= valid_q3;
      range_err_q4 <= range_err_q3;
    end
  end

  assign out_valid_o = valid_q4;
  assign spec_o      = spec_q;
  assign range_err_o = range_err_q4;

  // LATENCY documents the edges above for the benches' parameter reads.
  wire unused_latency = LATENCY[0];

endmodule

`default_nettype wire
