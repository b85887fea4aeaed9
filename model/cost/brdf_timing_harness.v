// Timing harness for place and route: the design of one row of configs.txt
// inside the shell of brdf_timing_shell.v (a shift register from din_i
// drives every input, the XOR of every output goes to dout_o through a
// register: four pins, every path of the design from a register to a
// register). Design picks what sits inside:
//
//   "block"   brdf_block, with every width and its PROM image as parameters
//   "stream"  brdf_stream (the valid/ready wrapper, default widths only):
//             s_valid_i and m_ready_i also come from the shift register,
//             s_ready_o and m_valid_o also go into the XOR, so the shell is
//             one bit wider on each side
//   "pow"     brdf_pow, the log2/exp2 pow unit, with its precision and its
//             two tables as parameters; the block's ports
//   "seg"     brdf_seg, the segmented quadratic (its one configuration,
//             seg8), with its PROM image as PromFile; the block's ports
//
// The shell is one module, so that the four designs are measured in the
// same surroundings and its logic is written once; the designs differ only
// in their instance below. The block, the pow unit and the segmented
// quadratic have the same ports,
// the stream wrapper the same data ports under other names and one more
// handshake on each side: the inputs are taken from the shell as
// {valid, [m_ready], n, cos}, the outputs given to it as
// {[s_ready], valid, range_err, spec}. The parameters of the designs not
// picked are ignored. A Design other than these four, or a stream with
// other than the default widths, stops elaboration (a missing module naming
// the rule, as brdf_block does for its PROM image).
//
// Pipeline (the block's, also the stream wrapper's own, which hands it to
// its block) and OutReg (the stream wrapper's) reach the design only when
// they are not 0, in generate branches of their own: with both 0 the
// design elaborates as it did before they existed (Yosys and the linter
// refuse an override of a parameter a module lacks). Those branches come
// last in the chain, inside g_ports, so that the instances of the others
// keep their hierarchical names (Yosys names an else-if by its place in
// the chain), and with them their placement.
`default_nettype none
`include "brdf_format.vh"

module brdf_timing_harness #(
  parameter         Design     = "block",  // "block", "stream", "pow" or "seg"
  // The widths of the block and the pow unit (NW, CosW, OutW); the
  // stream wrapper has the defaults only.
  parameter integer NW         = `BRDF_N_BITS,
  parameter integer CosW       = `BRDF_COS_BITS,
  parameter integer OutW       = `BRDF_OUT_BITS,
  // The block's PROM and squarings (also the stream wrapper's); PromFile is
  // also the segmented quadratic's PROM image.
  parameter integer AW         = `BRDF_A_WORD,
  parameter integer AFrac      = `BRDF_A_FRAC,
  parameter integer Squarings  = 0,
  parameter         PromFile   = "",
  parameter integer Pipeline   = 0,        // 0: the block as it has always been
  parameter integer OutReg     = 0,        // the stream wrapper's, 0 or 1
  // The pow unit's (rtl/brdf_pow.v).
  parameter integer Degree     = 1,
  parameter integer Log2Index  = 5,
  parameter integer Log2Frac   = 18,
  parameter integer Exp2InFrac = 13,
  parameter integer Exp2Index  = 4,
  parameter integer Exp2Frac   = 18,
  parameter         Log2File   = "",
  parameter         Exp2File   = ""
) (
  input  wire clk_i,
  input  wire rst_ni,
  input  wire din_i,
  output wire dout_o
);

  // Design against each name (a string compares as a number, the shorter
  // one widened with zeros: Verilator's WIDTH warning is of no use here).
  /* verilator lint_off WIDTH */
  localparam         STREAM = Design == "stream";
  localparam         BLOCK  = Design == "block";
  localparam         POW    = Design == "pow";
  localparam         SEG    = Design == "seg";
  /* verilator lint_on WIDTH */

  localparam integer HS    = STREAM ? 1 : 0;      // the stream's extra handshake bits
  localparam integer IN_W  = 1 + HS + NW + CosW;  // valid, [m_ready], n, cos
  localparam integer OUT_W = HS + 2 + OutW;       // [s_ready], valid, range_err, spec

  wire [IN_W-1:0]  ins;
  wire [OUT_W-1:0] outs;
  wire             in_valid = ins[IN_W-1];
  wire [NW-1:0]    n        = ins[NW+CosW-1:CosW];
  wire [CosW-1:0]  cos      = ins[CosW-1:0];
  wire             out_valid, range_err;
  wire [OutW-1:0]  spec;

  brdf_timing_shell #(
    .InW  (IN_W),
    .OutW (OUT_W)
  ) shell (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .din_i  (din_i),
    .ins_o  (ins),
    .outs_i (outs),
    .dout_o (dout_o)
  );

  // The instances' connections, the same in every branch.
`define BRDF_TIMING_STREAM_PORTS \
      .clk_i (clk_i), .rst_ni (rst_ni), \
      .s_valid_i (in_valid), .s_ready_o (s_ready), .s_n_i (n), .s_cos_i (cos), \
      .m_valid_o (out_valid), .m_ready_i (ins[IN_W-2]), \
      .m_spec_o (spec), .m_range_err_o (range_err)
`define BRDF_TIMING_BLOCK_PARAMS \
        .NW (NW), .CosW (CosW), .AW (AW), .AFrac (AFrac), .OutW (OutW), \
        .PromFile (PromFile), .Squarings (Squarings)
`define BRDF_TIMING_BLOCK_PORTS \
        .clk_i (clk_i), .rst_ni (rst_ni), .in_valid_i (in_valid), .n_i (n), .cos_i (cos), \
        .out_valid_o (out_valid), .spec_o (spec), .range_err_o (range_err)

  if (STREAM && Pipeline == 0 && OutReg == 0) begin : g_stream
    wire s_ready;
    assign outs = {s_ready, out_valid, range_err, spec};
    brdf_stream #(.PromFile (PromFile), .Squarings (Squarings)) dut (
      `BRDF_TIMING_STREAM_PORTS
    );
  end else begin : g_ports
    if (BLOCK && Pipeline == 0) begin : g_block
      assign outs = {out_valid, range_err, spec};
      brdf_block #(
        `BRDF_TIMING_BLOCK_PARAMS
      ) dut (
        `BRDF_TIMING_BLOCK_PORTS
      );
    end else if (POW) begin : g_pow
      assign outs = {out_valid, range_err, spec};
      brdf_pow #(
        .NW (NW), .CosW (CosW), .OutW (OutW), .Degree (Degree),
        .Log2Index (Log2Index), .Log2Frac (Log2Frac), .Exp2InFrac (Exp2InFrac),
        .Exp2Index (Exp2Index), .Exp2Frac (Exp2Frac), .Log2File (Log2File), .Exp2File (Exp2File)
      ) dut (
        `BRDF_TIMING_BLOCK_PORTS
      );
    // The linter checks the parameters of every branch's instance, even of
    // those not picked; Yosys, and the linter in the branch picked, still
    // refuse a parameter the module lacks.
    /* verilator lint_off PINNOTFOUND */
    end else if (BLOCK) begin : g_block_pipeline
      assign outs = {out_valid, range_err, spec};
      brdf_block #(
        `BRDF_TIMING_BLOCK_PARAMS, .Pipeline (Pipeline)
      ) dut (
        `BRDF_TIMING_BLOCK_PORTS
      );
    end else if (STREAM && OutReg == 0) begin : g_stream_pipeline
      wire s_ready;
      assign outs = {s_ready, out_valid, range_err, spec};
      brdf_stream #(.PromFile (PromFile), .Squarings (Squarings), .Pipeline (Pipeline)) dut (
        `BRDF_TIMING_STREAM_PORTS
      );
    end else if (STREAM && Pipeline == 0) begin : g_stream_out_reg
      wire s_ready;
      assign outs = {s_ready, out_valid, range_err, spec};
      brdf_stream #(.PromFile (PromFile), .Squarings (Squarings), .OutReg (OutReg)) dut (
        `BRDF_TIMING_STREAM_PORTS
      );
    end else if (STREAM) begin : g_stream_pipeline_out_reg
      wire s_ready;
      assign outs = {s_ready, out_valid, range_err, spec};
      brdf_stream #(
        .PromFile (PromFile), .Squarings (Squarings), .Pipeline (Pipeline), .OutReg (OutReg)
      ) dut (
        `BRDF_TIMING_STREAM_PORTS
      );
    /* verilator lint_on PINNOTFOUND */
    // Last in the chain, so that every other instance keeps its name.
    end else if (SEG) begin : g_seg
      assign outs = {out_valid, range_err, spec};
      brdf_seg #(.PromFile (PromFile)) dut (
        `BRDF_TIMING_BLOCK_PORTS
      );
    end else begin : g_design
      brdf_timing_harness_Design_must_be_block_stream_pow_or_seg bad_design ();
    end
  end

  if (STREAM && (NW != `BRDF_N_BITS || CosW != `BRDF_COS_BITS || OutW != `BRDF_OUT_BITS ||
                 AW != `BRDF_A_WORD || AFrac != `BRDF_A_FRAC)) begin : g_widths
    brdf_timing_harness_stream_has_the_default_widths_only widths ();
  end

`undef BRDF_TIMING_STREAM_PORTS
`undef BRDF_TIMING_BLOCK_PARAMS
`undef BRDF_TIMING_BLOCK_PORTS

endmodule

`default_nettype wire
