// The PROM of a(n): one word per address 0 .. 2^kNBits - 1.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brdf/format.h"

namespace brdf {

struct PromFormat {
  int word_bits = fmt::kAWordDefault;  // unsigned word width
  int frac_bits = fmt::kAFracDefault;  // UQ(word_bits - frac_bits).frac_bits
};

// The n a PROM address stands for: address 0 holds a(kNMin), addresses above
// kNMax hold a(kNMax), so that the raw RG1 value addresses the PROM and
// out-of-range n behave as the nearest valid n with no clamp in the datapath.
int prom_n_of_address(int address);

// round(a(n) * 2^frac_bits), round to nearest (ties away from zero).
uint64_t quantize_a(double a, int frac_bits);

// An empty string when the format can hold every a(n) for n in
// [kNMin, kNMax]; otherwise why not (one line, naming the field).
std::string check_prom_format(const PromFormat& f);

// The whole table, kPromDepth words. Precondition: check_prom_format is empty.
std::vector<uint32_t> prom_table(const PromFormat& f = {});

// max over n in [kNMin, kNMax] of |word(n) / 2^frac - a(n)|.
double prom_worst_quantization_error(const PromFormat& f = {});

}  // namespace brdf
