// The segmented quadratic (rtl/brdf_seg.v, docs/seg.md) as one SystemC
// module with brdf_block's ports: its parts (seg_parts.h; RG1 and RG2 of
// parts.h) evaluated in pipeline order by one SC_METHOD on the rising clock
// edge and the falling edge of rst_n (asynchronous reset), latency 4.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/seg_image.h"
#include "brdf_sc/block_ports.h"
#include "brdf_sc/parts.h"
#include "brdf_sc/seg_parts.h"

namespace brdf::sc {

// Every register of brdf_seg at one moment, under its RTL name.
struct SegStageValues {
  uint32_t n_q;
  bool range_err_q1;
  uint32_t s_q;
  bool valid_q1;
  uint64_t data_q;  // prom.data_q, the word read
  uint32_t v_q2;
  bool zero_q2, one_q2, valid_q2, range_err_q2;
  uint32_t qm_q3, v_q3, c0_q3;
  bool zero_q3, one_q3, valid_q3, range_err_q3;
  uint32_t spec_q;
  bool valid_q4, range_err_q4;
};

class BrdfSeg : public sc_core::sc_module, public BlockPorts {
 public:
  SC_HAS_PROCESS(BrdfSeg);
  static constexpr int kLatency = segf::kLatency;
  // words: the PROM image as load_checked_seg_table returns it (its error
  // empty). Throws std::invalid_argument with its one-line reason when the
  // image is bad.
  BrdfSeg(const sc_core::sc_module_name& name, const seg::LoadedSegTable& image);
  // Reads the image in dir (rom/seg) through load_checked_seg_table.
  BrdfSeg(const sc_core::sc_module_name& name, const std::string& dir);
  ~BrdfSeg() override;

  SegStageValues stages() const;
  int latency() const { return kLatency; }

  // One sample through the datapath without the kernel or the registers:
  // the parts' eval()s that step() calls, chained in pipeline order; const
  // and thread-safe (the exhaustive check).
  struct Result {
    uint32_t spec;
    bool range_err;
  };
  Result evaluate(uint32_t n_code, uint32_t cos_bits) const;

  // Adds the unit to a waveform under `scope`: its ports, registers and
  // the wires of its parts under the RTL's names and widths
  // (rtl/brdf_seg.v), as BrdfBlock::trace does. Call before sc_start.
  void trace(sc_core::sc_trace_file* tf, const std::string& scope = "brdf_seg");
  using sc_core::sc_module::trace;

 private:
  struct Traced;

  void step();
  void tick_all();
  void reset();
  void write_outputs();
  void update_traced();

  SegRg rg_;
  SegProm prom_;
  SegMul1 mul1_;
  SegMul2 mul2_;
  Delay<bool, kLatency> valid_;      // valid_q1 .. valid_q4
  Delay<bool, kLatency - 1> range_;  // range_err_q2 .. q4
  Delay<SegV, 2> v_;                 // v_q2, v_q3
  Delay<bool, 2> zero_, one_;        // zero_q2, zero_q3; one_q2, one_q3
  Delay<SegC, 1> c0_;                // c0_q3
  std::unique_ptr<Traced> traced_;   // null: not traced
};

}  // namespace brdf::sc
