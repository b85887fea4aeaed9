#include "engines.h"

#include <chrono>
#include <cmath>

#include "brdf/fixed.h"

namespace brdf::render {

uint32_t quantize_cos(double cos) {
  const auto code = static_cast<int32_t>(std::lround(cos * fmt::kCosOne));
  return static_cast<uint32_t>(code) & ((1u << fmt::kCosBits) - 1);
}

int32_t cos_code(uint32_t cos_bits) { return fixed::decode_cos(cos_bits); }

EngineRun run_golden(const std::vector<Sample>& samples, const LoadedProm& image) {
  const auto t0 = std::chrono::steady_clock::now();
  EngineRun r;
  r.spec.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i)
    r.spec[i] = fixed::spec(image.words[samples[i].n], samples[i].cos_bits, image.format.frac_bits);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

EngineRun run_golden(const std::vector<Sample>& samples, const BlockConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  EngineRun r;
  r.spec.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i)
    r.spec[i] = config.golden(samples[i].n, samples[i].cos_bits);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace brdf::render
