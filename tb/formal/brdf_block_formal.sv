// The properties of brdf_block for yosys-smtbmc (tb/formal/prove.sh
// --proof block; docs/stream.md, "Proofs"), and of the segmented quadratic
// brdf_seg, which has the block's ports and contract (Unit = "seg",
// --proof seg; docs/seg.md). The inputs, the reset included, are free on
// every cycle; the PROM is left without an image, so its words are any
// constants and the properties hold for every PROM content.
//
//   - with no reset in the last Latency + 1 cycles, out_valid_o and
//     range_err_o are in_valid_i and the range test of n_i (n < 1 or
//     n > 1000) of Latency cycles earlier, and spec_o is 0 when that cos
//     was <= 0 and exactly 1.0 when it was >= 1.0;
//   - otherwise (a reset among them) every output is 0;
//   - spec_o never exceeds 1.0.
//
// Either unit is a pipeline without feedback: after Latency cycles its state
// is a function of the inputs, so k-induction of depth Latency + 2 closes
// without any invariant of its registers.
`default_nettype none
`include "brdf_format.vh"

module brdf_block_formal #(
  parameter         Unit      = "block",  // or "seg": brdf_seg
  parameter integer Squarings = 0,
  parameter integer Pipeline  = 0   // the block's (docs/pipeline.md)
) (
  input wire                       clk_i,
  input wire                       rst_ni,
  input wire                       in_valid_i,
  input wire [`BRDF_N_BITS-1:0]    n_i,
  input wire [`BRDF_COS_BITS-1:0]  cos_i
);

  localparam integer Latency = Unit == "seg" ? `BRDF_SEG_LATENCY
                                             : `BRDF_LATENCY_OF(Squarings, Pipeline);
  localparam integer OutW    = `BRDF_OUT_BITS;
  localparam [OutW-1:0] ONE  = 1 << `BRDF_COS_FRAC;
  localparam [`BRDF_N_BITS-1:0] N_MIN = `BRDF_N_MIN;
  localparam [`BRDF_N_BITS-1:0] N_MAX = `BRDF_N_MAX;

  // The unit's outputs, named as its ports: dut connects by name.
  wire            out_valid_o;
  wire [OutW-1:0] spec_o;
  wire            range_err_o;

  if (Unit == "seg") begin : g_seg
    brdf_seg dut (.*);
  end else begin : g_block
    brdf_block #(
      .Squarings (Squarings),
      .Pipeline  (Pipeline)
    ) dut (.*);
  end

  // What each cycle's inputs should give, written from the interface
  // (README, "The block"), not from the RTL: SQ1.16 cos, <= 0 when the sign
  // bit is set or the code is 0, >= 1.0 when not negative and the integer
  // bit is set.
  wire range_d = (n_i < N_MIN) || (n_i > N_MAX);
  wire le0_d   = cos_i[`BRDF_COS_BITS-1] || (cos_i == 0);
  wire ge1_d   = !cos_i[`BRDF_COS_BITS-1] && cos_i[`BRDF_COS_BITS-2];

  `include "reset_history.vh"

  // Histories, bit i = i + 1 cycles ago.
  reg [Latency-1:0] h_valid, h_range, h_le0, h_ge1;
  always @(posedge clk_i) begin
    h_valid <= {h_valid[Latency-2:0], in_valid_i};
    h_range <= {h_range[Latency-2:0], range_d};
    h_le0   <= {h_le0[Latency-2:0], le0_d};
    h_ge1   <= {h_ge1[Latency-2:0], ge1_d};
  end

  always @(*) begin
    if (!first) begin
      at_most_one: assert (spec_o <= ONE);
      if (through) begin
        valid_delay: assert (out_valid_o == h_valid[Latency-1]);
        range_delay: assert (range_err_o == h_range[Latency-1]);
        if (h_le0[Latency-1]) zero_at_or_below_0: assert (spec_o == 0);
        if (h_ge1[Latency-1]) one_at_or_above_1: assert (spec_o == ONE);
      end else begin
        reset_zero: assert (!out_valid_o && !range_err_o && spec_o == 0);
      end
    end
  end

endmodule

`default_nettype wire
