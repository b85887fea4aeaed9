// The stimulus sets of the lockstep bench: one input vector per clock cycle.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "golden_model.h"

namespace brdf::lockstep {

// Hard cases: for each n of {1, 2, 3, 500, 1000, 0, 1001, 1023}, cos at 0,
// 1 LSB, 1/2, around the zero crossing 1 - 1/a of that n's PROM word and
// around the code where the clamp lets go, 1.0 - 1 LSB, 1.0, above 1.0, the
// largest and most negative codes, -1 LSB. The list runs three times: back to
// back, with bubbles (in_valid low, data still moving), and with resets of 1
// and 3 cycles in the middle of the stream.
std::vector<Inputs> directed_vectors(const std::vector<uint32_t>& prom_words, int a_frac);

// The short set of the waveform regression (tb/wave/golden/): n = 1, 2, 1000
// and the out-of-range 1001, each with directed_cos_codes(), once back to
// back and once with bubbles, a 1-cycle and a 3-cycle reset.
std::vector<Inputs> wave_vectors(const std::vector<uint32_t>& prom_words, int a_frac);

// The segmented quadratic's edges (brdf-lockstep --seg, after the directed
// set): for n = 1, 2, 63, 64, 65, 500 and 1000, the cos code where u =
// n (1 - cos) first reaches each boundary U_1 .. U_8 (docs/seg.md), and the
// codes either side, back to back.
std::vector<Inputs> seg_boundary_vectors();

// cos codes (signed, SQ1.16) of the directed set for one n.
std::vector<int32_t> directed_cos_codes(uint32_t a_word, int a_frac);

// The 18 input bits of a signed cos code.
constexpr uint32_t cos_bits(int32_t code) {
  return static_cast<uint32_t>(code) & ((1u << fmt::kCosBits) - 1);
}

// Seeded random vectors: 1 in 8 cycles a bubble; n uniform over all 2^kNBits
// codes (out of range ones included); cos a quarter over all 18-bit codes, a
// quarter within 1023 LSB below 1.0 (the narrow highlights of large n), half
// uniform in [0, 1.0]; on average every 2^reset_period_log2 cycles a reset
// of 1 to 4 cycles.
class RandomStimulus {
 public:
  static constexpr int kRarePeriodLog2 = 17;  // the random set
  static constexpr int kOftenPeriodLog2 = 4;  // the resets set
  RandomStimulus(uint64_t seed, int reset_period_log2)
      : rng_(seed), reset_mask_((uint64_t{1} << reset_period_log2) - 1) {}
  Inputs next();

 private:
  std::mt19937_64 rng_;  // fixed by the standard: the same seed, the same run
  uint64_t reset_mask_;
  int reset_left_ = 0;
};

// The whole stream: the directed vectors, then random_cycles random ones.
class Stimulus {
 public:
  Stimulus(std::vector<Inputs> directed, uint64_t random_cycles, RandomStimulus random)
      : directed_(std::move(directed)), random_cycles_(random_cycles), random_(random) {}
  uint64_t length() const { return directed_.size() + random_cycles_; }
  // Vector i, for i = 0, 1, 2, ... in order; past length(): idle.
  Inputs next() {
    const uint64_t i = index_++;
    if (i < directed_.size()) return directed_[i];
    if (i < length()) return random_.next();
    return Inputs{true, false, 0, 0};
  }

 private:
  std::vector<Inputs> directed_;
  uint64_t random_cycles_;
  RandomStimulus random_;
  uint64_t index_ = 0;
};

}  // namespace brdf::lockstep
