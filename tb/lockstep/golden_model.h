// The golden reference behind a small interface, as in ibex's co-simulation:
// step() takes the inputs one rising edge samples and returns the outputs the
// block must show after that edge. A delay line of fmt::latency(k) entries of
// brdf::fixed::spec_squarings stands for the pipeline: entry i is what stage
// i + 1 holds, so latency needs no hand-counted offsets in the checker.
// For the segmented quadratic (--seg) the line holds seg::seg_unit's
// results instead, seg::kLatency entries.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/seg_unit.h"
#include "brdf/squarings.h"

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
  // table: kPromDepth words computed from a(n) (brdf::prom_table, or
  // prom_table_squarings for a block with squarings), not read from the
  // image under test; a_word_bits: the width of its a field.
  // pipeline: the block's Pipeline, which sets the latency alone (the same
  // results).
  GoldenModel(std::vector<uint32_t> table, int a_frac, int squarings = 0,
              int a_word_bits = fmt::kAWordDefault, int pipeline = 0)
      : table_(std::move(table)),
        a_frac_(a_frac),
        a_word_bits_(a_word_bits),
        squarings_(squarings),
        latency_(fmt::latency(squarings, pipeline)) {}
  // The segmented quadratic: seg_table the PROM words computed by
  // seg::seg_table(), not read from the image under test.
  explicit GoldenModel(std::vector<uint64_t> seg_table)
      : a_frac_(0),
        a_word_bits_(0),
        squarings_(0),
        latency_(seg::kLatency),
        seg_table_(std::move(seg_table)) {}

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
    head_ = head_ + 1 == latency_ ? 0 : head_ + 1;
    Prediction& p = line_[head_];
    p.out.valid = in.valid;
    if (seg_table_.empty()) {
      p.out.spec = fixed::spec_squarings(squarings_, table_[in.n & (fmt::kPromDepth - 1)], in.cos,
                                         a_word_bits_, a_frac_);
      p.out.range_err = fixed::range_error(in.n);
    } else {
      const seg::SegResult r = seg::seg_unit(seg_table_, in.n, in.cos);
      p.out.spec = r.spec;
      p.out.range_err = r.range_err;
    }
    p.source = in;
    p.source_cycle = cycle;
    p.from_reset = false;
    // The oldest entry: the sample of latency - 1 edges ago.
    return line_[head_ + 1 == latency_ ? 0 : head_ + 1];
  }

  int latency() const { return latency_; }

 private:
  std::vector<uint32_t> table_;
  int a_frac_, a_word_bits_, squarings_, latency_;
  std::vector<uint64_t> seg_table_;  // the segmented quadratic's; empty: the block's
  std::array<Prediction, fmt::kLatencyMax> line_{};
  int head_ = 0;
};

}  // namespace brdf::lockstep
