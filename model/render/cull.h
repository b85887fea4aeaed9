// Which fragments need the block: the work of a scene is derived from it, so
// that the cycle-accurate engines simulate only what can change the image.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "brdf/format.h"
#include "config.h"
#include "engines.h"
#include "scene.h"
#include "trace.h"

namespace brdf::render {

// The largest cos code c0 in [0, fmt::kCosOne] for which the golden datapath
// gives spec == 0 with this PROM word. spec is monotonic in cos (proven at
// every code by the exhaustive tests), so every code <= c0 gives 0: a
// fragment there needs no simulation. Found by bisection on fixed::spec.
int32_t zero_threshold(uint32_t a_word, int a_frac);
// The same for any datapath spec(cos_bits) of one n that is monotonic in
// cos, with spec(0) == 0 < spec(kCosOne): the squarings, the pow units.
int32_t zero_threshold(const std::function<uint32_t(uint32_t cos_bits)>& spec);

// A material's c0 under config: zero_threshold of the configuration's golden
// function for n, plus offset (test only), at most kCosOne; kNoThreshold
// when spec is not proven monotonic in cos for it (then no lit fragment is
// culled).
inline constexpr int32_t kNoThreshold = -(int32_t{1} << fmt::kCosBits);
int32_t material_threshold(const BlockConfig& config, int n, int offset);
// material_threshold of each of the scene's materials, in their order.
std::vector<int32_t> material_thresholds(const BlockConfig& config, const Scene& scene, int offset);

// Which fragments go to the engine, and why the others do not.
struct Selection {
  std::vector<Sample> samples;        // in fragment order
  std::vector<uint32_t> fragment_of;  // sample index -> fragment index, ascending
  int64_t below_threshold = 0;        // lit, but the engine is known to give 0
  // Of a material without a specular term: never sent, culling or not
  // (with culling the lit ones; without, all).
  int64_t no_specular = 0;
};

// With cull, a bit-exact engine sees only the lit fragments whose cos code is
// above their material's c0 (thresholds, one per material), the exact engine
// only the lit ones with cos > 0; without it every fragment goes to the
// engine, and shading ignores the results of those that are not lit. A
// material without a specular term never reaches the engine.
Selection select_fragments(const Scene& scene, const Casting& casting, bool exact, bool cull,
                           const std::vector<int32_t>& thresholds);

}  // namespace brdf::render
