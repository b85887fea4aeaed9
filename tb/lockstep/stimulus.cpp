#include "stimulus.h"

#include <algorithm>
#include <initializer_list>

#include "brdf/seg_unit.h"

namespace brdf::lockstep {

std::vector<int32_t> directed_cos_codes(uint32_t a_word, int a_frac) {
  const int32_t one = fmt::kCosOne;
  const int32_t most_negative = -(1 << (fmt::kCosBits - 1));
  const int32_t largest = (1 << (fmt::kCosBits - 1)) - 1;
  std::vector<int32_t> codes = {0, 1, one / 2, one - 1, one, one + 1, largest, most_negative, -1};
  const uint64_t a_one = uint64_t{1} << a_frac;
  if (a_word > a_one) {
    // 1 - 1/a in cos LSBs, rounded down: 2^16 - ceil(2^(16 + AF) / word).
    const uint64_t num = uint64_t{1} << (fmt::kCosFrac + a_frac);
    const int32_t z = one - static_cast<int32_t>((num + a_word - 1) / a_word);
    for (int32_t d : {-1, 0, 1}) codes.push_back(z + d);
    // The clamp's edge in bits: the first c > 0 whose sum is not negative.
    for (uint32_t c = 1; c <= static_cast<uint32_t>(one); ++c) {
      const int64_t sum =
          fixed::add2(fixed::mul2(a_word, fixed::add1(fixed::mul1(c), c)), c, a_frac);
      if (sum >= 0) {
        codes.push_back(static_cast<int32_t>(c) - 1);
        codes.push_back(static_cast<int32_t>(c));
        break;
      }
    }
  }
  return codes;
}

std::vector<Inputs> seg_boundary_vectors() {
  std::vector<Inputs> list;
  for (uint32_t n : {1u, 2u, 63u, 64u, 65u, 500u, 1000u})
    for (int i = 1; i <= seg::kSegments; ++i) {
      // The least s = 1 - c with n s at the boundary: x = U_i 2^16.
      const uint32_t x = seg::kBoundaries[static_cast<size_t>(i)] << seg::kBoundaryShift;
      const uint32_t s = (x + n - 1) / n;
      if (s > static_cast<uint32_t>(fmt::kCosOne)) break;
      const int32_t c = fmt::kCosOne - static_cast<int32_t>(s);
      for (int32_t d : {-1, 0, 1}) list.push_back(Inputs{true, true, n, cos_bits(c + d)});
    }
  return list;
}

namespace {

std::vector<Inputs> hard_cases(const std::vector<uint32_t>& prom_words, int a_frac,
                               std::initializer_list<uint32_t> ns) {
  std::vector<Inputs> list;
  for (uint32_t n : ns)
    for (int32_t code : directed_cos_codes(prom_words[n], a_frac))
      list.push_back(Inputs{true, true, n, cos_bits(code)});
  return list;
}

// Bubbles: in_valid low on two of every five cycles, inputs still changing.
Inputs with_bubbles(Inputs v, size_t i) {
  v.valid = i % 5 != 1 && i % 5 != 3;
  return v;
}

}  // namespace

std::vector<Inputs> wave_vectors(const std::vector<uint32_t>& prom_words, int a_frac) {
  const std::vector<Inputs> list = hard_cases(prom_words, a_frac, {1u, 2u, 1000u, 1001u});
  std::vector<Inputs> out = list;
  for (size_t i = 0; i < list.size(); ++i) {
    // Resets as in directed_vectors(), inputs busy while reset is low.
    if (i == 9 || i == 18) {
      for (int k = 0; k < (i == 9 ? 1 : 3); ++k) {
        Inputs r = list[list.size() - 1 - i - static_cast<size_t>(k)];
        r.rst_n = false;
        out.push_back(r);
      }
    }
    out.push_back(with_bubbles(list[i], i));
  }
  return out;
}

std::vector<Inputs> directed_vectors(const std::vector<uint32_t>& prom_words, int a_frac) {
  const std::vector<Inputs> list =
      hard_cases(prom_words, a_frac, {1u, 2u, 3u, 500u, 1000u, 0u, 1001u, 1023u});
  std::vector<Inputs> out = list;
  for (size_t i = 0; i < list.size(); ++i) out.push_back(with_bubbles(list[i], i));
  // Resets in the middle of a full pipeline: 1 cycle after 9 vectors, 3
  // cycles (fewer than kLatency, so partly refilled stages are seen) after
  // 9 more; the inputs keep changing while reset is low.
  for (size_t i = 0; i < list.size(); ++i) {
    if (i == 9 || i == 18) {
      const int cycles = i == 9 ? 1 : 3;
      for (int k = 0; k < cycles; ++k) {
        Inputs r = list[list.size() - 1 - i - k];
        r.rst_n = false;
        out.push_back(r);
      }
    }
    out.push_back(list[i]);
  }
  return out;
}

Inputs RandomStimulus::next() {
  const uint64_t r = rng_();
  Inputs v;
  v.valid = (r & 7) != 0;
  v.n = static_cast<uint32_t>(r >> 3) & (fmt::kPromDepth - 1);
  const uint32_t bits = static_cast<uint32_t>(r >> 16) & ((1u << fmt::kCosBits) - 1);
  switch ((r >> 13) & 3) {
    case 0:
      v.cos = bits;
      break;
    case 1:
      v.cos = cos_bits(fmt::kCosOne - static_cast<int32_t>(bits & 1023));
      break;
    default:
      v.cos = bits % (fmt::kCosOne + 1);
      break;
  }
  if (reset_left_ == 0 && ((r >> 40) & reset_mask_) == 0)
    reset_left_ = 1 + static_cast<int>((r >> 57) & 3);
  v.rst_n = reset_left_ == 0;
  if (reset_left_ > 0) --reset_left_;
  return v;
}

}  // namespace brdf::lockstep
