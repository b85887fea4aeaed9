// Cycle-by-cycle comparison of two waveforms (brdf-vcddiff): signals matched
// by hierarchical name, below an optional scope prefix in each file, sampled
// once a cycle and compared as bit vectors of their declared width.
//
// A cycle is the k-th rising edge of a clock (k = 0, 1, ...), sampled after
// every change at that edge's time; or, with a period P, the time k * P.
// Changes between two samples (glitches, the falling edge) are not compared.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vcd.h"

namespace brdf::wave {

struct CompareOptions {
  std::string scope_a, scope_b;  // compare only names below these ("" = all)
  bool ignore_missing = false;   // signals in one file only are not a difference
  std::string clock;             // its name below the scope; "" = a clk or clk_i
  // "" = by the clock; else a time with a unit ("10ns") or a number of
  // file A's time units.
  std::string period;
};

struct Difference {
  std::string name;  // below the scopes
  uint64_t cycle = 0;
  uint64_t time_a = 0, time_b = 0;  // in each file's units
  std::string expected, got;        // as printed
  uint64_t cycles_differ = 0;
  std::string note;  // instead of values: a width or presence difference
};

struct CompareResult {
  // Not comparable (no clock, bad period, ...): the message and which file
  // it concerns (0 none, 1 A, 2 B). Exit 2.
  std::string error;
  int error_file = 0;

  std::string sampling;  // "at the rising edges of clk_i" or "every 10ns"
  uint64_t cycles_a = 0, cycles_b = 0, cycles = 0;
  size_t compared = 0;  // names in both
  std::vector<std::string> only_a, only_b;
  std::vector<Difference> differences;  // by first cycle, then name
  bool same() const { return error.empty() && differences.empty() && cycles_a == cycles_b; }
};

CompareResult compare(const Waveform& a, const Waveform& b, const CompareOptions& options);

// How a value is printed: 1 bit as 0/1/x/z, fully known vectors up to 64
// bits in hex ("0x0a3f1"), others as "b" and all their bits; "none" before
// the first change.
std::string display_value(const std::string* value, int width);

// A time of `w` with its unit ("370 ns"), or the bare number without a
// $timescale.
std::string format_time(uint64_t t, const Waveform& w);

}  // namespace brdf::wave
