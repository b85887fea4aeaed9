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
// brdf-user-flow-check. What it shares with user_flow_tb.sv is in
// tb/rtl/user_flow_bench.svh.
`default_nettype none
`include "brdf_format.vh"

module user_flow_stream_tb #(
  parameter PromFile = ""
);

`include "tb/rtl/user_flow_bench.svh"

  localparam int Samples = 1000;

  // The wrapper's other ports, connected by name.
  logic            s_valid_i = 1'b0;
  logic [NW-1:0]   s_n_i     = '0;
  logic [CosW-1:0] s_cos_i   = '0;
  logic            m_ready_i = 1'b0;
  wire             s_ready_o;
  wire             m_valid_o;
  wire [OutW-1:0]  m_spec_o;
  wire             m_range_err_o;

  brdf_stream #(
    .PromFile (PromFile)
  ) dut (.*);

  // The wrapper's valid and ready outputs come from registers, so the
  // transfers of the rising edge ahead are known once the inputs are set.
  function automatic void step();
    // Each side busy a quarter of the time.
    if (!s_valid_i || s_ready_o) begin  // a raised valid holds until taken
      s_valid_i = sent < Samples && rnd[31:30] != 2'b00;
      s_n_i     = rnd[9:0];
      s_cos_i   = rnd[28] ? rnd[27:10] : {2'b00, rnd[25:10]};
    end
    m_ready_i = rnd[29:28] != 2'b00;
    if (s_valid_i && s_ready_o) take(s_n_i, s_cos_i);
    if (m_valid_o && m_ready_i) answer(m_spec_o, m_range_err_o);
  endfunction

  initial run("user_flow_stream_tb", Samples, 4 * Samples + 100, 32'h1b87_3593);

endmodule

`default_nettype wire
