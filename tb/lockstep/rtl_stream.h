// The Verilated brdf_stream (Verilator --cc) behind an sc_module with the
// ports of the SystemC BrdfStream. As RtlBlock: one SC_METHOD per rising
// edge (and on the falling edge of rst_n) copies the inputs, evaluates the
// edge, lowers the model's clock again and copies the outputs. Once per
// edge is enough: no output of brdf_stream depends on an input without a
// register in between (s_ready_o is a register; m_valid_o and the data come
// from the FIFO's registers and the block's output registers, or with
// OutReg = 1 from the output register).
//
// One Verilated class per Squarings and OutReg (Vbrdf_stream,
// Vbrdf_stream_k1 .. _k3; Vbrdf_stream_out_reg, Vbrdf_stream_out_reg_k1 ..
// _k3); no waveform.
#pragma once

#include <cstdint>
#include <memory>
#include <systemc>
#include <vector>

#include "brdf/format.h"
#include "brdf_sc/stream_ports.h"

namespace brdf::lockstep {

// The inputs and outputs of one Verilated brdf_stream, whatever its Squarings.
class VerilatedStream {
 public:
  struct In {
    bool clk, rst_n, s_valid;
    uint32_t s_n, s_cos;
    bool m_ready;
  };
  struct Out {
    bool s_ready, m_valid;
    uint32_t m_spec;
    bool m_range_err;
  };
  virtual ~VerilatedStream() = default;
  virtual void set_inputs(const In& in) = 0;
  virtual void set_clk(bool clk) = 0;
  virtual void eval() = 0;
  virtual Out outputs() const = 0;
};

class RtlStream : public sc_core::sc_module, public sc::StreamPorts {
 public:
  SC_HAS_PROCESS(RtlStream);
  // prom_words, squarings: as RtlBlock's; out_reg: the wrapper's OutReg.
  RtlStream(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
            int squarings, bool out_reg);
  ~RtlStream() override;

 private:
  void step();

  std::unique_ptr<VerilatedStream> top_;
};

}  // namespace brdf::lockstep
