#include "bare_cast.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "brdf/parallel.h"
#include "brdf/stopwatch.h"
#include "bvh.h"
#include "trace.h"

namespace brdf::render {
namespace {

using Clock = std::chrono::steady_clock;
RTCRay ray(const float o[3], const float d[3], float tfar) {
  RTCRay r{};
  r.org_x = o[0], r.org_y = o[1], r.org_z = o[2];
  r.dir_x = d[0], r.dir_y = d[1], r.dir_z = d[2];
  r.tnear = 0.0f;
  r.tfar = tfar;
  r.mask = 0xffffffffu;
  return r;
}

// Shadow rays of one hit: off the surface as cast() leaves a triangle.
void shadow_rays(RTCScene scene, const Scene& s, const RTCRayHit& rh, BareCast& out) {
  const float inf = std::numeric_limits<float>::infinity();
  float n[3] = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
  const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const float facing = n[0] * rh.ray.dir_x + n[1] * rh.ray.dir_y + n[2] * rh.ray.dir_z;
  float p[3] = {rh.ray.org_x + rh.ray.dir_x * rh.ray.tfar,
                rh.ray.org_y + rh.ray.dir_y * rh.ray.tfar,
                rh.ray.org_z + rh.ray.dir_z * rh.ray.tfar};
  const float scale = std::max({1.0f, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
  for (int k = 0; k < 3; ++k) {
    n[k] = (facing > 0.0f ? -n[k] : n[k]) / len;
    p[k] += n[k] * 1e-5f * scale;
  }
  for (const Light& l : s.lights) {
    float d[3], tfar = inf;
    if (l.type == Light::Type::kDirectional) {
      for (int k = 0; k < 3; ++k) d[k] = static_cast<float>(-l.direction[k]);
    } else {
      for (int k = 0; k < 3; ++k) d[k] = static_cast<float>(l.position[k]) - p[k];
      tfar = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    const float dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (float& x : d) x /= dl;
    if (n[0] * d[0] + n[1] * d[1] + n[2] * d[2] <= 0.0f) continue;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r = ray(p, d, tfar);
    rtcOccluded1(scene, &ctx, &r);
    ++out.shadow;
    out.occluded += r.tfar < 0.0f;
  }
}

void cast_band(RTCScene scene, const Scene& s, const PrimaryRays& rays, int y0, int y1,
               BareCast& out) {
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < s.width; ++x) {
      const Vec3 dd = rays.direction(x, y);
      const float o[3] = {static_cast<float>(rays.eye()[0]), static_cast<float>(rays.eye()[1]),
                          static_cast<float>(rays.eye()[2])};
      const float d[3] = {static_cast<float>(dd[0]), static_cast<float>(dd[1]),
                          static_cast<float>(dd[2])};
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      RTCRayHit rh;
      rh.ray = ray(o, d, std::numeric_limits<float>::infinity());
      rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &ctx, &rh);
      ++out.primary;
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      ++out.hits;
      shadow_rays(scene, s, rh, out);
    }
}

}  // namespace

BareCast bare_cast(const Scene& s, int threads) {
  for (const Object& o : s.objects)
    if (o.type != Object::Type::kMesh)
      throw std::invalid_argument("the bare Embree loop takes scenes of meshes only");
  BareCast out;
  auto t0 = Clock::now();
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);  // as the renderer builds it
  for (const Mesh& m : s.meshes) {
    RTCGeometry g = triangle_geometry(device, m);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene);
  out.build_seconds = brdf::seconds_since(t0);

  t0 = Clock::now();
  const PrimaryRays rays(s);
  const int bands = std::clamp(kBandsPerThread * threads, 1, s.height);
  std::vector<BareCast> parts(bands);
  parallel_for(parts.size(), static_cast<unsigned>(std::max(threads, 1)), [&](size_t i) {
    cast_band(scene, s, rays, s.height * static_cast<int>(i) / bands,
              s.height * (static_cast<int>(i) + 1) / bands, parts[i]);
  });
  out.ray_seconds = brdf::seconds_since(t0);
  for (const BareCast& p : parts) {
    out.primary += p.primary;
    out.shadow += p.shadow;
    out.hits += p.hits;
    out.occluded += p.occluded;
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return out;
}

}  // namespace brdf::render
