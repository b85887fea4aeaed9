// The Verilated RTL (Verilator --cc) behind an sc_module with the ports of the
// SystemC model. One SC_METHOD per clock cycle copies the inputs, evaluates
// the rising edge, copies the outputs and lowers the model's clock again: a
// single activation per cycle. Verilator's --sc wrapper is slower
// (measured on this machine class); a method on both clock edges, one eval() each, measured
// 3.8e6 against 4.0e6 lockstep cycles/s for this one. Only when it writes a
// waveform does the model follow every clock edge and input change, so that
// the waveform shows them when they happen.
//
// Verilator fixes the Squarings and Pipeline parameters when it Verilates,
// so the executable holds one Verilated class per configuration
// (Vbrdf_block, Vbrdf_block_k1 .. _k3, Vbrdf_block_p1, Vbrdf_block_p1_k1 ..
// _k3) and RtlBlock drives the one asked for.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/format.h"
#include "brdf_sc/block_ports.h"

namespace brdf::lockstep {

// One Verilated brdf_block, whatever its Squarings: the ports, eval and
// tracing of its driver (model/verilated/brdf/verilated_block.h; rtl_block.cpp
// has one per Verilated class).
class VerilatedBlock {
 public:
  virtual ~VerilatedBlock() = default;
  virtual void set_inputs(bool clk, bool rst_n, bool valid, uint32_t n, uint32_t cos) = 0;
  virtual void set_clk(bool clk) = 0;
  virtual void eval() = 0;
  virtual bool out_valid() const = 0;
  virtual uint32_t spec() const = 0;
  virtual bool range_err() const = 0;
  // false: the waveform cannot be created.
  virtual bool open_trace(const std::string& fst_path) = 0;
  virtual void dump(uint64_t at_ps) = 0;
  virtual void close_trace() = 0;
};

class RtlBlock : public sc_core::sc_module, public sc::BlockPorts {
 public:
  SC_HAS_PROCESS(RtlBlock);
  // prom_words: kPromDepth words of the format the RTL was Verilated with
  // (format.h's defaults), which its PROM reads when the model is built: the
  // RTL is Verilated without a PromFile, since that is fixed at Verilation
  // and the image here is chosen per run. (A mutation netlist keeps the
  // committed image it is built with.)
  //
  // fst_path: "" for no waveform; else the RTL's FST waveform goes there,
  // and the model is evaluated on both clock edges and on every input change
  // (not once per cycle), so that the waveform shows the clock and the
  // inputs when they really change.
  //
  // squarings: the Squarings the RTL is built with, 0 .. fmt::kMaxSquarings;
  // prom_words then hold j above a. pipeline: its Pipeline, 0 or 1.
  RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
           const std::string& fst_path = "", int squarings = 0, int pipeline = 0);
  // The segmented quadratic (rtl/brdf_seg.v, class Vbrdf_seg, the same
  // ports): seg_words its kPromDepth words of seg::kWordBits bits.
  RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint64_t>& seg_words,
           const std::string& fst_path = "");
  ~RtlBlock() override;

  // Writes the last time step and closes the waveform (again: nothing).
  void close_trace();

 private:
  void start(const std::string& fst_path);
  void step();
  void step_traced();

  std::unique_ptr<VerilatedBlock> top_;
  bool tracing_ = false;
  // The state of a time step is dumped when the next one begins: only then
  // are all its delta cycles done.
  uint64_t pending_ps_ = 0;
  bool pending_ = false;
};

}  // namespace brdf::lockstep
