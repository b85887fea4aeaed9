#include "cull.h"

#include <algorithm>

#include "brdf/fixed.h"
#include "brdf/format.h"

namespace brdf::render {

int32_t zero_threshold(uint32_t a_word, int a_frac) {
  return zero_threshold([&](uint32_t c) { return fixed::spec(a_word, c, a_frac); });
}

int32_t zero_threshold(const std::function<uint32_t(uint32_t cos_bits)>& spec) {
  // spec(0) == 0 and spec(kCosOne) == kOutOne; keep spec(lo) == 0 < spec(hi).
  int32_t lo = 0, hi = fmt::kCosOne;
  while (hi - lo > 1) {
    const int32_t mid = lo + (hi - lo) / 2;
    (spec(static_cast<uint32_t>(mid)) == 0 ? lo : hi) = mid;
  }
  return lo;
}

int32_t material_threshold(const BlockConfig& config, int n, int offset) {
  if (!config.monotonic) return kNoThreshold;
  const auto nn = static_cast<uint32_t>(n);
  const int32_t c0 = zero_threshold([&](uint32_t c) { return config.golden(nn, c); });
  return std::min(c0 + offset, fmt::kCosOne);
}

std::vector<int32_t> material_thresholds(const BlockConfig& config, const Scene& scene, int offset) {
  std::vector<int32_t> t;
  t.reserve(scene.materials.size());
  for (const Material& m : scene.materials) t.push_back(material_threshold(config, m.n, offset));
  return t;
}

Selection select_fragments(const Scene& scene, const Casting& casting, bool exact, bool cull,
                           const std::vector<int32_t>& thresholds) {
  Selection s;
  const auto& frags = casting.fragments;
  s.samples.reserve(frags.size());
  s.fragment_of.reserve(frags.size());
  for (size_t i = 0; i < frags.size(); ++i) {
    const Fragment& f = frags[i];
    if (!scene.materials[f.material].specular_term) {
      s.no_specular += f.lit || !cull;
      continue;
    }
    const uint32_t bits = f.has_cos ? quantize_cos(f.cos) : 0;
    bool needed = true;
    if (cull) {
      needed = f.lit && (exact ? f.cos > 0.0 : cos_code(bits) > thresholds[f.material]);
      s.below_threshold += f.lit && !needed;
    }
    if (!needed) continue;
    s.samples.push_back(Sample{static_cast<uint32_t>(scene.materials[f.material].n), bits});
    s.fragment_of.push_back(static_cast<uint32_t>(i));
  }
  return s;
}

}  // namespace brdf::render
