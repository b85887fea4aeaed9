// The Verilated RTL (Verilator --cc) behind an sc_module with the ports of the
// SystemC model. One SC_METHOD per clock cycle copies the inputs, evaluates
// the rising edge, copies the outputs and lowers the model's clock again: a
// single activation per cycle. Verilator's --sc wrapper is slower
// (conventions.md); a method on both clock edges, one eval() each, measured
// 3.8e6 against 4.0e6 lockstep cycles/s for this one. Only when it writes a
// waveform does the model follow every clock edge and input change, so that
// the waveform shows them when they happen.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/format.h"

class VerilatedContext;
class VerilatedFstC;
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
  //
  // fst_path: "" for no waveform; else the RTL's FST waveform goes there,
  // and the model is evaluated on both clock edges and on every input change
  // (not once per cycle), so that the waveform shows the clock and the
  // inputs when they really change.
  RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
           const std::string& fst_path = "");
  ~RtlBlock() override;

  // Writes the last time step and closes the waveform (again: nothing).
  void close_trace();

 private:
  void step();
  void step_traced();

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Vbrdf_block> top_;
  std::unique_ptr<VerilatedFstC> fst_;
  // The state of a time step is dumped when the next one begins: only then
  // are all its delta cycles done.
  uint64_t pending_ps_ = 0;
  bool pending_ = false;
};

}  // namespace brdf::lockstep
