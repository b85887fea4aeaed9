// The stimulus and the trace of a unit with brdf_block's ports under Icarus,
// shared by brdf_pow_tb.v and brdf_seg_tb.v: included in the bench's module
// before it instantiates the unit on these signals. Random n (out-of-range
// and small ones often) and cos codes (the edge codes often), random
// in_valid, and resets in mid-stream. Every clock edge is written as one
// line, its inputs and the outputs after it:
//
//   rst_n in_valid n(hex) cos(hex) | out_valid range_err spec(hex)
//
// The bench knows nothing of the arithmetic: the unit's exhaustive tool
// checks every line against the golden model (--check-trace,
// tb/exhaustive/trace_check.h; run_icarus.cmake).
//
//   vvp -n tb.vvp +out=FILE [+seed=S] [+edges=N]
  reg                        clk = 1'b0;
  reg                        rst_n = 1'b0;
  reg                        in_valid = 1'b0;
  reg  [`BRDF_N_BITS-1:0]    n = 0;
  reg  [`BRDF_COS_BITS-1:0]  cos = 0;
  wire                       out_valid, range_err;
  wire [`BRDF_OUT_BITS-1:0]  spec;

  reg [1023:0] out_path;
  integer out, seed, edges, e, r;

  // A cos code: one of the edges of the format an eighth of the time
  // (0, the smallest and largest fractions, 1.0, above 1.0, negative),
  // else any code.
  function [`BRDF_COS_BITS-1:0] pick_cos(input integer rnd, input integer rnd2);
    case (rnd[5:3])
      3'd0:    pick_cos = rnd2[2] ? 18'h00000 : 18'h00001;
      3'd1:    pick_cos = rnd2[2] ? 18'h0ffff : 18'h10000;
      3'd2:    pick_cos = rnd2[2] ? 18'h10001 : 18'h3ffff;
      default: pick_cos = rnd2[17:0];
    endcase
  endfunction

  initial begin
    if (!$value$plusargs("out=%s", out_path)) begin
      $display("FAIL: +out=FILE expected");
      $finish;
    end
    if (!$value$plusargs("seed=%d", seed)) seed = 1;
    if (!$value$plusargs("edges=%d", edges)) edges = 20000;
    out = $fopen(out_path, "w");
    if (out == 0) begin
      $display("FAIL: cannot write %0s", out_path);
      $finish;
    end
    for (e = 0; e < edges; e = e + 1) begin
      // Inputs for this edge: reset for the first 3 edges, then for 2
      // edges at a third of the run and 1 at two thirds.
      rst_n = !(e < 3 || e == edges / 3 || e == edges / 3 + 1 || e == 2 * edges / 3);
      r = $random(seed);
      in_valid = r[0] | r[1];
      // n: any code a quarter of the time (range errors among them), 1..64
      // (where cos^n is far from 0 for most cos) a quarter, else 1..1000.
      case (r[7:6])
        2'd0:    n = r[17:8];
        2'd1:    n = 1 + r[13:8];
        default: n = 1 + ($unsigned(r) >> 8) % 1000;
      endcase
      cos = pick_cos(r, $random(seed));
      #5 clk = 1'b1;
      #1 $fdisplay(out, "%b %b %h %h | %b %b %h", rst_n, in_valid, n, cos, out_valid, range_err, spec);
      #4 clk = 1'b0;
    end
    $fclose(out);
    $display("PASS: %0d edges written", edges);
    $finish;
  end

