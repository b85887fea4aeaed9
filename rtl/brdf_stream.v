// brdf_block behind valid/ready handshakes (AXI4-Stream rules): a sample
// moves on a rising edge where valid and ready are both high, and a raised
// m_valid_o holds, with its data, until the sink takes it. docs/stream.md
// has the timing and the proofs (tb/formal).
//
// brdf_block runs free, with in_valid_i = the accept, and cannot stall: a
// sample it has taken comes out Latency = `BRDF_LATENCY + Squarings cycles
// later whether the sink is ready or not. So a sample is accepted only
// against a credit, a slot of a Depth-entry output FIFO that it is sure to
// find when it leaves the pipeline. credit_q counts the samples accepted and
// not yet delivered (in the pipeline or in the FIFO); s_ready_o is a
// register, loaded with credit_d < Depth, so that no path runs from
// m_ready_i or s_valid_i to it.
//
// Depth = Latency + 1 is the least that keeps one sample per clock moving:
// the FIFO falls through (an empty FIFO shows the block's output as it
// comes, so a sample takes Latency cycles from accept to m_valid_o), and
// with the sink ready on every clock, the samples accepted in the last
// Latency cycles are still counted in a cycle where the oldest of them
// leaves, since the ready register cannot see that cycle's transfer. A
// credit of Latency + 1 leaves one to spare for the next accept; Latency
// would take one clock in Latency + 1. A stalled sink lets every credited
// sample reach the FIFO, so the FIFO needs as many entries as credits.
`default_nettype none
`include "brdf_format.vh"

module brdf_stream #(
  parameter         PromFile  = "",     // brdf_block's $readmemh image
  parameter integer Squarings = 0,      // brdf_block's squaring stages, 0 .. 3
  parameter         PromStyle = "file"  // brdf_block's PROM: "file" or "case"
) (
  input  wire                     clk_i,
  input  wire                     rst_ni,
  // Sink port: the samples in.
  input  wire                     s_valid_i,
  output wire                     s_ready_o,
  input  wire [`BRDF_N_BITS-1:0]  s_n_i,
  input  wire [`BRDF_COS_BITS-1:0] s_cos_i,
  // Source port: the results out, in the order of the samples.
  output wire                     m_valid_o,
  input  wire                     m_ready_i,
  output wire [`BRDF_OUT_BITS-1:0] m_spec_o,
  output wire                     m_range_err_o
);

  localparam integer OutW    = `BRDF_OUT_BITS;
  localparam integer Latency = `BRDF_LATENCY + Squarings;
  localparam integer Depth   = Latency + 1;          // FIFO entries = credits
  localparam integer PtrW    = $clog2(Depth);        // a FIFO slot
  localparam integer CntW    = $clog2(Depth + 1);    // 0 .. Depth
  localparam integer WordW   = OutW + 1;             // a result: {range_err, spec}
  localparam integer LastSlot = Depth - 1;

  // As codes of the widths they are compared with.
  localparam [PtrW-1:0] LAST_SLOT = LastSlot[PtrW-1:0];
  localparam [CntW-1:0] CREDITS   = Depth[CntW-1:0];
  localparam [CntW-1:0] ONE       = 1;

  reg             s_ready_q;
  reg  [CntW-1:0] credit_q;    // accepted, not yet delivered
  reg  [CntW-1:0] fill_q;      // results in the FIFO
  reg  [PtrW-1:0] wr_slot_q;   // where the next result goes
  reg  [PtrW-1:0] rd_slot_q;   // the oldest result, when fill_q > 0

  wire accept = s_valid_i & s_ready_q;

  wire            blk_valid;
  wire [OutW-1:0] blk_spec;
  wire            blk_range_err;

  brdf_block #(
    .PromFile  (PromFile),
    .Squarings (Squarings),
    .PromStyle (PromStyle)
  ) block (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .in_valid_i  (accept),
    .n_i         (s_n_i),
    .cos_i       (s_cos_i),
    .out_valid_o (blk_valid),
    .spec_o      (blk_spec),
    .range_err_o (blk_range_err)
  );

  // The FIFO: Depth words, slot i in slots[i * WordW +: WordW]. A result
  // from the block is written unless it leaves at once (FIFO empty, sink
  // ready); the head is read away on a transfer from a non-empty FIFO.
  wire               fifo_empty = (fill_q == {CntW{1'b0}});
  wire [WordW-1:0]   blk_word   = {blk_range_err, blk_spec};
  wire [WordW*Depth-1:0] slots;
  wire [WordW-1:0]   head_word  = slots[rd_slot_q * WordW +: WordW];
  wire [WordW-1:0]   out_word   = fifo_empty ? blk_word : head_word;

  assign m_valid_o               = ~fifo_empty | blk_valid;
  assign {m_range_err_o, m_spec_o} = out_word;

  wire deliver = m_valid_o & m_ready_i;
  wire push    = blk_valid & ~(fifo_empty & m_ready_i);
  wire pop     = deliver & ~fifo_empty;

  genvar i;
  for (i = 0; i < Depth; i = i + 1) begin : g_slot
    localparam [PtrW-1:0] SLOT = i;
    reg [WordW-1:0] word_q;

    always @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        word_q <= {WordW{1'b0}};
      end else if (push && wr_slot_q == SLOT) begin
        word_q <= blk_word;
      end
    end

    assign slots[i * WordW +: WordW] = word_q;
  end

  // The counters. credit_q never exceeds Depth: an accept needs s_ready_q,
  // which was loaded with credit < Depth and nothing added since.
  wire [CntW-1:0] credit_d = credit_q + (accept ? ONE : {CntW{1'b0}})
                                      - (deliver ? ONE : {CntW{1'b0}});
  wire [CntW-1:0] fill_d   = fill_q + (push ? ONE : {CntW{1'b0}})
                                    - (pop ? ONE : {CntW{1'b0}});

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      // Not ready in reset: a source that drives valid then loses nothing.
      s_ready_q <= 1'b0;
      credit_q  <= {CntW{1'b0}};
      fill_q    <= {CntW{1'b0}};
      wr_slot_q <= {PtrW{1'b0}};
      rd_slot_q <= {PtrW{1'b0}};
    end else begin
      s_ready_q <= credit_d < CREDITS;
      credit_q  <= credit_d;
      fill_q    <= fill_d;
      if (push) wr_slot_q <= (wr_slot_q == LAST_SLOT) ? {PtrW{1'b0}} : wr_slot_q + 1'b1;
      if (pop)  rd_slot_q <= (rd_slot_q == LAST_SLOT) ? {PtrW{1'b0}} : rd_slot_q + 1'b1;
    end
  end

  assign s_ready_o = s_ready_q;

endmodule

`default_nettype wire
