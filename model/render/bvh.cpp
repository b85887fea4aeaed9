#include "bvh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace brdf::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The bounds of a plane along the axes it is not perpendicular to: far
// beyond every coordinate (1e6), yet small enough that the areas Embree
// weighs its tree by stay finite in float.
constexpr float kHuge = 1e15f;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& v) {
  const double len = std::sqrt(dot(v, v));
  return len > 0.0 ? Vec3{v[0] / len, v[1] / len, v[2] / len} : Vec3{0.0, 0.0, 0.0};
}

// The ray in double beside Embree's float copy: Embree hands this context
// back to the user geometry's callbacks, which read the double ray from it
// and keep the nearest analytic hit in double.
struct RayContext {
  RTCIntersectContext base;  // first, so that Embree's pointer is ours
  Vec3 origin, dir;
  double t_max = kInf;  // occlusion: the distance to the light
  double t = kInf;      // the nearest analytic hit so far
  int object = -1;      // and its object
};

float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f : std::nextafter(f, std::numeric_limits<float>::max());
}

void set_ray(RTCRay& r, const Vec3& o, const Vec3& d, double t_max) {
  r.org_x = static_cast<float>(o[0]);
  r.org_y = static_cast<float>(o[1]);
  r.org_z = static_cast<float>(o[2]);
  r.dir_x = static_cast<float>(d[0]);
  r.dir_y = static_cast<float>(d[1]);
  r.dir_z = static_cast<float>(d[2]);
  r.tnear = 0.0f;
  r.tfar = t_max == kInf ? std::numeric_limits<float>::infinity() : round_up(t_max);
  r.time = 0.0f;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

double hit_analytic(const Object& o, const Vec3& origin, const Vec3& d, double t_min) {
  if (o.type == Object::Type::kSphere) {
    const Vec3 oc = sub(origin, o.center);
    const double b = dot(oc, d);
    const double c = dot(oc, oc) - o.radius * o.radius;
    const double disc = b * b - c;
    if (disc < 0.0) return kInf;
    const double s = std::sqrt(disc);
    if (-b - s > t_min) return -b - s;
    if (-b + s > t_min) return -b + s;
    return kInf;
  }
  const double denom = dot(d, o.normal);
  if (denom == 0.0) return kInf;
  const double t = dot(sub(o.point, origin), o.normal) / denom;
  return t > t_min ? t : kInf;
}

// The spheres and planes: primitive i is object ids[i].
struct Bvh::Analytic {
  const std::vector<Object>* objects;
  std::vector<int> ids;
  float margin;  // bounds grow by it: the float ray differs from the double one
};

namespace {

void analytic_bounds(const RTCBoundsFunctionArguments* a) {
  const auto* g = static_cast<const Bvh::Analytic*>(a->geometryUserPtr);
  const Object& o = (*g->objects)[g->ids[a->primID]];
  RTCBounds& b = *a->bounds_o;
  float lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    if (o.type == Object::Type::kSphere) {
      lo[k] = static_cast<float>(o.center[k] - o.radius) - g->margin;
      hi[k] = static_cast<float>(o.center[k] + o.radius) + g->margin;
    } else {
      // Perpendicular to axis k: a slab; otherwise unbounded along k.
      const bool slab = o.normal[(k + 1) % 3] == 0.0 && o.normal[(k + 2) % 3] == 0.0;
      lo[k] = slab ? static_cast<float>(o.point[k]) - g->margin : -kHuge;
      hi[k] = slab ? static_cast<float>(o.point[k]) + g->margin : kHuge;
    }
  }
  b.lower_x = lo[0], b.lower_y = lo[1], b.lower_z = lo[2];
  b.upper_x = hi[0], b.upper_y = hi[1], b.upper_z = hi[2];
}

// Rays come one at a time (rtcIntersect1, rtcOccluded1): N is 1.
void analytic_intersect(const RTCIntersectFunctionNArguments* a) {
  if (!a->valid[0]) return;
  auto* ctx = reinterpret_cast<RayContext*>(a->context);
  const auto* g = static_cast<const Bvh::Analytic*>(a->geometryUserPtr);
  const int id = g->ids[a->primID];
  const double t = hit_analytic((*g->objects)[id], ctx->origin, ctx->dir, 0.0);
  // The nearest in double, the first object on a tie (as a plain loop would).
  if (t == kInf || !(t < ctx->t || (t == ctx->t && id < ctx->object))) return;
  auto* rh = reinterpret_cast<RTCRayHit*>(a->rayhit);
  const float tf = static_cast<float>(t);
  if (tf > rh->ray.tfar) return;
  ctx->t = t;
  ctx->object = id;
  rh->ray.tfar = tf;
  rh->hit.geomID = a->geomID;
  rh->hit.primID = a->primID;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rh->hit.u = rh->hit.v = 0.0f;
  rh->hit.Ng_x = rh->hit.Ng_y = rh->hit.Ng_z = 0.0f;
}

void analytic_occluded(const RTCOccludedFunctionNArguments* a) {
  if (!a->valid[0]) return;
  const auto* ctx = reinterpret_cast<const RayContext*>(a->context);
  const auto* g = static_cast<const Bvh::Analytic*>(a->geometryUserPtr);
  const double t = hit_analytic((*g->objects)[g->ids[a->primID]], ctx->origin, ctx->dir, 0.0);
  if (t < ctx->t_max)
    reinterpret_cast<RTCRay*>(a->ray)->tfar = -std::numeric_limits<float>::infinity();
}

// The largest coordinate magnitude of the scene, at least 1.
double extent(const Scene& s, const std::vector<Object>& objects) {
  double r = 1.0;
  auto take = [&r](const Vec3& v) {
    for (double x : v) r = std::max(r, std::fabs(x));
  };
  take(s.camera.position);
  for (const Light& l : s.lights) take(l.position);
  for (const Object& o : objects) {
    if (o.type == Object::Type::kSphere) r = std::max(r, std::fabs(o.radius));
    take(o.type == Object::Type::kSphere ? o.center : o.point);
  }
  for (const Mesh& m : s.meshes)
    for (float x : m.positions) r = std::max(r, static_cast<double>(std::fabs(x)));
  return r;
}

void check(RTCDevice device, const char* what) {
  if (const RTCError e = rtcGetDeviceError(device); e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                             std::to_string(static_cast<int>(e)) + ")");
}

}  // namespace

RTCGeometry triangle_geometry(RTCDevice device, const Mesh& m) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const size_t nv = m.positions.size() / 3;
  // A buffer of Embree's own: it reads 16 bytes at the last vertex.
  auto* v = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, nv));
  if (v) std::memcpy(v, m.positions.data(), m.positions.size() * sizeof(float));
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.indices.data(), 0, 12,
                             m.triangles());
  rtcCommitGeometry(g);
  return g;
}

Bvh::Bvh(const Scene& scene, const std::vector<Object>& objects) : s_(scene), objects_(objects) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("Embree: no device");
  scene_ = rtcNewScene(device_);
  // Watertight: no ray slips between two triangles of a mesh.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  analytic_ = new Analytic{&objects_, {}, 0.0f};
  for (size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].type != Object::Type::kMesh) analytic_->ids.push_back(static_cast<int>(i));
  // Float rays stray from the double ones by a few ulps of the scene's size.
  analytic_->margin = static_cast<float>(1e-6 * extent(scene, objects_));
  if (!analytic_->ids.empty()) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(analytic_->ids.size()));
    rtcSetGeometryUserData(g, analytic_);
    rtcSetGeometryBoundsFunction(g, analytic_bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, analytic_intersect);
    rtcSetGeometryOccludedFunction(g, analytic_occluded);
    rtcCommitGeometry(g);
    analytic_geom_ = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].type != Object::Type::kMesh) continue;
    const Mesh& m = scene.meshes[objects_[i].mesh];
    if (m.triangles() == 0) continue;
    RTCGeometry g = triangle_geometry(device_, m);
    const unsigned id = rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    if (geom_object_.size() <= id) geom_object_.resize(id + 1, -1);
    geom_object_[id] = static_cast<int>(i);
  }
  rtcCommitScene(scene_);
  check(device_, "building the scene");
}

Bvh::~Bvh() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
  delete analytic_;
}

namespace {

// The triangle's distance and barycentrics in double (Moller-Trumbore) on
// the vertices Embree holds; false if it is degenerate along the ray.
bool triangle_hit(const Mesh& m, uint32_t prim, const Vec3& o, const Vec3& d, double& t, double& u,
                  double& v, Vec3& ng) {
  Vec3 p[3];
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) p[c][k] = m.positions[3 * m.indices[3 * prim + c] + k];
  const Vec3 e1 = sub(p[1], p[0]), e2 = sub(p[2], p[0]);
  ng = unit(cross(e1, e2));
  const Vec3 pv = cross(d, e2);
  const double det = dot(e1, pv);
  if (det == 0.0) return false;
  const Vec3 tv = sub(o, p[0]);
  const Vec3 qv = cross(tv, e1);
  u = dot(tv, pv) / det;
  v = dot(d, qv) / det;
  t = dot(e2, qv) / det;
  return std::isfinite(t) && t > 0.0;
}

Vec3 interpolated_normal(const Mesh& m, uint32_t prim, double u, double v, const Vec3& ng) {
  if (m.normal_index[3 * prim] < 0) return ng;
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0 - u);
  const double w[3] = {1.0 - u - v, u, v};
  Vec3 n{0.0, 0.0, 0.0};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) n[k] += w[c] * m.normals[3 * m.normal_index[3 * prim + c] + k];
  const Vec3 s = unit(n);
  return s[0] == 0.0 && s[1] == 0.0 && s[2] == 0.0 ? ng : s;
}

}  // namespace

bool Bvh::nearest(const Vec3& origin, const Vec3& dir, Hit& hit) const {
  RayContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.origin = origin;
  ctx.dir = dir;
  RTCRayHit rh;
  set_ray(rh.ray, origin, dir, kInf);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &ctx.base, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  if (rh.hit.geomID == analytic_geom_) {
    const Object& o = objects_[ctx.object];
    hit.object = ctx.object;
    hit.prim = 0;
    hit.t = ctx.t;
    hit.material = o.material;
    if (o.type == Object::Type::kSphere) {
      const Vec3 p{origin[0] + dir[0] * ctx.t, origin[1] + dir[1] * ctx.t,
                   origin[2] + dir[2] * ctx.t};
      const double inv = 1.0 / o.radius;
      const Vec3 q = sub(p, o.center);
      hit.geometric = {q[0] * inv, q[1] * inv, q[2] * inv};
    } else {
      hit.geometric = o.normal;
    }
    hit.shading = hit.geometric;
    return true;
  }
  hit.object = geom_object_[rh.hit.geomID];
  const Mesh& m = s_.meshes[objects_[hit.object].mesh];
  hit.prim = rh.hit.primID;
  hit.material = m.material[hit.prim];
  double u = rh.hit.u, v = rh.hit.v;
  if (!triangle_hit(m, hit.prim, origin, dir, hit.t, u, v, hit.geometric)) {
    hit.t = rh.ray.tfar;
    u = rh.hit.u, v = rh.hit.v;
  }
  hit.shading = interpolated_normal(m, hit.prim, u, v, hit.geometric);
  hit.u = u;
  hit.v = v;
  return true;
}

// Hanika's fix of the shadow terminator ("Hacking the Shadow Terminator",
// Ray Tracing Gems II): p' = p - sum_i w_i min(0, (p - A_i).n_i) n_i.
Vec3 Bvh::shadow_point(const Hit& hit, const Vec3& p, bool flipped) const {
  const Object& o = objects_[hit.object];
  if (o.type != Object::Type::kMesh) return p;
  const Mesh& m = s_.meshes[o.mesh];
  if (m.normal_index[3 * hit.prim] < 0) return p;
  const double u = std::clamp(hit.u, 0.0, 1.0), v = std::clamp(hit.v, 0.0, 1.0 - u);
  const double w[3] = {1.0 - u - v, u, v};
  const double sign = flipped ? -1.0 : 1.0;
  Vec3 out = p;
  for (int c = 0; c < 3; ++c) {
    Vec3 a, n;
    for (int k = 0; k < 3; ++k) {
      a[k] = m.positions[3 * m.indices[3 * hit.prim + c] + k];
      n[k] = sign * m.normals[3 * m.normal_index[3 * hit.prim + c] + k];
    }
    const double below = std::min(0.0, dot(sub(p, a), n));
    for (int k = 0; k < 3; ++k) out[k] -= w[c] * below * n[k];
  }
  return out;
}

bool Bvh::occluded(const Vec3& origin, const Vec3& dir, double t_max) const {
  RayContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.origin = origin;
  ctx.dir = dir;
  ctx.t_max = t_max;
  RTCRay r;
  set_ray(r, origin, dir, t_max);
  rtcOccluded1(scene_, &ctx.base, &r);
  return r.tfar < 0.0f;
}

}  // namespace brdf::render
