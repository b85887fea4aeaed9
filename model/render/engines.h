// The engines that evaluate the specular term of the fragments that need it:
// the bit-exact golden datapath, the SystemC model under an sc_clock and the
// Verilated RTL, each fed the same stream of (n, cos code) samples.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "config.h"

namespace brdf::render {

// One input of the block.
struct Sample {
  uint32_t n;         // 1 .. fmt::kNMax
  uint32_t cos_bits;  // the 18 bits of cos_i, SQ1.16 two's complement
};

// cos in [-1, 1] rounded to the nearest SQ1.16 code (ties away from zero),
// as the 18 bits of the block's cos_i.
uint32_t quantize_cos(double cos);
// The signed code of those bits.
int32_t cos_code(uint32_t cos_bits);

struct EngineRun {
  std::vector<uint32_t> spec;  // one result per sample, in order
  uint64_t cycles = 0;         // clock cycles simulated (0 for golden)
  double seconds = 0;
  std::string error;  // the engine misbehaved (no valid output where due): one line
  // run_systemc with a wave: the complete VCD under a temporary name, renamed
  // by the caller once the other outputs are written.
  std::string wave_tmp;
};

EngineRun run_golden(const std::vector<Sample>& samples, const LoadedProm& image);
// The configuration's golden function (the block of its k, or a pow unit).
EngineRun run_golden(const std::vector<Sample>& samples, const BlockConfig& config);

// brdf::sc::BrdfBlock under an sc_clock, one sample per cycle back to back,
// each result taken kLatency cycles later. Elaborates SystemC, so call it at
// most once per process, from sc_main; with no samples it elaborates nothing.
// The block's squarings k are the image's (its manifest), its latency
// fmt::latency(k). wave_vcd: when not empty, a VCD of the block's ports (a name ending in .vcd).
EngineRun run_systemc(const std::vector<Sample>& samples, const LoadedProm& image,
                      const std::string& wave_vcd);

// The Verilated RTL (--cc) of the configuration, driven from a plain loop;
// the same protocol. The block of its k (brdf_rtl_k<K>) reads the image
// config.prom_path at run time, a pow unit (brdf_render_pow_<id>) its two
// tables.
EngineRun run_rtl(const std::vector<Sample>& samples, const BlockConfig& config);

}  // namespace brdf::render
