// The golden reference behind a small interface, as in ibex's co-simulation:
// step() takes the inputs one rising edge samples and returns the outputs the
// block must show after that edge. A delay line of fmt::kLatency entries of
// brdf::fixed::spec stands for the pipeline: entry i is what stage i + 1
// holds, so latency needs no hand-counted offsets in the checker.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"

namespace brdf::lockstep {

struct Inputs {
  bool rst_n = false;
  bool valid = false;
  uint32_t n = 0;    // kNBits bits
  uint32_t cos = 0;  // kCosBits bits, SQ1.16
};

struct Outputs {
  bool valid = false;
  uint32_t spec = 0;
  bool range_err = false;
  bool operator==(const Outputs& o) const {
    return valid == o.valid && spec == o.spec && range_err == o.range_err;
  }
  bool operator!=(const Outputs& o) const { return !(*this == o); }
};

// One stage of the delay line: the outputs a sample will produce, and where
// it came from (for the report of a mismatch).
struct Prediction {
  Outputs out;
  Inputs source;
  int64_t source_cycle = -1;  // the edge that sampled it; -1: none since start
  bool from_reset = true;     // cleared by a reset at source_cycle, no sample
};

class GoldenModel {
 public:
  // table: kPromDepth words computed from a(n) (brdf::prom_table), not read
  // from the image under test.
  GoldenModel(std::vector<uint32_t> table, int a_frac)
      : table_(std::move(table)), a_frac_(a_frac) {}

  // in: what the rising edge of `cycle` sampled. Reset clears every stage to
  // zero outputs at once (asynchronous, all registers reset to 0).
  const Prediction& step(const Inputs& in, int64_t cycle) {
    if (!in.rst_n) {
      Prediction cleared;
      cleared.source = in;
      cleared.source_cycle = cycle;
      line_.fill(cleared);
      return line_[head_];
    }
    head_ = head_ + 1 == fmt::kLatency ? 0 : head_ + 1;
    Prediction& p = line_[head_];
    p.out.valid = in.valid;
    p.out.spec = fixed::spec(table_[in.n & (fmt::kPromDepth - 1)], in.cos, a_frac_);
    p.out.range_err = fixed::range_error(in.n);
    p.source = in;
    p.source_cycle = cycle;
    p.from_reset = false;
    // The oldest entry: the sample of kLatency - 1 edges ago.
    return line_[head_ + 1 == fmt::kLatency ? 0 : head_ + 1];
  }

 private:
  std::vector<uint32_t> table_;
  int a_frac_;
  std::array<Prediction, fmt::kLatency> line_{};
  int head_ = 0;
};

}  // namespace brdf::lockstep
