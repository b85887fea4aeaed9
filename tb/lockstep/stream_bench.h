// brdf-lockstep --stream: the Verilated brdf_stream, the SystemC BrdfStream
// and the golden queue model (stream_golden.h) on one clock, under a seeded
// random source and sink, compared on every cycle (docs/stream.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brdf/prom_image.h"

namespace brdf::lockstep {

struct StreamConfig {
  uint64_t seed = 0;
  uint64_t cycles = 0;  // random cycles, then the drain
  bool with_sc = true, with_rtl = true;
  bool out_reg = false;             // the wrapper's OutReg (all three models)
  std::vector<std::string> faults;  // --fault texts, parsed here
  std::string prom_path;            // for the first line
  std::string vectors_out;          // PREFIX of .stim and .out, or none
};

extern const char* kStreamFaultHelp;

// image: checked (squarings, widths); table: the golden reference's PROM
// words, computed. Exit status: 0 all agree, 1 a mismatch (printed), 2 bad
// input (printed).
int run_stream(const StreamConfig& config, const LoadedProm& image,
               const std::vector<uint32_t>& table);

}  // namespace brdf::lockstep
