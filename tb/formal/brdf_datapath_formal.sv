// The datapath of brdf_block against a reference expression written here
// from the interface (a t^2 + (1 - a) t at the codes, rounded half up at the
// output's LSB, 0 below 0), for yosys-smtbmc (tb/formal/prove.sh --proof
// datapath; docs/stream.md, "Proofs").
//
// The block is built at reduced widths (CosW, AW, AFrac: the RTL's own
// parameters), where the solver closes the multipliers in seconds, and
// reads the PROM of tb/formal/brdf_prom_case_formal.v: a = the low AW bits
// of n. n is free, so with AW <= 10 the proof covers every a word and every
// cos code, for any input sequence and any reset: with no reset in the last
// Latency + 1 cycles, spec_o is the reference of the inputs Latency cycles
// earlier. At the block's own widths (18-bit cos, 24-bit a) the exhaustive
// run (docs/exhaustive.md) checks every code in simulation instead.
`default_nettype none
`include "brdf_format.vh"

module brdf_datapath_formal #(
  parameter integer CosW  = 8,  // SQ1.(CosW - 2)
  parameter integer AW    = 8,  // UQ(AW - AFrac).AFrac
  parameter integer AFrac = 4
) (
  input wire                    clk_i,
  input wire                    rst_ni,
  input wire                    in_valid_i,
  input wire [`BRDF_N_BITS-1:0] n_i,
  input wire [CosW-1:0]         cos_i
);

  localparam integer F       = CosW - 2;  // fraction bits of cos and spec
  localparam integer OutW    = F + 1;
  localparam integer Latency = `BRDF_LATENCY;
  localparam integer SHIFT   = AFrac + F;  // the sum's fraction - spec's
  localparam integer NumW    = 3 + AW + 2 * (F + 1);  // a c^2 and the terms added, signed

  // The block's outputs, named as its ports: dut connects by name.
  wire            out_valid_o;
  wire [OutW-1:0] spec_o;
  wire            range_err_o;

  brdf_block #(
    .CosW      (CosW),
    .AW        (AW),
    .AFrac     (AFrac),
    .OutW      (OutW),
    .PromStyle ("case")
  ) dut (.*);

  // The reference, from this cycle's inputs: c = cos saturated to [0, 1.0],
  // then round(a c^2 / 2^(AF+2F) + c / 2^F - a c / 2^(AF+F)) in output LSBs,
  // as one signed sum over the common denominator 2^(AF+2F).
  wire signed [CosW-1:0] cos_s = cos_i;
  wire [F:0]             c     = (cos_s <= 0) ? {(F + 1){1'b0}}
                               : (cos_s >= (1 <<< F)) ? (F + 1)'(1 << F) : cos_i[F:0];
  wire [AW-1:0]          a     = n_i[AW-1:0];  // brdf_prom_case_formal.v's word
  wire signed [NumW-1:0] sa    = {{(NumW - AW){1'b0}}, a};
  wire signed [NumW-1:0] sc    = {{(NumW - F - 1){1'b0}}, c};
  wire signed [NumW-1:0] num   = sa * sc * sc - ((sa * sc) <<< F) + (sc <<< SHIFT)
                               + (NumW'(1) <<< (SHIFT - 1));
  wire [OutW-1:0]        ref_d = num < 0 ? {OutW{1'b0}} : OutW'(num >>> SHIFT);

  `include "reset_history.vh"

  // The reference of entry i = i + 1 cycles ago.
  reg [OutW-1:0] h_ref [0:Latency-1];
  integer i;
  always @(posedge clk_i) begin
    h_ref[0] <= ref_d;
    for (i = 1; i < Latency; i = i + 1) h_ref[i] <= h_ref[i-1];
  end

  always @(*) begin
    if (!first && through) datapath: assert (spec_o == h_ref[Latency-1]);
  end

endmodule

`default_nettype wire
