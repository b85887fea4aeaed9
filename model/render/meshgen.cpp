#include "meshgen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <utility>

namespace brdf::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
using P3 = std::array<double, 3>;

P3 unit(const P3& v) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / len, v[1] / len, v[2] / len};
}
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Vertices (with their normals) and triangles, then the OBJ text.
struct Builder {
  std::vector<P3> v, n;
  std::vector<std::array<uint32_t, 3>> f;
  std::vector<int> band;  // per face: index into the materials

  std::string obj(const MeshGenOptions& opt, const std::string& what) const {
    std::string out = "# " + what + ", made by brdf-meshgen\n";
    if (!opt.mtllib.empty()) out += "mtllib " + opt.mtllib + "\n";
    char buf[96];
    for (const P3& p : v) {
      std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", p[0], p[1], p[2]);
      out += buf;
    }
    if (opt.normals)
      for (const P3& p : n) {
        std::snprintf(buf, sizeof buf, "vn %.6f %.6f %.6f\n", p[0], p[1], p[2]);
        out += buf;
      }
    int current = -1;
    for (size_t i = 0; i < f.size(); ++i) {
      if (!opt.materials.empty() && band[i] != current) {
        current = band[i];
        out += "usemtl " + opt.materials[current] + "\n";
      }
      const auto& t = f[i];
      if (opt.normals)
        std::snprintf(buf, sizeof buf, "f %u//%u %u//%u %u//%u\n", t[0] + 1, t[0] + 1, t[1] + 1,
                      t[1] + 1, t[2] + 1, t[2] + 1);
      else
        std::snprintf(buf, sizeof buf, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
      out += buf;
    }
    return out;
  }
};

int band_of(double x, size_t bands) {
  // x in [0, 1): which of the equal bands.
  return std::clamp(static_cast<int>(x * static_cast<double>(bands)), 0,
                    static_cast<int>(bands) - 1);
}

}  // namespace

std::string icosphere_obj(int subdivisions, const MeshGenOptions& opt) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  Builder b;
  for (const P3& p : std::vector<P3>{{-1, g, 0},
                                     {1, g, 0},
                                     {-1, -g, 0},
                                     {1, -g, 0},
                                     {0, -1, g},
                                     {0, 1, g},
                                     {0, -1, -g},
                                     {0, 1, -g},
                                     {g, 0, -1},
                                     {g, 0, 1},
                                     {-g, 0, -1},
                                     {-g, 0, 1}})
    b.v.push_back(unit(p));
  b.f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
         {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
         {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t c) {
      const auto key = std::minmax(a, c);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const P3& p = b.v[a];
      const P3& q = b.v[c];
      b.v.push_back(unit({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}));
      const auto i = static_cast<uint32_t>(b.v.size() - 1);
      mid[key] = i;
      return i;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& t : b.f) {
      const uint32_t a = midpoint(t[0], t[1]), c = midpoint(t[1], t[2]), d = midpoint(t[2], t[0]);
      next.push_back({t[0], a, d});
      next.push_back({t[1], c, a});
      next.push_back({t[2], d, c});
      next.push_back({a, c, d});
    }
    b.f = std::move(next);
  }
  b.n = b.v;
  for (const auto& t : b.f) {
    const double y = (b.v[t[0]][1] + b.v[t[1]][1] + b.v[t[2]][1]) / 3.0;
    b.band.push_back(band_of((1.0 - y) / 2.0, std::max<size_t>(opt.materials.size(), 1)));
  }
  return b.obj(opt, "icosphere, " + std::to_string(subdivisions) + " subdivisions");
}

std::string torus_knot_obj(int p, int q, int segments, int sides, const MeshGenOptions& opt) {
  constexpr double kTube = 0.32;
  auto curve = [&](double t) {
    const double r = 2.0 + std::cos(q * t);
    return P3{r * std::cos(p * t) / 3.0, -std::sin(q * t) / 3.0, r * std::sin(p * t) / 3.0};
  };
  Builder b;
  for (int i = 0; i < segments; ++i) {
    const double t = 2.0 * kPi * i / segments, dt = 1e-4;
    const P3 c = curve(t), a = curve(t - dt), e = curve(t + dt);
    const P3 tangent = unit({e[0] - a[0], e[1] - a[1], e[2] - a[2]});
    // Towards the centre of curvature: the frame never twists through zero.
    const P3 normal =
        unit({a[0] + e[0] - 2 * c[0], a[1] + e[1] - 2 * c[1], a[2] + e[2] - 2 * c[2]});
    const P3 binormal = cross(tangent, normal);
    for (int j = 0; j < sides; ++j) {
      const double phi = 2.0 * kPi * j / sides;
      const P3 dir{std::cos(phi) * normal[0] + std::sin(phi) * binormal[0],
                   std::cos(phi) * normal[1] + std::sin(phi) * binormal[1],
                   std::cos(phi) * normal[2] + std::sin(phi) * binormal[2]};
      b.v.push_back({c[0] + kTube * dir[0], c[1] + kTube * dir[1], c[2] + kTube * dir[2]});
      b.n.push_back(dir);
    }
  }
  const size_t bands = std::max<size_t>(opt.materials.size(), 1);
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      const auto at = [&](int si, int sj) {
        return static_cast<uint32_t>((si % segments) * sides + (sj % sides));
      };
      const uint32_t v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
      const int bd = band_of(static_cast<double>(i) / segments, bands);
      b.f.push_back({v00, v01, v11});
      b.f.push_back({v00, v11, v10});
      b.band.push_back(bd);
      b.band.push_back(bd);
    }
  return b.obj(opt, "(" + std::to_string(p) + ", " + std::to_string(q) + ") torus knot, " +
                        std::to_string(segments) + " x " + std::to_string(sides));
}

}  // namespace brdf::render
