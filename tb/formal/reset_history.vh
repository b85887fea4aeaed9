// What the block's proofs share (included in a module with clk_i, rst_ni
// and a localparam Latency): the first cycle is in reset, afterwards the
// reset is free; h_rst_n holds rst_ni of the last Latency cycles (bit i =
// i + 1 cycles ago), and `through` holds when the sample of Latency cycles
// ago is through: no reset from its cycle to this one.
reg [Latency-1:0] h_rst_n;
always @(posedge clk_i) h_rst_n <= {h_rst_n[Latency-2:0], rst_ni};

reg first = 1'b1;
always @(posedge clk_i) first <= 1'b0;
always @(*) if (first) assume (!rst_ni);

wire through = rst_ni && &h_rst_n;
