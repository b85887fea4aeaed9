// The ports of a lanes model (brdf_lanes.v, and brdf_pow_lanes.v that
// tb/exhaustive/CMakeLists.txt writes): UNITS copies of the block's ports,
// unit u at index u, for a module whose parameters define UNITS.
  input  wire                      clk_i,
  input  wire                      rst_ni,
  input  wire                      in_valid_i  [UNITS],
  input  wire [`BRDF_N_BITS-1:0]   n_i         [UNITS],
  input  wire [`BRDF_COS_BITS-1:0] cos_i       [UNITS],
  output wire                      out_valid_o [UNITS],
  output wire [`BRDF_OUT_BITS-1:0] spec_o      [UNITS],
  output wire                      range_err_o [UNITS]
