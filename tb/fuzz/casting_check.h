// What the fuzz targets of the renderer (fuzz_scene, fuzz_mesh) require of
// any ray casting: every fragment names a pixel, light and material that
// exist, cos is computed exactly where it is due and lies in [-1, 1].
#pragma once

#include <cmath>
#include <string>

#include "scene.h"
#include "trace.h"

// "" when the casting holds; otherwise what is wrong. all: cos was asked for
// every fragment (no culling), not only the lit ones.
inline std::string casting_fault(const brdf::render::Scene& s, const brdf::render::Casting& c,
                                 bool all) {
  const size_t pixels = static_cast<size_t>(s.width) * s.height;
  if (c.pixel_material.size() != pixels) return "pixel_material size";
  for (int32_t m : c.pixel_material)
    if (m < -1 || m >= static_cast<int32_t>(s.materials.size())) return "pixel material index";
  for (const brdf::render::Fragment& f : c.fragments) {
    if (f.pixel >= pixels || f.light >= s.lights.size() || f.material >= s.materials.size())
      return "fragment index";
    if (c.pixel_material[f.pixel] != f.material) return "fragment material";
    if (f.lit && !f.faces_light) return "lit fragment not facing its light";
    if (f.has_cos != (s.materials[f.material].specular_term && (f.lit || all)))
      return "cos computed where it is not due, or missing where it is";
    if (f.has_cos && !(std::isfinite(f.cos) && f.cos >= -1.0 && f.cos <= 1.0))
      return "cos outside [-1, 1]: " + std::to_string(f.cos);
    if (f.faces_light && !(std::isfinite(f.n_dot_l) && f.n_dot_l > 0.0))
      return "n_dot_l of a fragment facing its light: " + std::to_string(f.n_dot_l);
  }
  return "";
}
