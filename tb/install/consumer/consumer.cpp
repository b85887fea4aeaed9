// brdf::sc::BrdfBlock from an installed package, on plain signals: each
// sample is held for the block's latency, and the output must be the golden
// datapath's for it. consumer [IMAGE.hex]: the installed a_coeffs.hex by
// default. Exit 0 all equal, 1 a difference, 2 a bad image.
#include <cstdio>
#include <systemc>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf_sc/brdf_block.h"

int sc_main(int argc, char* argv[]) {
  namespace fmt = brdf::fmt;
  const brdf::LoadedProm image = brdf::load_checked_prom(argc > 1 ? argv[1] : BRDF_IMAGE);
  if (!image.error.empty()) {
    std::fprintf(stderr, "consumer: %s\n", image.error.c_str());
    return 2;
  }
  sc_core::sc_signal<bool> clk{"clk"}, rst_n{"rst_n"}, in_valid{"in_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};
  sc_core::sc_signal<bool> out_valid{"out_valid"}, range_err{"range_err"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> spec{"spec"};
  brdf::sc::BrdfBlock dut("dut", image);
  dut.clk(clk), dut.rst_n(rst_n), dut.in_valid(in_valid), dut.n(n), dut.cos(cos);
  dut.out_valid(out_valid), dut.spec(spec), dut.range_err(range_err);

  const auto edge = [&] {
    clk.write(true);
    sc_core::sc_start(1, sc_core::SC_NS);
    clk.write(false);
    sc_core::sc_start(1, sc_core::SC_NS);
  };
  rst_n.write(false);
  edge();
  rst_n.write(true);
  const uint32_t samples[][2] = {{1, 0x08000}, {10, 0x0f800}, {100, 0x0fe00}, {512, 0x0ffc0},
                                 {1000, 0x10000}, {1000, 0x0fffe}};
  int equal = 0;
  for (const auto& [n_in, cos_in] : samples) {
    n.write(n_in), cos.write(cos_in), in_valid.write(true);
    for (int i = 0; i < dut.latency(); ++i) edge();
    const uint32_t want = brdf::fixed::spec(image.words[n_in], cos_in);
    const uint32_t got = spec.read().to_uint();
    std::printf("n=%u cos=0x%05x: spec 0x%05x, golden 0x%05x\n", n_in, cos_in, got, want);
    if (got != want || !out_valid.read() || range_err.read()) return 1;
    ++equal;
  }
  std::printf("consumer: %d samples through brdf::sc::BrdfBlock, equal to brdf::fixed::spec\n",
              equal);
  return 0;
}
