// The stream wrapper (rtl/brdf_stream.v, docs/stream.md) as a SystemC
// module: a BrdfBlock, instantiated as a child and joined by signals, behind
// valid/ready handshakes with the AXI4-Stream rules.
//
// The block cannot stall, so a sample is taken only against a credit: a
// place in the output queue that is sure to be free when the sample leaves
// the pipeline, latency() edges after it was taken. The model keeps
//   - outstanding_: the samples taken and not yet handed to the sink;
//   - a ring of latency() + 1 results, filled from the block's output when
//     what the ring offers is not taken at once;
//   - with out_reg, an output stage: one result, valid or not, between the
//     ring and the source port (the RTL's OutReg = 1);
//   - ready_: s_ready, a register, true after an edge when outstanding_ is
//     below depth() = latency() + 1 + out_reg, the ring's places and the
//     stage's.
// An empty ring offers the block's output as it comes (fall-through). The
// ring's offer is the source port itself without out_reg, so a sample taken
// into an empty wrapper is on m_valid latency() - 1 clocks after the edge
// that took it, as the RTL; with out_reg the stage takes the offer whenever
// it is free or emptied by the transfer, one clock later.
//
// One SC_METHOD on the rising clock edge and the falling edge of rst_n holds
// the registers; two more, combinational, drive the block's in_valid (the
// accept) and the source port from the registers and the block's outputs.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <systemc>

#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf_sc/brdf_block.h"
#include "brdf_sc/stream_ports.h"

namespace brdf::sc {

class BrdfStream : public sc_core::sc_module, public StreamPorts {
 public:
  SC_HAS_PROCESS(BrdfStream);
  // image: as BrdfBlock takes it; its squarings k sets the block's, the
  // latency fmt::latency(k) and the depth. out_reg: the output stage, as
  // the RTL's OutReg = 1. Throws std::invalid_argument, as BrdfBlock, when
  // the image is bad.
  BrdfStream(const sc_core::sc_module_name& name, const LoadedProm& image, bool out_reg = false);

  int latency() const { return block_.latency(); }
  int depth() const { return depth_; }
  int squarings() const { return block_.squarings(); }
  bool out_reg() const { return out_reg_; }
  // The registers, for a test: samples taken and not delivered, results held.
  int outstanding() const { return outstanding_; }
  int held() const { return held_; }
  const BrdfBlock& block() const { return block_; }

 private:
  // A result as the ring and the stage hold it.
  struct Word {
    uint32_t spec = 0;
    bool range_err = false;
  };

  void clocked();
  void accept_gate();
  void show();
  void clear();
  void publish();

  BrdfBlock block_;
  sc_core::sc_signal<bool> accept_{"accept"};  // the block's in_valid
  sc_core::sc_signal<bool> out_valid_{"blk_out_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> out_spec_{"blk_spec"};
  sc_core::sc_signal<bool> out_range_err_{"blk_range_err"};
  // The registers as the combinational methods see them.
  sc_core::sc_signal<bool> ready_sig_{"ready"};
  sc_core::sc_signal<bool> holding_sig_{"holding"};  // the ring is not empty
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> oldest_spec_{"oldest_spec"};
  sc_core::sc_signal<bool> oldest_range_err_{"oldest_range_err"};
  sc_core::sc_signal<bool> stage_valid_sig_{"stage_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> stage_spec_{"stage_spec"};
  sc_core::sc_signal<bool> stage_range_err_{"stage_range_err"};

  bool out_reg_;
  int ring_size_;
  int depth_;
  // The registers.
  bool ready_ = false;
  int outstanding_ = 0;
  int held_ = 0;    // results in the ring
  int oldest_ = 0;  // the ring's oldest result, when held_ > 0
  std::array<Word, fmt::kLatencyMax + 1> ring_{};
  bool stage_valid_ = false;  // out_reg: the stage holds a result
  Word stage_{};
};

}  // namespace brdf::sc
