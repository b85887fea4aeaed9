#include "brdf/prom.h"

#include <algorithm>
#include <cmath>

#include "brdf/coeff.h"

namespace brdf {

int prom_n_of_address(int address) { return std::clamp(address, fmt::kNMin, fmt::kNMax); }

uint64_t quantize_a(double a, int frac_bits) {
  return static_cast<uint64_t>(std::llround(std::ldexp(a, frac_bits)));
}

std::string check_prom_format(const PromFormat& f) {
  // Products a * (c^2 - c) must fit the 64-bit golden arithmetic and a
  // 32-bit word: 1 + word_bits + kDiffBits <= 63.
  constexpr int kMaxWordBits = 31;
  if (f.word_bits < 1 || f.word_bits > kMaxWordBits)
    return "word_bits: expected 1.." + std::to_string(kMaxWordBits) + ", got " +
           std::to_string(f.word_bits);
  if (f.frac_bits < 0 || f.frac_bits > f.word_bits)
    return "frac_bits: expected 0..word_bits (" + std::to_string(f.word_bits) + "), got " +
           std::to_string(f.frac_bits);
  const uint64_t largest = quantize_a(a_of_n(fmt::kNMax), f.frac_bits);
  if (largest >> f.word_bits != 0)
    return "word_bits: " + std::to_string(f.word_bits) + " bits with " +
           std::to_string(f.frac_bits) + " fraction bits cannot hold a(" +
           std::to_string(fmt::kNMax) + ") = " + std::to_string(a_of_n(fmt::kNMax)) +
           "; expected at least " + std::to_string(f.frac_bits + fmt::kAIntBits) + " bits";
  return {};
}

std::vector<uint32_t> prom_table(const PromFormat& f) {
  std::vector<uint32_t> words(fmt::kPromDepth);
  for (int addr = 0; addr < fmt::kPromDepth; ++addr)
    words[addr] = static_cast<uint32_t>(quantize_a(a_of_n(prom_n_of_address(addr)), f.frac_bits));
  return words;
}

double prom_worst_quantization_error(const PromFormat& f) {
  double worst = 0.0;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
    const double a = a_of_n(n);
    const double q = std::ldexp(static_cast<double>(quantize_a(a, f.frac_bits)), -f.frac_bits);
    worst = std::max(worst, std::fabs(q - a));
  }
  return worst;
}

}  // namespace brdf
