// The Verilated RTL (Verilator --cc) behind an sc_module with the ports of the
// SystemC model. One SC_METHOD per clock cycle copies the inputs, evaluates
// the rising edge, copies the outputs and lowers the model's clock again: a
// single activation per cycle. Verilator's --sc wrapper is slower
// (conventions.md); a method on both clock edges, one eval() each, measured
// 3.8e6 against 4.0e6 lockstep cycles/s for this one.
#pragma once

#include <cstdint>
#include <memory>
#include <systemc>
#include <vector>

#include "brdf/format.h"

class VerilatedContext;
class Vbrdf_block;

namespace brdf::lockstep {

class RtlBlock : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk;
  sc_core::sc_in<bool> rst_n;
  sc_core::sc_in<bool> in_valid;
  sc_core::sc_in<sc_dt::sc_uint<fmt::kNBits>> n;
  sc_core::sc_in<sc_dt::sc_uint<fmt::kCosBits>> cos;
  sc_core::sc_out<bool> out_valid;
  sc_core::sc_out<sc_dt::sc_uint<fmt::kOutBits>> spec;
  sc_core::sc_out<bool> range_err;

  SC_HAS_PROCESS(RtlBlock);
  // prom_words: kPromDepth words of the format the RTL was Verilated with
  // (format.h's defaults), written into its PROM memory: the RTL is
  // Verilated without a PromFile, since that is fixed at Verilation and the
  // image here is chosen per run.
  RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words);
  ~RtlBlock() override;

 private:
  void step();

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Vbrdf_block> top_;
};

}  // namespace brdf::lockstep
