// Unit tests of the meshes: the OBJ/MTL check and its messages, the
// material rules, the transform, triangle hits in double, and the one
// Embree scene for spheres, planes and triangles.
#include "mesh.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

#include "bvh.h"
#include "cull.h"
#include "meshgen.h"
#include "scene.h"
#include "trace.h"

namespace br = brdf::render;

namespace {

// parse_mesh over in-memory files: the OBJ text and MTL files by name.
br::LoadedMesh parse(const std::string& obj, const std::map<std::string, std::string>& mtl = {},
                     const br::Transform& t = {}, const br::MeshLimits& limits = {}) {
  auto read = [&mtl](const std::string& name, std::string& text, std::string& why) {
    const auto it = mtl.find(name);
    if (it == mtl.end()) {
      why = "cannot read (No such file or directory)";
      return false;
    }
    text = it->second;
    return true;
  };
  return br::parse_mesh(obj, "dir/m.obj", read, t, limits);
}

std::string error_of(const std::string& obj, const std::map<std::string, std::string>& mtl = {}) {
  const br::LoadedMesh m = parse(obj, mtl);
  REQUIRE(!m.mesh);
  return m.error;
}

const char* kTriangle = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\n";

}  // namespace

TEST_CASE("mesh: every malformed OBJ is one line naming the file and the line") {
  const std::string t = kTriangle;
  const std::pair<std::string, std::string> cases[] = {
      {t + "f 1 2 4\n", "dir/m.obj: line 4: bad vertex index 4: 3 vertices defined so far"},
      {t + "f 1 0 2\n", "dir/m.obj: line 4: bad vertex index 0: 3 vertices defined so far"},
      {t + "f 1 2 -4\n", "dir/m.obj: line 4: bad vertex index -4: 3 vertices defined so far"},
      {t + "f 1 2\n", "dir/m.obj: line 4: expected a face of at least 3 vertices, got 2"},
      // Lines and points are not drawn, but checked as tinyobjloader reads them.
      {t + "l -\n", "dir/m.obj: line 4: expected at least 2 vertices after 'l'"},
      {t + "l 1 9\n", "dir/m.obj: line 4: bad vertex index 9: 3 vertices defined so far"},
      {t + "p 0\n", "dir/m.obj: line 4: bad vertex index 0: 3 vertices defined so far"},
      {t + "vn 0 0 1\nf 1//1 2//2 3//1\n",
       "dir/m.obj: line 5: bad normal index 2: 1 normal defined so far"},
      {t + "f 1/x 2 3\n",
       "dir/m.obj: line 4: expected an integer texture coordinate index, got 'x'"},
      {"v 0 nan 0\n", "dir/m.obj: line 1: expected a number for a vertex, got 'nan'"},
      {"v 0 0 inf\n", "dir/m.obj: line 1: expected a number for a vertex, got 'inf'"},
      {"\n\nv 1e999 0 0\n",
       "dir/m.obj: line 3: expected a finite number for a vertex, got '1e999'"},
      {"v 1.0.0 0 0\n", "dir/m.obj: line 1: expected a number for a vertex, got '1.0.0'"},
      {"v 1 2\n", "dir/m.obj: line 1: expected 3 or 4 or 6 or 7 numbers after 'v', got 2"},
      {"v 2e6 0 0\n", "dir/m.obj: line 1: expected a coordinate within +-1e6, got 2e6"},
      {"vn 0 0 0\n", "dir/m.obj: line 1: expected a non-zero normal"},
      {"vn 0 1e39 0\n", "dir/m.obj: line 1: expected a normal component within +-1e30, got 1e39"},
      {"# comment\r\nbevel on\r\n", "dir/m.obj: line 2: unknown OBJ statement 'bevel'"},
      // Blanks are spaces and tabs only, as tinyobjloader reads them.
      {"v\f0 0 0\n", "dir/m.obj: line 1: unknown OBJ statement 'v\f0'"},
      {t + "usemtl gold\n",
       "dir/m.obj: line 4: usemtl gold: no such material in the MTL files read so far"},
  };
  for (const auto& [obj, want] : cases) {
    CAPTURE(obj);
    CHECK(error_of(obj) == want);
  }
  CHECK(parse(t + "l 1 2 3\np 1\n").mesh);
  CHECK(error_of("mtllib none.mtl\n") ==
        "dir/m.obj: line 1: mtllib none.mtl: cannot read (No such file or directory)");
}

TEST_CASE("mesh: every malformed MTL is one line naming the MTL file and its line") {
  auto mtl_error = [](const std::string& mtl) {
    return error_of(std::string("# x\nmtllib a.mtl\n") + kTriangle, {{"a.mtl", mtl}});
  };
  const std::string at = " (mtllib of dir/m.obj line 2)";
  const std::pair<std::string, std::string> cases[] = {
      {"newmtl a\nNs shiny\n", "dir/a.mtl: line 2: expected a number for Ns, got 'shiny'" + at},
      {"newmtl a\nNs nan\n", "dir/a.mtl: line 2: expected a number for Ns, got 'nan'" + at},
      {"newmtl a\nNs 1e400\n",
       "dir/a.mtl: line 2: expected a finite number for Ns, got '1e400'" + at},
      {"newmtl a\nKd 0.5 1.5 0\n",
       "dir/a.mtl: line 2: expected colour components in [0, 1] for Kd, got 0.5 1.5 0" + at},
      {"newmtl a\nKs 0.5 0.5\n", "dir/a.mtl: line 2: expected 3 numbers after 'Ks', got 2" + at},
      {"Kd 1 1 1\n", "dir/a.mtl: line 1: expected 'newmtl' before 'Kd'" + at},
      {"newmtl a\nillum 2.5\n",
       "dir/a.mtl: line 2: expected an integer 0..10 for illum, got '2.5'" + at},
      {"newmtl a\n\nnewmtl a\n", "dir/a.mtl: line 3: material 'a' defined twice" + at},
  };
  for (const auto& [mtl, want] : cases) {
    CAPTURE(mtl);
    CHECK(mtl_error(mtl) == want);
  }
  CHECK(mtl_error("newmtl a\nshine 3\n") ==
        "dir/a.mtl: line 2: unknown MTL statement 'shine'" + at);
}

TEST_CASE("mesh: a file over the size limits is refused at the line that passes them") {
  const br::MeshLimits small{3, 2};
  const br::LoadedMesh v = parse(std::string(kTriangle) + "v 0 0 1\n", {}, {}, small);
  REQUIRE(!v.mesh);
  CHECK(v.error == "dir/m.obj: line 4: more than 3 vertices (the limit)");
  // A quad is two triangles, a pentagon three.
  const br::LoadedMesh f = parse(std::string(kTriangle) + "f 1 2 3\nf 1 2 3 1 2\n", {}, {}, small);
  REQUIRE(!f.mesh);
  CHECK(f.error == "dir/m.obj: line 5: more than 2 triangles (the limit)");
  CHECK(parse(std::string(kTriangle) + "f 1 2 3 1\n", {}, {}, small).mesh);
}

TEST_CASE("mesh: a face of more corners than the limit is refused") {
  std::string face = "f";
  for (int i = 0; i < br::kMaxFaceCorners; ++i) face += " " + std::to_string(i % 3 + 1);
  CHECK(parse(std::string(kTriangle) + face + "\n").mesh);
  CHECK(error_of(std::string(kTriangle) + face + " 1\n") ==
        "dir/m.obj: line 4: expected a face of at most 64 vertices (the limit), got 65");
}

TEST_CASE("mesh: the scene's meshes together keep the scene's triangle limit") {
  // Two quads of 2 triangles: 4 against a limit lowered to 3.
  const std::string scene = std::string(R"({
    "image": {"width": 4, "height": 4},
    "camera": {"position": [0, 5, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 40},
    "lights": [], "materials": {},
    "objects": [{"type": "mesh", "file": "quad.obj"}, {"type": "mesh", "file": "quad.obj"}]})");
  const std::string file = std::string(BRDF_RENDER_TEST_MESHES) + "/scene.json";
  CHECK(br::parse_scene(scene, file, 4).scene);
  const br::ParsedScene p = br::parse_scene(scene, file, 3);
  REQUIRE(!p.scene);
  CHECK(p.error ==
        file + ": objects[1].file: the scene's meshes hold 4 triangles; expected at most 3");
}

TEST_CASE("mesh: Ns gives n rounded, clamped with one warning per material") {
  const std::string mtl =
      "newmtl low\nKs 1 1 1\nNs 0.2\nnewmtl mid\nKs 1 1 1\nNs 250.5\nnewmtl high\nKs 1 1 1\n"
      "Ns 5000\nnewmtl top\nKs 1 1 1\nNs 999.5\n";
  const br::LoadedMesh m = parse("mtllib a.mtl\n" + std::string(kTriangle) +
                                     "usemtl low\nf 1 2 3\nusemtl mid\nf 1 2 3\nusemtl high\n"
                                     "f 1 2 3\nusemtl top\nf 1 2 3\n",
                                 {{"a.mtl", mtl}});
  REQUIRE(m.mesh);
  REQUIRE(m.mesh->materials.size() == 4);
  CHECK(m.mesh->materials[0].n == 1);
  CHECK(m.mesh->materials[1].n == 250);  // nearest, ties to even
  CHECK(m.mesh->materials[2].n == 1000);
  CHECK(m.mesh->materials[3].n == 1000);
  CHECK(m.mesh->material == std::vector<int32_t>{0, 1, 2, 3});
  CHECK(m.warnings == std::vector<std::string>{
                          "dir/m.obj: material low: Ns 0.2 outside 1..1000, clamped to 1",
                          "dir/m.obj: material high: Ns 5000 outside 1..1000, clamped to 1000"});
}

TEST_CASE("mesh: illum 0 or 1, or Ks = 0, leave out the specular term") {
  const std::string mtl =
      "newmtl plain\nKs 0.5 0.5 0.5\nillum 2\nnewmtl lit0\nKs 0.5 0.5 0.5\nillum 0\n"
      "newmtl lit1\nKs 0.5 0.5 0.5\nillum 1\nnewmtl dark\nKs 0 0 0\nillum 2\n"
      "newmtl unset\nKs 0.5 0.5 0.5\n";
  const br::LoadedMesh m = parse(
      "mtllib a.mtl\n" + std::string(kTriangle) + "usemtl plain\nf 1 2 3\n", {{"a.mtl", mtl}});
  REQUIRE(m.mesh);
  REQUIRE(m.mesh->materials.size() == 5);
  CHECK(m.mesh->materials[0].specular_term);
  CHECK_FALSE(m.mesh->materials[1].specular_term);
  CHECK_FALSE(m.mesh->materials[2].specular_term);
  CHECK_FALSE(m.mesh->materials[3].specular_term);
  CHECK(m.mesh->materials[4].specular_term);  // no illum: as illum 2
  CHECK(m.mesh->materials[4].n == 1);         // no Ns: 1
}

TEST_CASE("mesh: polygons are triangulated, normals kept where every corner has one") {
  const br::LoadedMesh m = parse(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\nf 1 2 3\nf 1//1 2 3\n");
  REQUIRE(m.mesh);
  CHECK(m.mesh->triangles() == 4);
  CHECK(m.mesh->normal_index == std::vector<int32_t>{0, 0, 0, 0, 0, 0, -1, -1, -1, -1, -1, -1});
  // No usemtl: the default material, appended.
  REQUIRE(m.mesh->materials.size() == 1);
  CHECK(m.mesh->materials[0].name == "default");
  CHECK(m.mesh->material == std::vector<int32_t>{0, 0, 0, 0});
}

TEST_CASE("mesh: coordinates are the line check's, in double") {
  // tinyobjloader alone reads 0e9999 as NaN and 1e-300 as 0 (in float).
  const br::LoadedMesh m =
      parse("v 0 0 0e9999\nv 1 0 0\nv 0 1 0\nvn 0 1e-300 0\nf 1//1 2//1 3//1\n");
  REQUIRE(m.mesh);
  CHECK(m.mesh->positions == std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  CHECK(m.mesh->normals == std::vector<float>{0, 1, 0});
}

TEST_CASE("mesh: the transform scales, rotates about x, y, z, then translates") {
  br::Transform t;
  t.scale = {2, 3, 4};
  t.rotate_deg = {0, 0, 90};  // x -> y
  t.translate = {10, 20, 30};
  const br::LoadedMesh m = parse("v 1 1 1\nvn 1 0 0\nf 1//1 1//1 1//1\n", {}, t);
  REQUIRE(m.mesh);
  // scale (2, 3, 4), then Rz(90): (x, y) -> (-y, x), then + (10, 20, 30).
  CHECK(m.mesh->positions[0] == Approx(7.0f).margin(1e-5));
  CHECK(m.mesh->positions[1] == Approx(22.0f).margin(1e-5));
  CHECK(m.mesh->positions[2] == Approx(34.0f).margin(1e-5));
  // The normal (1, 0, 0) / scale, rotated: (0, 1, 0).
  CHECK(m.mesh->normals[0] == Approx(0.0f).margin(1e-7));
  CHECK(m.mesh->normals[1] == Approx(1.0f).margin(1e-7));
  CHECK(m.mesh->normals[2] == Approx(0.0f).margin(1e-7));
}

namespace {

// A scene of one mesh and one sphere and plane, all seen along -z.
br::Scene ray_scene(const std::string& obj) {
  br::Scene s{};
  s.width = s.height = 1;
  s.camera = br::Camera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45};
  s.materials.push_back(
      br::Material{"m", {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 10, br::CosModel::kPhong, true});
  br::LoadedMesh m = parse(obj);
  REQUIRE(m.mesh);
  for (int32_t& i : m.mesh->material) i = 0;
  s.meshes.push_back(std::move(*m.mesh));
  br::Object mesh{};
  mesh.type = br::Object::Type::kMesh;
  mesh.mesh = 0;
  br::Object sphere{};
  sphere.type = br::Object::Type::kSphere;
  sphere.center = {3, 0, 0};
  sphere.radius = 0.7;
  br::Object plane{};
  plane.type = br::Object::Type::kPlane;
  plane.point = {0, 0, -3};
  plane.normal = {0.0, 0.6, 0.8};
  s.objects = {mesh, sphere, plane};
  return s;
}

}  // namespace

TEST_CASE("mesh: one Embree scene, distances and normals in double") {
  // n2 tilts 45 degrees towards +y; at the centre (u, v) = (0.25, 0.5).
  const br::Scene s =
      ray_scene(std::string(kTriangle) + "vn 0 0 1\nvn 0 0 1\nvn 0 1 1\nf 1//1 2//2 3//3\n");
  const br::Bvh bvh(s, s.objects);
  br::Bvh::Hit h;
  REQUIRE(bvh.nearest({0, 0, 5}, {0, 0, -1}, h));
  CHECK(h.object == 0);
  CHECK(h.t == 5.0);
  CHECK((h.geometric == brdf::Vec3{0, 0, 1}));
  // 0.5 (0, 0, 1) + 0.5 (0, 1, 1)/sqrt 2, normalized: 22.5 degrees from z
  // (to float precision: the mesh keeps its unit normals as float).
  CHECK(h.shading[0] == 0.0);
  CHECK(h.shading[1] == Approx(std::sin(M_PI / 8)).epsilon(1e-7));
  CHECK(h.shading[2] == Approx(std::cos(M_PI / 8)).epsilon(1e-7));
  // The sphere and the plane: the double formula's distance, bit for bit.
  const brdf::Vec3 o{3, 0.1, 5}, d{0, 0, -1};
  REQUIRE(bvh.nearest(o, d, h));
  CHECK(h.object == 1);
  CHECK(h.t == br::hit_analytic(s.objects[1], o, d, 0.0));
  CHECK(h.geometric == h.shading);
  const brdf::Vec3 o2{-3, 2, 5};
  REQUIRE(bvh.nearest(o2, d, h));
  CHECK(h.object == 2);
  CHECK(h.t == br::hit_analytic(s.objects[2], o2, d, 0.0));
  CHECK((h.geometric == brdf::Vec3{0.0, 0.6, 0.8}));
  // Occlusion: the triangle lies 5 away along -z, the plane 8.
  CHECK(bvh.occluded({0, 0, 5}, d, 5.5));
  CHECK_FALSE(bvh.occluded({0, 0, 5}, d, 4.5));
  CHECK(bvh.occluded(o2, d, 1e300));
  CHECK_FALSE(bvh.occluded(o2, {0, 0, 1}, 1e300));
}

TEST_CASE("mesh: shadow rays of a smooth triangle leave from above its vertices' tangent planes") {
  // Every normal (0, 0.6, 0.8): only vertex 2's tangent plane lies above the
  // hit (0, 0, 0), by (p - A2).n = -0.6, weighted 0.5: p' = p + 0.3 n.
  const br::Scene s = ray_scene(std::string(kTriangle) + "vn 0 0.6 0.8\nf 1//1 2//1 3//1\n");
  const br::Bvh bvh(s, s.objects);
  br::Bvh::Hit h;
  REQUIRE(bvh.nearest({0, 0, 5}, {0, 0, -1}, h));
  CHECK(h.u == 0.25);
  CHECK(h.v == 0.5);
  const brdf::Vec3 p = bvh.shadow_point(h, {0, 0, 0}, false);
  CHECK(p[0] == 0.0);
  CHECK(p[1] == Approx(0.18).epsilon(1e-6));
  CHECK(p[2] == Approx(0.24).epsilon(1e-6));
  // Seen from the other side the normals turn, and so does the shift: the
  // tangent planes of vertices 0 and 1 lie below, by 0.6 each.
  const brdf::Vec3 q = bvh.shadow_point(h, {0, 0, 0}, true);
  CHECK(q[1] == Approx(-(0.25 + 0.25) * 0.6 * 0.6).epsilon(1e-6));
  CHECK(q[2] == Approx(-(0.25 + 0.25) * 0.6 * 0.8).epsilon(1e-6));
  // A flat triangle (no normals) and a sphere: the point itself.
  const br::Scene flat = ray_scene(std::string(kTriangle) + "f 1 2 3\n");
  const br::Bvh flat_bvh(flat, flat.objects);
  REQUIRE(flat_bvh.nearest({0, 0, 5}, {0, 0, -1}, h));
  CHECK((flat_bvh.shadow_point(h, {0, 0, 0}, false) == brdf::Vec3{0, 0, 0}));
  REQUIRE(flat_bvh.nearest({3, 0.1, 5}, {0, 0, -1}, h));
  CHECK((flat_bvh.shadow_point(h, {1, 2, 3}, false) == brdf::Vec3{1, 2, 3}));
}

TEST_CASE("mesh: generated meshes have the triangles they promise") {
  br::MeshGenOptions opt;
  opt.materials = {"a", "b", "c"};
  opt.mtllib = "x.mtl";
  const std::string mtl = "newmtl a\nnewmtl b\nnewmtl c\n";
  for (int s : {0, 1, 2}) {
    const br::LoadedMesh m = parse(br::icosphere_obj(s, opt), {{"x.mtl", mtl}});
    REQUIRE(m.mesh);
    CHECK(m.mesh->triangles() == static_cast<size_t>(20 << (2 * s)));
    CHECK(m.mesh->materials.size() == 3);
  }
  opt.normals = false;
  const br::LoadedMesh k = parse(br::torus_knot_obj(2, 3, 24, 5, opt), {{"x.mtl", mtl}});
  REQUIRE(k.mesh);
  CHECK(k.mesh->triangles() == 2u * 24 * 5);
  CHECK(k.mesh->normals.empty());
  // Three bands of 8 rings each along the curve: 80 triangles a material.
  CHECK(std::count(k.mesh->material.begin(), k.mesh->material.end(), 1) == 80);
}
