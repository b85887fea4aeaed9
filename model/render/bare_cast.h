// The benchmark's yardstick for ray casting (scripts/render --bench): the
// same primary and shadow rays as cast() over the scene's meshes through a
// bare Embree loop, with nothing of the renderer around it.
#pragma once

#include <cstdint>

#include "scene.h"

namespace brdf::render {

struct BareCast {
  double build_seconds = 0.0;  // the Embree scene
  double ray_seconds = 0.0;    // primary and shadow rays
  int64_t primary = 0, shadow = 0, hits = 0, occluded = 0;
};

// Casts with `threads` threads over bands of rows, as cast() does. The scene
// must hold only meshes (throws std::invalid_argument otherwise).
BareCast bare_cast(const Scene& scene, int threads);

}  // namespace brdf::render
