// The properties of brdf_stream for yosys-smtbmc, included before the
// endmodule of a copy of rtl/brdf_stream.v that tb/formal/prove.sh --proof
// stream makes (the shipped RTL has none of this): they read the wrapper's
// registers, the invariants that k-induction needs. docs/stream.md,
// "Proofs", says what each proves.
//
// The inputs are free on every cycle: no rule is assumed of the source, the
// sink or the data; one reset, in the first cycle. brdf_block is the real
// one, its PROM without an image (any word at every address). Both values
// of OutReg: with 1, the output register is the place in front of the FIFO,
// seen here through the ports it drives (m_valid_o and out_word).

  // The latency and the depth as docs/stream.md gives them, not the
  // wrapper's own localparams: a wrong one there must fail here.
  localparam integer FLat   = `BRDF_LATENCY + Squarings;
  localparam integer FSlots = FLat + 1;           // FIFO entries
  localparam integer FDepth = FSlots + OutReg;    // credits

  // ---- Reset: the first cycle, then none.
  reg f_first = 1'b1;
  always @(posedge clk_i) f_first <= 1'b0;
  always @(*) assume (rst_ni == !f_first);

  // ---- The observer: samples accepted (f_in) and delivered (f_out), mod
  // 16 (FDepth <= 9), and the accepts of the last FLat cycles (bit i =
  // i + 1 cycles ago), which brdf_block holds in its valid registers.
  localparam integer FW = 4;
  reg [FW-1:0]      f_in, f_out;
  reg [FLat-1:0] f_acc;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_in  <= {FW{1'b0}};
      f_out <= {FW{1'b0}};
      f_acc <= {FLat{1'b0}};
    end else begin
      f_in  <= f_in + (accept ? 1'b1 : 1'b0);
      f_out <= f_out + (deliver ? 1'b1 : 1'b0);
      f_acc <= {f_acc[FLat-2:0], accept};
    end
  end
  wire [FW-1:0] f_held = f_in - f_out;  // accepted, not yet delivered

  // ---- The scoreboard: the sample of index f_tag, any index the solver
  // picks. f_tag_acc: accepted; f_tag_age: its accept, bit i = i + 1
  // cycles ago; f_exp: the block's result for it, taken off the block's
  // outputs FLat cycles after its accept; f_tag_out: delivered.
  // f_tag_empty: it was accepted into an empty wrapper. f_tag_landed: it
  // was at the block's outputs in the last cycle.
  (* anyconst *) reg [FW-1:0] f_tag;
  reg               f_tag_acc, f_tag_out, f_have_exp, f_tag_empty, f_tag_landed;
  reg [FLat-1:0] f_tag_age;
  reg [WordW-1:0]   f_exp;
  wire f_tag_now  = accept && f_in == f_tag && !f_tag_acc;
  wire f_tag_lands = f_tag_age[FLat-1];  // at the block's outputs now
  wire [WordW-1:0] f_exp_now = f_tag_lands ? blk_word : f_exp;
  wire f_tag_leaves = deliver && f_out == f_tag && f_tag_acc && !f_tag_out;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_tag_acc   <= 1'b0;
      f_tag_out   <= 1'b0;
      f_have_exp  <= 1'b0;
      f_tag_empty <= 1'b0;
      f_tag_landed <= 1'b0;
      f_tag_age   <= {FLat{1'b0}};
      f_exp       <= {WordW{1'b0}};
    end else begin
      if (f_tag_now) begin
        f_tag_acc   <= 1'b1;
        f_tag_empty <= (f_held == 0);
      end
      f_tag_age <= {f_tag_age[FLat-2:0], f_tag_now};
      f_tag_landed <= f_tag_lands;
      if (f_tag_lands) begin
        f_have_exp <= 1'b1;
        f_exp      <= blk_word;
      end
      if (f_tag_leaves) f_tag_out <= 1'b1;
    end
  end

  // Where the tagged sample is while in the pipeline: the samples accepted
  // after it are the accepts of f_acc below its bit of f_tag_age.
  integer f_j;
  reg [FW-1:0] f_newer;
  always @(*) begin
    f_newer = {FW{1'b0}};
    for (f_j = 0; f_j < FLat; f_j = f_j + 1) begin
      if (f_tag_age[f_j]) f_newer = f_newer + f_popcount_below(f_acc, f_j);
    end
  end
  function automatic [FW-1:0] f_popcount_below(input [FLat-1:0] v, input integer n);
    integer b;
    begin
      f_popcount_below = {FW{1'b0}};
      for (b = 0; b < FLat; b = b + 1) if (b < n && v[b]) f_popcount_below = f_popcount_below + 1'b1;
    end
  endfunction
  function automatic [FW-1:0] f_popcount(input [FLat-1:0] v);
    integer b;
    begin
      f_popcount = {FW{1'b0}};
      for (b = 0; b < FLat; b = b + 1) if (v[b]) f_popcount = f_popcount + 1'b1;
    end
  endfunction

  // Its place in the queue, and its slot in the FIFO once there:
  // rd_slot_q + its place behind the output register (OutReg = 1: place 0
  // is the register's).
  wire [FW-1:0]    f_place = f_tag - f_out;
  wire [FW-1:0]    f_fifo_place = f_place - OutReg[FW-1:0];
  wire [FW:0]      f_slot_sum = rd_slot_q + f_fifo_place;
  wire [FW:0]      f_slot = (f_slot_sum >= FSlots) ? f_slot_sum - FSlots : f_slot_sum;
  wire [WordW-1:0] f_slot_word = slots[f_slot[PtrW-1:0] * WordW +: WordW];
  wire [FW:0]      f_wr_sum = rd_slot_q + fill_q;
  wire [FW:0]      f_wr = (f_wr_sum >= FSlots) ? f_wr_sum - FSlots : f_wr_sum;
  wire             f_stage = (OutReg != 0) && m_valid_o;  // the output register holds one

  // The previous cycle, for the properties that compare with it.
  reg             f_was_reset, f_was_held, f_was_ready;
  reg [WordW-1:0] f_was_word;
  always @(posedge clk_i) begin
    f_was_reset <= !rst_ni;
    f_was_held  <= m_valid_o && !m_ready_i;
    f_was_ready <= m_ready_i && rst_ni;
    f_was_word  <= out_word;
  end

  always @(*) begin
    if (!f_first) begin
      // ---- Reset: not valid in it, nor in the cycle after.
      if (f_was_reset) reset_idle: assert (!m_valid_o);
      // ---- AXI4-Stream: a raised m_valid_o holds, and its data, until a
      // transfer.
      if (f_was_held) begin
        valid_holds: assert (m_valid_o);
        data_holds: assert (out_word == f_was_word);
      end
      // ---- Throughput: a sink ready in a cycle leaves s_ready_o high in
      // the next, so with the sink ready a sample moves on every clock.
      if (f_was_ready) ready_follows: assert (s_ready_o);
      // ---- Bounded occupancy: never more than FDepth samples held.
      occupancy: assert (f_held <= FDepth);
      // ---- Nothing delivered that was not accepted.
      if (deliver) no_extra: assert (f_held != 0);
      // ---- The scoreboard: the tagged sample leaves as the delivery of
      // its index, after its FLat cycles in the block (and one in the
      // output register), with the block's result for it, bit for bit; an
      // empty wrapper and a ready sink deliver it exactly FLat + OutReg
      // cycles after its accept.
      if (deliver && f_out == f_tag) in_order: assert (f_tag_acc || f_tag_out);
      if (f_tag_leaves) begin
        not_early: assert (f_have_exp || (OutReg == 0 && f_tag_lands));
        bit_exact: assert (out_word == f_exp_now);
      end
      if ((OutReg != 0 ? f_tag_landed : f_tag_lands) && f_tag_empty && m_ready_i)
        latency: assert (f_tag_leaves);

`ifndef BRDF_FORMAL_INTERFACE_ONLY
      // ---- Invariants for the induction (left out to see a planted fault
      // fail an interface property of its own).
      assert (blk_valid == f_acc[FLat-1]);
      assert (credit_q <= FDepth && fill_q <= FSlots);
      assert (credit_q == fill_q + f_popcount(f_acc) + f_stage);
      assert (credit_q == f_held);
      assert (!s_ready_q || credit_q < FDepth);
      assert (rd_slot_q < FSlots && wr_slot_q < FSlots);
      assert (wr_slot_q == f_wr[PtrW-1:0]);
      // The output register is loaded before the FIFO keeps anything.
      if (OutReg != 0 && fill_q != 0) assert (m_valid_o);
      assert ((f_tag_age & ~f_acc) == 0);
      assert (f_popcount(f_tag_age) <= 1);
      if (f_tag_age != 0) assert (f_tag_acc && !f_have_exp && !f_tag_out);
      if (f_tag_acc && !f_tag_out) begin
        if (f_tag_age != 0) assert (f_tag == f_in - 1'b1 - f_newer);
        if (f_have_exp) begin
          if (OutReg != 0 && f_place == 0) assert (m_valid_o && out_word == f_exp);
          else assert (f_fifo_place < fill_q && f_slot_word == f_exp);
        end else assert (f_tag_age != 0);
      end
      if (f_tag_out) assert (f_have_exp && f_tag_acc);
      if (!f_tag_acc) assert (f_tag_age == 0 && !f_have_exp && !f_tag_out && f_tag - f_out >= f_held);
      if (f_tag_empty && f_tag_acc && !f_tag_out) assert (f_place == 0);
      if (f_tag_acc && !f_tag_out && f_tag_age != 0) assert (fill_q + f_stage <= f_place);
      if (OutReg != 0 && f_tag_landed) assert (f_have_exp && f_tag_acc && !f_tag_out);
`endif
    end
  end
