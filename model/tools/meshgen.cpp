// brdf-meshgen: writes a mesh the project makes itself as an OBJ file
// (docs/render.md, "Meshes"): an icosphere or a torus knot.
#include "meshgen.h"

#include <cstdio>
#include <string>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fields.h"
#include "brdf/prom_image.h"

namespace {

constexpr const char* kProg = "brdf-meshgen";

}  // namespace

int main(int argc, char** argv) {
  std::string shape, output, materials;
  brdf::render::MeshGenOptions opt;
  int subdivisions = 2, p = 2, q = 3, segments = 96, sides = 8;
  bool flat = false;
  brdf::cli::App app{"Writes a generated mesh as a Wavefront OBJ file (docs/render.md)."};
  app.exit_codes("0 written, 2 bad usage or an output that cannot be written.");
  app.add_option("shape", shape, "icosphere or torus-knot")
      ->required()
      ->check(brdf::cli::IsMember({"icosphere", "torus-knot"}));
  app.add_option("-o,--output", output, "the OBJ file")->required();
  app.add_option("--subdivisions", subdivisions, "icosphere: 20 * 4^S triangles")
      ->check(brdf::cli::Range(0, 8))
      ->capture_default_str();
  app.add_option("--p", p, "torus knot: turns about the axis")
      ->check(brdf::cli::Range(1, 16))
      ->capture_default_str();
  app.add_option("--q", q, "torus knot: turns through the hole")
      ->check(brdf::cli::Range(1, 16))
      ->capture_default_str();
  app.add_option("--segments", segments, "torus knot: rings along the curve")
      ->check(brdf::cli::Range(3, 1 << 14))
      ->capture_default_str();
  app.add_option("--sides", sides, "torus knot: vertices around each ring")
      ->check(brdf::cli::Range(3, 1 << 12))
      ->capture_default_str();
  app.add_option("--mtllib", opt.mtllib, "write 'mtllib NAME'");
  app.add_option("--materials", materials,
                 "comma-separated material names, one band of faces each (usemtl)");
  app.add_flag("--flat", flat, "no vertex normals: flat shading");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kProg)) return *rc;
  opt.normals = !flat;
  if (!materials.empty()) opt.materials = brdf::cli::split_fields(materials, ',');
  for (const std::string& m : opt.materials)
    if (m.empty() || m.find_first_of(" \t") != std::string::npos) {
      std::fprintf(stderr, "%s: --materials %s: expected names without blanks, comma-separated\n",
                   kProg, materials.c_str());
      return 2;
    }
  if (const std::string why = brdf::check_writable({output}); !why.empty()) {
    std::fprintf(stderr, "%s: %s\n", kProg, why.c_str());
    return 2;
  }
  const std::string text = shape == "icosphere"
                               ? brdf::render::icosphere_obj(subdivisions, opt)
                               : brdf::render::torus_knot_obj(p, q, segments, sides, opt);
  if (const std::string why = brdf::write_files_atomically({{output, text}}); !why.empty()) {
    std::fprintf(stderr, "%s: %s\n", kProg, why.c_str());
    return 2;
  }
  return 0;
}
