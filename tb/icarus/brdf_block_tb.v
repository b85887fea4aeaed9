// Icarus Verilog testbench of brdf_block: one stimulus line in, one output
// line out, per clock cycle.
//
//   iverilog -g2012 -I rtl -Pbrdf_block_tb.PromFile='"<abs>/rom/a_coeffs.hex"' \
//            [-Pbrdf_block_tb.Squarings=K] -o tb.vvp tb/icarus/brdf_block_tb.v -c rtl/brdf_block.f
//
// Squarings (default 0, the paper's block) goes to brdf_block: K = 1..3
// squaring stages, with the image rom/a_coeffs_k<K>.hex, latency 4 + K.
//   vvp -n tb.vvp [-fst] +stim=<stimulus file> +out=<output file> [+vcd=<waveform>]
//
// +vcd writes the waveform (VCD; FST with vvp's -fst), brdf_block_tb and the
// block below it as brdf_block_tb.brdf_block.
//
// Stimulus line: "rst_n in_valid n cos" in hex (cos: the 18-bit SQ1.16
// code); lines starting with '#' are comments. Output line for that cycle:
// "out_valid spec range_err" in hex (%h: X and Z bits print as x/X, z/Z),
// sampled after the cycle's inputs are applied (an rst_n of 0 shows at
// once: the reset is asynchronous) and before its rising clock edge.
// brdf-vectors writes the stimuli and runs them through Verilator in the
// same format. No `timescale: the delays only order events within a cycle,
// and the RTL has none either.
`default_nettype none
`include "brdf_format.vh"

module brdf_block_tb;

  parameter PromFile = "";
  parameter integer Squarings = 0;

  localparam integer NW   = `BRDF_N_BITS;
  localparam integer CosW = `BRDF_COS_BITS;
  localparam integer OutW = `BRDF_OUT_BITS;

  reg            clk = 1'b0;
  reg            rst_n;
  reg            in_valid;
  reg [NW-1:0]   n;
  reg [CosW-1:0] cos;
  wire           out_valid;
  wire [OutW-1:0] spec;
  wire           range_err;

  brdf_block #(
    .PromFile  (PromFile),
    .Squarings (Squarings)
  ) brdf_block (  // named as in the other harnesses' waveforms (docs/waveforms.md)
    .clk_i       (clk),
    .rst_ni      (rst_n),
    .in_valid_i  (in_valid),
    .n_i         (n),
    .cos_i       (cos),
    .out_valid_o (out_valid),
    .spec_o      (spec),
    .range_err_o (range_err)
  );

  reg [8*4096-1:0] stim_path;
  reg [8*4096-1:0] out_path;
  reg [8*4096-1:0] vcd_path;
  reg [8*4096-1:0] skipped;
  integer stim_fd;
  integer out_fd;
  integer ch;
  integer fields;
  integer line_no;
  integer cycles;
  reg [31:0] f_rst_n;
  reg [31:0] f_in_valid;
  reg [31:0] f_n;
  reg [31:0] f_cos;

  initial begin
    if (PromFile == "") $fatal(1, "brdf_block_tb: PromFile: expected the PROM image (iverilog -P)");
    if (!$value$plusargs("stim=%s", stim_path)) $fatal(1, "brdf_block_tb: expected +stim=<file>");
    if (!$value$plusargs("out=%s", out_path)) $fatal(1, "brdf_block_tb: expected +out=<file>");
    stim_fd = $fopen(stim_path, "r");
    if (stim_fd == 0) $fatal(1, "brdf_block_tb: %0s: cannot open", stim_path);
    out_fd = $fopen(out_path, "w");
    if (out_fd == 0) $fatal(1, "brdf_block_tb: %0s: cannot create", out_path);
    if ($value$plusargs("vcd=%s", vcd_path)) begin
      $dumpfile(vcd_path);
      $dumpvars(0, brdf_block_tb);
    end

    // Past time 0, so that the first rst_n = 0 is a negative edge every
    // register's always block sees.
    #1;
    line_no = 0;
    cycles  = 0;
    ch = $fgetc(stim_fd);
    while (ch != -1) begin
      line_no = line_no + 1;
      if (ch == "#") begin
        fields = $fgets(skipped, stim_fd);
      end else begin
        fields = $ungetc(ch, stim_fd);
        fields = $fscanf(stim_fd, "%h %h %h %h\n", f_rst_n, f_in_valid, f_n, f_cos);
        if (fields != 4)
          $fatal(1, "brdf_block_tb: %0s: line %0d: expected 'rst_n in_valid n cos' in hex",
                 stim_path, line_no);
        if (f_rst_n > 1 || f_in_valid > 1 || f_n >= (1 << NW) || f_cos >= (1 << CosW))
          $fatal(1, "brdf_block_tb: %0s: line %0d: field out of range (rst_n, in_valid: 0/1; n < 2^%0d; cos < 2^%0d)",
                 stim_path, line_no, NW, CosW);
        rst_n    = f_rst_n[0];
        in_valid = f_in_valid[0];
        n        = f_n[NW-1:0];
        cos      = f_cos[CosW-1:0];
        #1;
        $fwrite(out_fd, "%h %h %h\n", out_valid, spec, range_err);
        #4 clk = 1'b1;
        #5 clk = 1'b0;
        cycles = cycles + 1;
      end
      ch = $fgetc(stim_fd);
    end
    $fclose(stim_fd);
    $fclose(out_fd);
    $display("brdf_block_tb: %0d cycles, Squarings %0d (latency %0d)", cycles, Squarings,
             `BRDF_LATENCY + Squarings);
    $finish;
  end

endmodule

`default_nettype wire
