// The inputs and outputs of a unit with brdf_block's ports on plain
// signals, clocked by hand: edge() is one rising edge followed by a falling
// one. The unit tests' harnesses derive from it and bind their models.
#pragma once

#include <cstdint>
#include <systemc>

#include "brdf/format.h"

namespace brdf::sc_test {

using SpecSignal = sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>>;

struct ClockedHarness {
  sc_core::sc_signal<bool> clk{"clk"}, rst_n{"rst_n"}, in_valid{"in_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};
  sc_core::sc_signal<bool> out_valid{"out_valid"}, range_err{"range_err"};
  SpecSignal spec{"spec"};

  // The shared inputs to block; its outputs to the signals given.
  template <typename Block>
  void bind(Block& block, sc_core::sc_signal<bool>& valid, SpecSignal& result,
            sc_core::sc_signal<bool>& range) {
    block.clk(clk);
    block.rst_n(rst_n);
    block.in_valid(in_valid);
    block.n(n);
    block.cos(cos);
    block.out_valid(valid);
    block.spec(result);
    block.range_err(range);
  }
  void settle() { sc_core::sc_start(1, sc_core::SC_NS); }
  void edge() {
    clk.write(true);
    settle();
    clk.write(false);
    settle();
  }
  void drive(bool valid, uint32_t n_in, uint32_t cos_in) {
    in_valid.write(valid);
    n.write(n_in);
    cos.write(cos_in);
  }
};

}  // namespace brdf::sc_test
