// libFuzzer target: the OBJ and MTL reader of brdf-render (parse_mesh) and,
// for a mesh it accepts, ray casting of it under the framing camera of a
// lone OBJ file, on a small image.
//
// The input is OBJ text; after a line "#mtl" comes the text every mtllib
// name reads. Checked: a refusal is one line naming a file and a line (or
// "cannot read"); an accepted mesh keeps the limits, every index lies in
// range, every position is finite within +-1e6, every normal of unit
// length, every n in 1..1000, each warning one line; and the casting holds
// what casting_check.h requires.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "brdf/format.h"
#include "casting_check.h"
#include "mesh.h"
#include "scene.h"
#include "trace.h"

namespace {

namespace render = brdf::render;

constexpr int kSide = 8;

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "fuzz_mesh: %s %s\n", what, detail.c_str());
  std::abort();
}

void check_mesh(const render::Mesh& m) {
  const size_t nv = m.positions.size() / 3, nn = m.normals.size() / 3;
  if (m.positions.size() % 3 || m.normals.size() % 3) fail("coordinates not in threes");
  if (nv > static_cast<size_t>(render::kMaxMeshVertices) ||
      m.triangles() > static_cast<size_t>(render::kMaxMeshTriangles))
    fail("accepted a mesh over the limits");
  if (m.indices.size() != 3 * m.triangles() || m.normal_index.size() != 3 * m.triangles())
    fail("index counts");
  for (uint32_t i : m.indices)
    if (i >= nv) fail("vertex index out of range:", std::to_string(i));
  for (int32_t i : m.normal_index)
    if (i < -1 || (i >= 0 && static_cast<size_t>(i) >= nn)) fail("normal index out of range");
  for (int32_t i : m.material)
    if (i < 0 || static_cast<size_t>(i) >= m.materials.size()) fail("material index out of range");
  for (float x : m.positions)
    if (!(std::fabs(x) <= 1e6f)) fail("position not finite within +-1e6:", std::to_string(x));
  for (size_t i = 0; i < nn; ++i) {
    const double len = std::hypot(m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
    if (!(std::fabs(len - 1.0) < 1e-5)) fail("normal not of unit length:", std::to_string(len));
  }
  for (const render::MeshMaterial& mm : m.materials)
    if (mm.n < brdf::fmt::kNMin || mm.n > brdf::fmt::kNMax) fail("n out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t cut = input.find("\n#mtl\n");
  const std::string obj = input.substr(0, cut);
  const std::string mtl = cut == std::string::npos ? "" : input.substr(cut + 6);
  auto read = [&](const std::string&, std::string& text, std::string&) {
    text = mtl;
    return true;
  };
  render::LoadedMesh loaded = render::parse_mesh(obj, "fuzz.obj", read, {});
  if (!loaded.mesh) {
    if (loaded.error.find('\n') != std::string::npos) fail("error of several lines:", loaded.error);
    if (loaded.error.find(": line ") == std::string::npos &&
        loaded.error.rfind("fuzz.obj: ", 0) != 0)
      fail("error naming no file and line:", loaded.error);
    return 0;
  }
  if (!loaded.error.empty()) fail("mesh and error both given");
  for (const std::string& w : loaded.warnings)
    if (w.find('\n') != std::string::npos || w.rfind("fuzz.obj: ", 0) != 0)
      fail("warning not one line naming the file:", w);
  check_mesh(*loaded.mesh);

  render::Scene s = render::scene_of_mesh(std::move(*loaded.mesh));
  s.width = s.height = kSide;
  for (bool all : {false, true}) {
    const render::Casting c = render::cast(s, all, 1);
    if (const std::string why = casting_fault(s, c, all); !why.empty()) fail(why.c_str());
  }
  return 0;
}
