// The block as one SystemC module with the ports of rtl/brdf_block.v. Its
// parts (parts.h) are evaluated in pipeline order by one SC_METHOD on the
// rising clock edge and the falling edge of rst_n (asynchronous reset).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf_sc/block_ports.h"
#include "brdf_sc/parts.h"

namespace brdf::sc {

// The register outputs of every stage at one moment, and the two adders'
// combinational values they drive: what a waveform of the model would show.
// Entries past the block's latency (or squarings) are 0.
struct StageValues {
  bool valid[fmt::kLatencyMax];  // valid copy after stage 1 .. latency
  uint32_t rg1;
  bool range[fmt::kLatencyMax];        // range flag after stage 1 .. latency
  uint32_t rg2[3];                     // RG2 and its copies after stages 2 and 3
  uint32_t prom_a;                     // the PROM word: a, and j above it
  uint32_t j[fmt::kMaxSquarings + 1];  // j after stages 3 .. 3 + squarings
  uint32_t sq[fmt::kMaxSquarings];     // the squaring stages' registers
  uint64_t mul1;
  int64_t add1;
  int64_t mul2;
  int64_t add2;
  uint32_t spec;
};

class BrdfBlock : public sc_core::sc_module, public BlockPorts {
 public:
  SC_HAS_PROCESS(BrdfBlock);
  // image: as load_checked_prom returns it; its squarings k (0 .. 3, from
  // the manifest) sets the squaring stages the block is built with, as the
  // RTL's Squarings parameter, and the latency fmt::latency(k). Throws
  // std::invalid_argument with its one-line reason when the image is bad.
  BrdfBlock(const sc_core::sc_module_name& name, const LoadedProm& image);
  // Reads the image through load_checked_prom(hex_path, manifest_path).
  BrdfBlock(const sc_core::sc_module_name& name, const std::string& hex_path,
            const std::string& manifest_path = "");

  StageValues stages() const;
  int squarings() const { return squarings_; }

  // One sample through the datapath without the kernel or the registers:
  // the parts' eval()s that step() calls, chained in pipeline order. What
  // the block puts out latency() edges after (n, cos) were on its inputs;
  // const and thread-safe, for the exhaustive check (sc_exhaustive).
  struct Result {
    uint32_t spec;
    bool range_err;
  };
  Result evaluate(uint32_t n_code, uint32_t cos_bits) const;
  int latency() const { return fmt::latency(squarings_); }

  // Adds the block to a waveform: its ports and stage values under `scope`,
  // with the names and widths of the RTL (brdf_block.v and its parts), so
  // that both models' waveforms show the same signals in the same place
  // (docs/waveforms.md). Call during elaboration, before sc_start; from then
  // on every clock edge and reset also updates the traced copies. Untraced,
  // the model does no extra work.
  void trace(sc_core::sc_trace_file* tf, const std::string& scope = "brdf_block");
  using sc_core::sc_module::trace;  // sc_object's one-argument form stays visible

 private:
  // The RTL's named wires and registers (and the combinational values of its
  // parts) as plain variables that sc_trace reads at the end of each time step.
  struct Traced {
    uint32_t n_q = 0, c_q = 0, a_q = 0, data_d = 0, c_q2 = 0, c_q3 = 0, spec_d = 0, spec_q = 0;
    uint64_t sq_d = 0, sq_q = 0;
    int64_t diff = 0, prod_d = 0, prod_q = 0, sum = 0;
    bool valid[fmt::kLatencyMax] = {};
    bool range_err[fmt::kLatencyMax] = {};
    uint32_t a_field = 0;
    uint32_t j[fmt::kMaxSquarings + 1] = {};
    uint32_t sq_y_in[fmt::kMaxSquarings] = {}, sq_y_d[fmt::kMaxSquarings] = {};
    uint32_t sq_y_q[fmt::kMaxSquarings] = {};
    uint64_t sq_square[fmt::kMaxSquarings] = {}, sq_half[fmt::kMaxSquarings] = {};
    uint32_t sq_rnd[fmt::kMaxSquarings] = {};
  };

  void step();
  void reset();
  void write_outputs();
  void update_traced();

  Rg1 rg1_;
  Rg2 rg2_;
  Prom prom_;
  Mul1 mul1_;
  Add1 add1_;
  Mul2 mul2_;
  Add2 add2_;
  Clamp clamp_;
  Spec output_spec() const;

  int squarings_;
  Delay<bool, fmt::kLatencyMax> valid_;      // the first latency() are the block's
  Delay<bool, fmt::kLatencyMax - 1> range_;  // RG1's flag after stages 2 .. latency()
  Delay<C, 2> rg2_copy_;                     // RG2 after stages 2 and 3
  Delay<JField, fmt::kMaxSquarings + 1> j_;  // j after stages 3 .. 3 + squarings
  std::vector<std::unique_ptr<Squarer>> sq_;  // sq1 .. sq<squarings>
  std::unique_ptr<Traced> traced_;             // null: not traced
};

}  // namespace brdf::sc
