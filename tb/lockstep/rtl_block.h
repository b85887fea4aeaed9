// The Verilated RTL (Verilator --cc) behind an sc_module with the ports of the
// SystemC model. One SC_METHOD per clock cycle copies the inputs, evaluates
// the rising edge, copies the outputs and lowers the model's clock again: a
// single activation per cycle. Verilator's --sc wrapper is slower
// (measured on this machine class); a method on both clock edges, one eval() each, measured
// 3.8e6 against 4.0e6 lockstep cycles/s for this one. Only when it writes a
// waveform does the model follow every clock edge and input change, so that
// the waveform shows them when they happen.
//
// Verilator fixes the Squarings parameter when it Verilates, so the
// executable holds one Verilated class per squarings count (Vbrdf_block,
// Vbrdf_block_k1 .. _k3) and RtlBlock drives the one asked for.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/format.h"

class VerilatedContext;
class VerilatedFstC;

namespace brdf::lockstep {

// One Verilated brdf_block, whatever its Squarings: the ports, eval, the
// PROM backdoor and tracing (rtl_block.cpp has one per Verilated class).
class VerilatedBlock {
 public:
  virtual ~VerilatedBlock() = default;
  virtual void set_inputs(bool clk, bool rst_n, bool valid, uint32_t n, uint32_t cos) = 0;
  virtual void set_clk(bool clk) = 0;
  virtual void eval() = 0;
  virtual bool out_valid() const = 0;
  virtual uint32_t spec() const = 0;
  virtual bool range_err() const = 0;
  // false: a mutation netlist, whose PROM holds the committed image.
  virtual bool write_prom(const std::vector<uint32_t>& words) = 0;
  virtual void trace(VerilatedFstC* fst) = 0;
  virtual void final() = 0;
};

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
  //
  // squarings: the Squarings the RTL is built with, 0 .. fmt::kMaxSquarings;
  // prom_words then hold j above a.
  RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
           const std::string& fst_path = "", int squarings = 0);
  ~RtlBlock() override;

  // Writes the last time step and closes the waveform (again: nothing).
  void close_trace();

 private:
  void step();
  void step_traced();

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<VerilatedBlock> top_;
  std::unique_ptr<VerilatedFstC> fst_;
  // The state of a time step is dumped when the next one begins: only then
  // are all its delta cycles done.
  uint64_t pending_ps_ = 0;
  bool pending_ = false;
};

}  // namespace brdf::lockstep
