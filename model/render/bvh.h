// One Embree scene for every object (docs/render.md, "Ray casting"): each
// mesh a triangle geometry, the spheres and planes one user geometry whose
// callbacks intersect the ray in double. Embree picks the nearest primitive;
// the hit's distance and normal are then computed in double on that
// primitive, so spheres and planes cast exactly as they would alone.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "scene.h"

namespace brdf::render {

class Bvh {
 public:
  // objects: the scene's, plane normals of unit length. Throws
  // std::runtime_error when Embree cannot build the scene.
  Bvh(const Scene& scene, const std::vector<Object>& objects);
  ~Bvh();
  Bvh(const Bvh&) = delete;
  Bvh& operator=(const Bvh&) = delete;

  struct Hit {
    int object = -1;          // index into the objects
    uint32_t prim = 0;        // the triangle, for a mesh
    double t = 0.0;           // along the unit direction
    Vec3 geometric;           // unit normal of the surface (sphere, plane, triangle), not oriented
    Vec3 shading;             // unit normal to shade with (interpolated on meshes with normals)
    int material = -1;        // index into Scene::materials
    double u = 0.0, v = 0.0;  // barycentrics on the triangle
  };
  // The nearest hit with t > 0 along the unit direction; false if none.
  bool nearest(const Vec3& origin, const Vec3& dir, Hit& hit) const;
  // Where the shadow rays of a hit at p start, before their offset: on a
  // smooth triangle, p moved out of the shadow of its own flat facet
  // (towards the tangent planes of its vertex normals, on the side the
  // viewer sees: flipped, when the normals face away from it); else p.
  Vec3 shadow_point(const Hit& hit, const Vec3& p, bool flipped) const;
  // Whether any object lies at t in (0, t_max) (t_max may be infinite).
  bool occluded(const Vec3& origin, const Vec3& dir, double t_max) const;

  RTCScene handle() const { return scene_; }

  struct Analytic;  // the spheres and planes (bvh.cpp)

 private:
  const Scene& s_;
  const std::vector<Object>& objects_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  unsigned analytic_geom_ = RTC_INVALID_GEOMETRY_ID;
  std::vector<int> geom_object_;  // geometry ID -> object index (meshes)
  Analytic* analytic_ = nullptr;
};

// A mesh as an Embree triangle geometry, committed (its vertices copied,
// its indices shared): the renderer's and the bare loop's (bare_cast.h).
RTCGeometry triangle_geometry(RTCDevice device, const Mesh& m);

// Nearest t > t_min of a sphere or plane along the unit direction d, in
// double, or infinity.
double hit_analytic(const Object& o, const Vec3& origin, const Vec3& d, double t_min);

}  // namespace brdf::render
