// Lanes copies of brdf_block side by side, for brdf-exhaustive: one
// evaluation of the Verilated model clocks Lanes vectors, so that the cost
// of driving eval() is shared. Each lane is the RTL as shipped, with its own
// PROM (its own copy of the image, or its own case ROM); the lanes share
// the clock and the reset and nothing else.
`default_nettype none
`include "brdf_format.vh"

module brdf_lanes #(
  parameter  integer Lanes     = 16,
  parameter  integer Squarings = 0,
  parameter          PromStyle = "file",
  parameter  integer Pipeline  = 0,
  localparam integer UNITS     = Lanes
) (
`include "lanes_ports.vh"
);

  for (genvar l = 0; l < Lanes; l++) begin : g_lane
    brdf_block #(.Squarings (Squarings), .PromStyle (PromStyle), .Pipeline (Pipeline)) block (
      .clk_i       (clk_i),
      .rst_ni      (rst_ni),
      .in_valid_i  (in_valid_i[l]),
      .n_i         (n_i[l]),
      .cos_i       (cos_i[l]),
      .out_valid_o (out_valid_o[l]),
      .spec_o      (spec_o[l]),
      .range_err_o (range_err_o[l])
    );
  end

endmodule

`default_nettype wire
