#include "trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "brdf/parallel.h"
#include "bvh.h"

namespace brdf::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 mul(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// The parser refuses zero vectors, so every vector here has a length.
Vec3 normalize(const Vec3& v) {
  const double m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
  const Vec3 s = mul(v, 1.0 / m);
  return mul(s, 1.0 / std::sqrt(dot(s, s)));
}

// The scene with unit plane normals, and the camera's rays.
struct Prepared {
  const Scene& scene;
  std::vector<Object> objects;
  PrimaryRays rays;
};

Prepared prepare(const Scene& s) {
  Prepared p{s, s.objects, PrimaryRays(s)};
  for (Object& o : p.objects)
    if (o.type == Object::Type::kPlane) o.normal = normalize(o.normal);
  return p;
}

// Shadow rays leave a triangle further off than a sphere or plane: Embree
// intersects triangles in float.
constexpr double kAnalyticOffset = 1e-9;
constexpr double kMeshOffset = 1e-5;

// Rows y0 .. y1 - 1 into out (its fragments and counts) and into
// pixel_material, the whole image's, of which they write their rows only.
void cast_rows(const Prepared& p, const Bvh& bvh, bool cos_for_all, int y0, int y1, Casting& out,
               std::vector<int32_t>& pixel_material) {
  const Scene& s = p.scene;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const uint32_t pixel = static_cast<uint32_t>(y) * s.width + x;
      const Vec3 d = p.rays.direction(x, y);
      Bvh::Hit hit;
      if (!bvh.nearest(p.rays.eye(), d, hit)) continue;
      pixel_material[pixel] = hit.material;
      ++out.pixels_hit;
      const Vec3 point = add(p.rays.eye(), mul(d, hit.t));
      // Planes and triangles are two-sided, and a camera inside a sphere
      // sees its inside: the surface is turned towards the viewer.
      const bool flip = dot(hit.geometric, d) > 0.0;
      const Vec3 geometric = flip ? mul(hit.geometric, -1.0) : hit.geometric;
      const Vec3 normal = flip ? mul(hit.shading, -1.0) : hit.shading;
      const Vec3 view = mul(d, -1.0);
      // Shadow rays leave just off the surface, so that it does not shadow itself.
      const double scale =
          std::max({1.0, std::fabs(point[0]), std::fabs(point[1]), std::fabs(point[2])});
      const bool mesh = p.objects[hit.object].type == Object::Type::kMesh;
      const Vec3 origin = add(bvh.shadow_point(hit, point, flip),
                              mul(geometric, (mesh ? kMeshOffset : kAnalyticOffset) * scale));
      const Material& m = s.materials[hit.material];
      for (size_t li = 0; li < s.lights.size(); ++li) {
        const Light& light = s.lights[li];
        Vec3 l;
        double t_max = kInf;
        if (light.type == Light::Type::kDirectional) {
          l = normalize(mul(light.direction, -1.0));
        } else {
          const Vec3 to = sub(light.position, point);
          t_max = std::sqrt(dot(to, to));
          l = t_max > 0.0 ? mul(to, 1.0 / t_max) : normal;
        }
        Fragment f{pixel,
                   static_cast<uint16_t>(li),
                   static_cast<uint16_t>(hit.material),
                   false,
                   false,
                   false,
                   dot(normal, l),
                   0.0};
        f.faces_light = f.n_dot_l > 0.0;
        if (!f.faces_light)
          ++out.back_facing;
        else if (bvh.occluded(origin, l, t_max))
          ++out.shadowed;
        else
          f.lit = true;
        // A material without a specular term needs no cos: the block is
        // never run for it.
        if ((f.lit || cos_for_all) && m.specular_term) {
          f.has_cos = true;
          if (m.model == CosModel::kPhong) {
            f.cos = cos_phong(normal, l, view);
            ++out.cos_phong;
          } else {
            f.cos = cos_blinn(normal, l, view);
            ++out.cos_blinn;
          }
        }
        out.fragments.push_back(f);
      }
    }
  }
}

}  // namespace

PrimaryRays::PrimaryRays(const Scene& s)
    : width_(s.width), height_(s.height), eye_(s.camera.position) {
  forward_ = normalize(sub(s.camera.look_at, s.camera.position));
  right_ = normalize(cross(forward_, s.camera.up));
  up_ = cross(right_, forward_);
  half_h_ = std::tan(s.camera.fov_deg * kPi / 360.0);
  half_w_ = half_h_ * s.width / s.height;
}

Vec3 PrimaryRays::direction(int x, int y) const {
  const double sx = (2.0 * (x + 0.5) / width_ - 1.0) * half_w_;
  const double sy = (1.0 - 2.0 * (y + 0.5) / height_) * half_h_;
  return normalize(add(forward_, add(mul(right_, sx), mul(up_, sy))));
}

Casting cast(const Scene& scene, bool cos_for_all, int threads) {
  const Prepared p = prepare(scene);
  const Bvh bvh(scene, p.objects);
  const size_t pixels = static_cast<size_t>(scene.width) * scene.height;
  Casting out;
  out.pixel_material.assign(pixels, -1);
  // Bands of rows, a few per thread, taken as the threads come free (a
  // mesh's rows cost more than the sky's); each band's fragments apart,
  // joined in row order, so the result does not depend on the thread count.
  const int bands = std::clamp(kBandsPerThread * threads, 1, scene.height);
  std::vector<Casting> parts(bands);
  parallel_for(parts.size(), static_cast<unsigned>(std::max(threads, 1)), [&](size_t i) {
    const int y0 = scene.height * static_cast<int>(i) / bands;
    const int y1 = scene.height * (static_cast<int>(i) + 1) / bands;
    parts[i].fragments.reserve(static_cast<size_t>(y1 - y0) * scene.width * scene.lights.size());
    cast_rows(p, bvh, cos_for_all, y0, y1, parts[i], out.pixel_material);
  });

  size_t fragments = 0;
  for (const Casting& part : parts) fragments += part.fragments.size();
  out.fragments.reserve(fragments);
  for (const Casting& part : parts) {
    out.fragments.insert(out.fragments.end(), part.fragments.begin(), part.fragments.end());
    out.pixels_hit += part.pixels_hit;
    out.back_facing += part.back_facing;
    out.shadowed += part.shadowed;
    out.cos_phong += part.cos_phong;
    out.cos_blinn += part.cos_blinn;
  }
  return out;
}

}  // namespace brdf::render
