// brdf_block behind valid/ready handshakes (AXI4-Stream rules): a sample
// moves on a rising edge where valid and ready are both high, and a raised
// m_valid_o holds, with its data, until the sink takes it. docs/stream.md
// has the timing and the proofs (tb/formal).
//
// brdf_block runs free, with in_valid_i = the accept, and cannot stall: a
// sample it has taken comes out Latency cycles later (4 + k, or 9 + 2k
// with Pipeline = 1) whether the sink is ready or not. So a sample is accepted only
// against a credit, a place it is sure to find when it leaves the pipeline:
// a slot of a Slots-entry output FIFO or, with OutReg = 1, the output
// register after it. credit_q counts the samples accepted and not yet
// delivered (in the pipeline, the FIFO or the output register); s_ready_o
// is a register, loaded with credit_d < Depth, so that no path runs from
// m_ready_i or s_valid_i to it.
//
// The FIFO falls through: an empty FIFO offers the block's output as it
// comes. OutReg picks what the source port shows:
//   0  the FIFO's offer itself: a sample takes Latency cycles from accept
//      to m_valid_o, but m_valid_o and the data come through the FIFO's
//      read select and the fall-through mux, and m_ready_i reaches the
//      FIFO's pointers in the same cycle;
//   1  an output register loaded with the FIFO's offer whenever it is free
//      or emptied by the transfer: m_valid_o, m_spec_o and m_range_err_o
//      are register outputs, and no path runs from the read select or
//      m_ready_i to a port, at the price of one clock (Latency + 1 from
//      accept to m_valid_o) and one credit.
// The default is 0, the wrapper as it was first built, so that every
// existing instance keeps its latency and its timing; a wrapper on the
// system clock, whose outputs feed more logic in the same cycle, wants 1
// (docs/stream.md, "Which OutReg").
//
// Depth = Latency + 1 + OutReg credits is the least that keeps one sample
// per clock moving: with the sink ready on every clock, a sample leaves
// Latency + OutReg cycles after its accept, so the samples accepted in the
// last Latency + OutReg cycles are still counted in a cycle where the
// oldest of them leaves, since the ready register cannot see that cycle's
// transfer; one credit more is left for the next accept. With one credit
// less the wrapper loses one clock in every Depth. A stalled sink lets every
// credited sample leave the pipeline: the output register holds one, so
// the FIFO needs Slots = Depth - OutReg = Latency + 1 entries either way.
`default_nettype none
`include "brdf_format.vh"

module brdf_stream #(
  parameter         PromFile  = "",     // brdf_block's $readmemh image
  parameter integer Squarings = 0,      // brdf_block's squaring stages, 0 .. 3
  parameter         PromStyle = "file", // brdf_block's PROM: "file" or "case"
  parameter integer OutReg    = 0,      // 1: the source port from registers (above)
  parameter integer Pipeline  = 0       // brdf_block's Pipeline (docs/pipeline.md)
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
  // The block's latency (model/golden/brdf/format.h's fmt::latency).
  localparam integer Latency = `BRDF_LATENCY_OF(Squarings, Pipeline);
  localparam integer Slots   = Latency + 1;          // FIFO entries
  localparam integer Depth   = Slots + OutReg;       // credits
  localparam integer PtrW    = $clog2(Slots);        // a FIFO slot
  localparam integer CntW    = $clog2(Depth + 1);    // 0 .. Depth
  localparam integer WordW   = OutW + 1;             // a result: {range_err, spec}
  localparam integer LastSlot = Slots - 1;

  // As codes of the widths they are compared with.
  localparam [PtrW-1:0] LAST_SLOT = LastSlot[PtrW-1:0];
  localparam [CntW-1:0] CREDITS   = Depth[CntW-1:0];
  localparam [CntW-1:0] ONE       = 1;

  reg             s_ready_q;
  reg  [CntW-1:0] credit_q;    // accepted, not yet delivered
  reg  [CntW-1:0] fill_q;      // results in the FIFO, 0 .. Slots
  reg  [PtrW-1:0] wr_slot_q;   // where the next result goes
  reg  [PtrW-1:0] rd_slot_q;   // the oldest result, when fill_q > 0

  wire accept = s_valid_i & s_ready_q;

  wire            blk_valid;
  wire [OutW-1:0] blk_spec;
  wire            blk_range_err;

  brdf_block #(
    .PromFile  (PromFile),
    .Squarings (Squarings),
    .PromStyle (PromStyle),
    .Pipeline  (Pipeline)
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

  // The FIFO: Slots words, slot i in slots[i * WordW +: WordW]. It offers
  // its head or, empty, the block's result as it comes; fifo_take says
  // that the offer is taken on this edge (by the sink, or into the output
  // register). Every result from the block
  // is written, and the head is read away when taken: a result taken at
  // once is written and read away on the same edge (both slots advance),
  // so that the slots' write enable depends on blk_valid alone, not on the
  // sink (on the UP5K a clock enable through m_ready_i cost 18.8 ns).
  wire               fifo_empty = (fill_q == {CntW{1'b0}});
  wire [WordW-1:0]   blk_word   = {blk_range_err, blk_spec};
  wire [WordW*Slots-1:0] slots;
  // The head: an AND-OR of the slots, each picked by its own compare of
  // rd_slot_q, not slots[rd_slot_q * WordW +: WordW], which Yosys maps to a
  // shifter behind a multiplier by WordW: with the pipelined block's 10
  // slots, 27 ns on the UP5K, against 18 ns as this AND-OR.
  reg  [WordW-1:0]   head_word;
  always @* begin : p_head
    integer s;
    head_word = {WordW{1'b0}};
    for (s = 0; s < Slots; s = s + 1)
      head_word = head_word | ({WordW{rd_slot_q == s[PtrW-1:0]}} & slots[s * WordW +: WordW]);
  end
  wire               fifo_valid = ~fifo_empty | blk_valid;
  wire [WordW-1:0]   fifo_word  = fifo_empty ? blk_word : head_word;
  wire               fifo_take;
  wire [WordW-1:0]   out_word;  // {m_range_err_o, m_spec_o}
  wire               deliver = m_valid_o & m_ready_i;

  if (OutReg == 0) begin : g_fall_through
    assign fifo_take  = deliver;
    assign m_valid_o  = fifo_valid;
    assign out_word   = fifo_word;
  end else if (OutReg == 1) begin : g_out_reg
    reg             valid_q;
    reg [WordW-1:0] word_q;
    wire            fifo_ready;

    // Free, or emptied by this edge's transfer. It loads then whether the
    // offer is valid or not: its enable needs no FIFO state.
    assign fifo_ready = ~valid_q | m_ready_i;
    assign fifo_take  = fifo_valid & fifo_ready;

    always @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q <= 1'b0;
        word_q  <= {WordW{1'b0}};
      end else if (fifo_ready) begin
        valid_q <= fifo_valid;
        word_q  <= fifo_word;
      end
    end

    assign m_valid_o = valid_q;
    assign out_word  = word_q;
  end else begin : g_bad_out_reg
    // Elaboration stops here, naming the fault, in every tool.
    brdf_stream_OutReg_must_be_0_or_1 bad_out_reg ();
  end

  assign {m_range_err_o, m_spec_o} = out_word;

  wire push = blk_valid;
  wire pop  = fifo_take;

  genvar i;
  for (i = 0; i < Slots; i = i + 1) begin : g_slot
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
  // which was loaded with credit < Depth and nothing added since. fill_q
  // never exceeds Slots: a credited sample finds a place.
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
