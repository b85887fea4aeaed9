// user_flow_tb.sv for the stream wrapper, through its own list, from the
// repository root (ctest rtl_user_flow_verilator_stream):
//
//   $ verilator --binary --timing -f rtl/brdf_stream.f -GPromFile='"rom/a_coeffs.hex"' \
//       tb/rtl/user_flow_stream_tb.sv --top-module user_flow_stream_tb
//   $ obj_dir/Vuser_flow_stream_tb
//
// A random source and a random sink, so that the wrapper stalls both ways;
// one line per result taken, with the inputs of the sample it belongs to
// (results come in the order of the samples):
//   user_flow_stream_tb: n <hex> cos <hex> spec <hex> range_err <0|1>
// and at the end "user_flow_stream_tb: <count> results", for
// brdf-user-flow-check.
`default_nettype none
`include "brdf_format.vh"

module user_flow_stream_tb #(
  parameter PromFile = ""
);

  localparam int NW      = `BRDF_N_BITS;
  localparam int CosW    = `BRDF_COS_BITS;
  localparam int OutW    = `BRDF_OUT_BITS;
  localparam int Samples = 1000;

  logic            clk     = 1'b0;
  logic            rst_n   = 1'b1;
  logic            s_valid = 1'b0;
  logic [NW-1:0]   s_n     = '0;
  logic [CosW-1:0] s_cos   = '0;
  logic            m_ready = 1'b0;
  wire             s_ready;
  wire             m_valid;
  wire [OutW-1:0]  m_spec;
  wire             m_range_err;

  brdf_stream #(
    .PromFile (PromFile)
  ) dut (
    .clk_i         (clk),
    .rst_ni        (rst_n),
    .s_valid_i     (s_valid),
    .s_ready_o     (s_ready),
    .s_n_i         (s_n),
    .s_cos_i       (s_cos),
    .m_valid_o     (m_valid),
    .m_ready_i     (m_ready),
    .m_spec_o      (m_spec),
    .m_range_err_o (m_range_err)
  );

  initial forever #5 clk = ~clk;

  // xorshift32: the same run every time.
  logic [31:0] rnd = 32'h1b87_3593;
  function automatic logic [31:0] next(logic [31:0] x);
    x = x ^ (x << 13);
    x = x ^ (x >> 17);
    return x ^ (x << 5);
  endfunction

  // The samples accepted and not yet delivered, oldest first.
  logic [NW-1:0]   sent_n   [$];
  logic [CosW-1:0] sent_cos [$];

  int sent    = 0;
  int results = 0;
  int cycle   = 0;

  // The inputs change at the falling edge. The wrapper's valid and ready
  // outputs come from registers, so the transfers of the rising edge ahead
  // are known once the inputs are set.
  initial begin
    #1 rst_n = 1'b0;  // an edge the asynchronous reset sees
    repeat (2) @(negedge clk);
    rst_n = 1'b1;
    while (results < Samples) begin
      @(negedge clk);
      cycle++;
      if (cycle > 4 * Samples + 100)
        $fatal(1, "user_flow_stream_tb: %0d results of %0d", results, Samples);
      rnd = next(rnd);
      // Each side busy a quarter of the time.
      if (!s_valid || s_ready) begin  // a raised valid holds until taken
        s_valid = sent < Samples && rnd[31:30] != 2'b00;
        s_n     = rnd[9:0];
        s_cos   = rnd[28] ? rnd[27:10] : {2'b00, rnd[25:10]};
      end
      m_ready = rnd[29:28] != 2'b00;
      if (s_valid && s_ready) begin
        sent_n.push_back(s_n);
        sent_cos.push_back(s_cos);
        sent++;
      end
      if (m_valid && m_ready) begin
        if (sent_n.size() == 0) $fatal(1, "user_flow_stream_tb: a result with no sample taken");
        $display("user_flow_stream_tb: n %03h cos %05h spec %05h range_err %0d", sent_n[0],
                 sent_cos[0], m_spec, m_range_err);
        void'(sent_n.pop_front());
        void'(sent_cos.pop_front());
        results++;
      end
    end
    $display("user_flow_stream_tb: %0d results", results);
    $finish;
  end

endmodule

`default_nettype wire
