// The PROM of a(n), after OpenTitan's prim_rom: contents from MemInitFile
// (a $readmemh image, one word per address) and a synchronous read. Address
// 0 holds a(1) and addresses above 1000 hold a(1000), so RG1 addresses it
// directly. With MemInitFile = "" the contents are undefined until a
// testbench loads them: under Verilator, the image its driver names at run
// time (model/verilated/brdf/verilated_block.h).
`default_nettype none
`include "brdf_format.vh"

module brdf_prom #(
  parameter  integer AddrW       = `BRDF_N_BITS,
  parameter  integer DataW       = `BRDF_A_WORD,
  parameter          MemInitFile = "",
  localparam integer DEPTH       = 1 << AddrW
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire [AddrW-1:0] addr_i,
  output wire [DataW-1:0] data_o
);

  reg [DataW-1:0] mem [0:DEPTH-1];

  initial begin
    if (MemInitFile != "") begin
      $readmemh(MemInitFile, mem);
    end
  end

`ifdef VERILATOR
  // The Verilator benches choose the image per run, while MemInitFile is
  // fixed when Verilating: their driver names the file through this DPI
  // import ("" for none). An import, not an export: the several Verilated
  // configurations of one executable then share a single C function.
  import "DPI-C" function string brdf_prom_image_file();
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

  wire [DataW-1:0] data_d = mem[addr_i];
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
