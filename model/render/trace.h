// Ray casting in double: one primary ray per pixel, one shadow ray per
// fragment that faces its light, and cos(gamma) by the material's formula.
#pragma once

#include <cstdint>
#include <vector>

#include "scene.h"

namespace brdf::render {

// One (pixel, light) pair of a pixel whose primary ray hits an object.
struct Fragment {
  uint32_t pixel;     // y * width + x
  uint16_t light;     // index into Scene::lights
  uint16_t material;  // index into Scene::materials
  bool lit;           // N.L > 0 and no object between the point and the light
  bool faces_light;   // N.L > 0
  bool has_cos;       // cos was computed (always when lit)
  double n_dot_l;     // of the unit normal (turned towards the eye) and light vector
  double cos;         // cos(gamma) by the material's formula, in [-1, 1]
};

// Ray casting splits the image into this many bands of rows per thread,
// handed out as threads come free: the renderer and the bare Embree loop
// it is measured against (bare_cast.h) alike.
inline constexpr int kBandsPerThread = 16;

struct Casting {
  std::vector<int32_t> pixel_material;  // per pixel: material index, -1 where nothing is hit
  std::vector<Fragment> fragments;      // pixel-major, then light order
  int64_t pixels_hit = 0;
  int64_t back_facing = 0;  // N.L <= 0
  int64_t shadowed = 0;     // N.L > 0 but occluded
  int64_t cos_phong = 0;    // evaluations of each formula
  int64_t cos_blinn = 0;
};

// The camera's rays: one through the centre of each pixel.
class PrimaryRays {
 public:
  explicit PrimaryRays(const Scene& scene);
  const Vec3& eye() const { return eye_; }
  Vec3 direction(int x, int y) const;  // of unit length

 private:
  int width_, height_;
  Vec3 eye_, forward_, right_, up_;
  double half_w_, half_h_;  // tan(fov/2) times the aspect ratio, and tan(fov/2)
};

// cos_for_all: also compute cos for the fragments that are not lit (they go
// through the engine when culling is off); otherwise only for lit ones.
// threads: rows are split among this many threads (1 or more).
Casting cast(const Scene& scene, bool cos_for_all, int threads);

}  // namespace brdf::render
