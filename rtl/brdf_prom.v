// The PROM of a(n), after OpenTitan's prim_rom: the words and a synchronous
// read. Address 0 holds a(1) and addresses above 1000 hold a(1000), so RG1
// addresses it directly. The words come, by Style, from
//   "file"  MemInitFile, a $readmemh image (one word per address). With
//           MemInitFile = "" they are undefined until a testbench loads them:
//           with BRDF_PROM_RUN_TIME_IMAGE defined (the project's own
//           Verilations), the image its driver names at run time
//           (model/verilated/brdf/verilated_block.h);
//   "case"  the module brdf_prom_case, a case statement that brdf-promgen
//           writes from the same table (rom/a_coeffs*.v), for flows that
//           read no image files, such as ASIC synthesis.
// Both share the one registered read below.
`default_nettype none
`include "brdf_format.vh"

module brdf_prom #(
  parameter  integer AddrW       = `BRDF_N_BITS,
  parameter  integer DataW       = `BRDF_A_WORD,
  parameter          MemInitFile = "",
  // Out of the waveforms, so that both styles trace the same signals.
  /* verilator tracing_off */
  parameter          Style       = "file",
  /* verilator tracing_on */
  localparam integer DEPTH       = 1 << AddrW
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire [AddrW-1:0] addr_i,
  output wire [DataW-1:0] data_o
);

  wire [DataW-1:0] data_d;

  /* verilator tracing_off */
  if (Style == "case") begin : g_case
    brdf_prom_case words (
      .addr_i (addr_i),
      .data_o (data_d)
    );
  end else begin : g_file
    reg [DataW-1:0] mem [0:DEPTH-1];

    initial begin
      if (MemInitFile != "") begin
        $readmemh(MemInitFile, mem);
      end
    end

`ifdef BRDF_PROM_RUN_TIME_IMAGE
    // The project's Verilator benches choose the image per run, while
    // MemInitFile is fixed when Verilating: their driver names the file
    // through this DPI import ("" for none). An import, not an export: the
    // several Verilated configurations of one executable then share a
    // single C function. A context import, so that the driver can tell
    // PROMs apart by their scope and give one lane of the exhaustive run
    // its own image. Only their Verilations define the macro
    // (model/verilated/CMakeLists.txt), since only their driver defines the
    // function: a user's own Verilator build links with nothing added.
    import "DPI-C" context function string brdf_prom_image_file();
    initial begin : load_run_time_image
      string image_file;
      if (MemInitFile == "") begin
        image_file = brdf_prom_image_file();
        if (image_file != "") begin
          $readmemh(image_file, mem);
        end
      end
    end
`endif

    assign data_d = mem[addr_i];
  end

  if (Style != "file" && Style != "case") begin : g_bad_style
    // Elaboration stops here, naming the fault, in every tool (Icarus 11
    // has no elaboration-time $error).
    brdf_prom_style_must_be_file_or_case bad_style ();
  end
  /* verilator tracing_on */

  reg  [DataW-1:0] data_q;

  // Reset like every other register of the block, so that no undefined
  // word reaches MUL2 after a reset.
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      data_q <= {DataW{1'b0}};
    end else begin
      data_q <= data_d;
    end
  end

  assign data_o = data_q;

endmodule

`default_nettype wire
