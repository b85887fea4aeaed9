// libFuzzer target: the scene parser of brdf-render (parse_scene) and, for a
// scene it accepts, what the renderer does with it before the simulators:
// ray casting, culling and the golden engine, on a small image.
//
// Checked: a refusal is one line starting with the file name; an accepted
// scene keeps the parser's limits; every fragment refers to a pixel, light
// and material that exist, with a finite cos in [-1, 1] where computed; and
// culling changes no lit fragment's specular code (the identity that
// render.cull_identity proves on the shipped scenes, here on any scene).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "casting_check.h"
#include "cull.h"
#include "engines.h"
#include "scene.h"
#include "trace.h"

namespace {

namespace render = brdf::render;
namespace fmt = brdf::fmt;

// Rays per run stay in the thousands, whatever size the scene asks for.
constexpr int kSide = 12;

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "fuzz_scene: %s %s\n", what, detail.c_str());
  std::abort();
}

const brdf::LoadedProm& image() {
  static const brdf::LoadedProm* p = [] {
    auto* img = new brdf::LoadedProm;
    img->words = brdf::prom_table(img->format);
    return img;
  }();
  return *p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  render::ParsedScene parsed = render::parse_scene(text, "fuzz.json");
  if (!parsed.scene) {
    if (parsed.error.rfind("fuzz.json: ", 0) != 0) fail("error not naming the file:", parsed.error);
    if (parsed.error.find('\n') != std::string::npos) fail("error of several lines:", parsed.error);
    return 0;
  }
  render::Scene s = std::move(*parsed.scene);
  if (!parsed.error.empty()) fail("scene and error both given");
  if (!render::check_image_size(s.width, s.height, s.lights.size()).empty())
    fail("accepted an image size beyond the limits");
  if (s.lights.size() > static_cast<size_t>(render::kMaxLights) ||
      s.objects.size() > static_cast<size_t>(render::kMaxObjects) ||
      s.materials.size() > static_cast<size_t>(render::kMaxMaterials))
    fail("accepted too many lights, objects or materials");
  for (const render::Material& m : s.materials)
    if (m.n < fmt::kNMin || m.n > fmt::kNMax) fail("accepted n", std::to_string(m.n));
  for (const render::Object& o : s.objects)
    if (o.type == render::Object::Type::kMesh
            ? o.mesh < 0 || o.mesh >= static_cast<int>(s.meshes.size())
            : o.material < 0 || o.material >= static_cast<int>(s.materials.size()))
      fail("object material index");

  s.width = std::min(s.width, kSide);
  s.height = std::min(s.height, kSide);
  std::vector<int32_t> thresholds;
  for (const render::Material& m : s.materials)
    thresholds.push_back(render::zero_threshold(image().words[m.n], image().format.frac_bits));

  // As brdf-render: cos of the lit fragments only with culling, of all without.
  const render::Casting culled = render::cast(s, false, 1);
  const render::Casting all = render::cast(s, true, 1);
  for (const auto& [c, every] : {std::pair{&culled, false}, std::pair{&all, true}})
    if (const std::string why = casting_fault(s, *c, every); !why.empty()) fail(why.c_str());
  if (culled.fragments.size() != all.fragments.size()) fail("fragment count depends on culling");

  const render::Selection sel_c = render::select_fragments(s, culled, false, true, thresholds);
  const render::Selection sel_a = render::select_fragments(s, all, false, false, thresholds);
  // Without culling only the fragments of materials without a specular term stay out.
  int64_t no_term = 0;
  for (const render::Fragment& f : all.fragments) no_term += !s.materials[f.material].specular_term;
  if (sel_a.no_specular != no_term ||
      sel_a.samples.size() + static_cast<size_t>(no_term) != all.fragments.size())
    fail("no culling, yet fragments dropped");
  const render::EngineRun run_c = render::run_golden(sel_c.samples, image());
  const render::EngineRun run_a = render::run_golden(sel_a.samples, image());
  if (run_c.spec.size() != sel_c.samples.size() || run_a.spec.size() != sel_a.samples.size())
    fail("golden engine result count");
  for (const render::Sample& smp : sel_a.samples)
    if (smp.n < static_cast<uint32_t>(fmt::kNMin) || smp.n > static_cast<uint32_t>(fmt::kNMax) ||
        smp.cos_bits >> fmt::kCosBits != 0)
      fail("sample outside the block's inputs");

  size_t k = 0, ka = 0;  // walk sel_c.fragment_of and sel_a.fragment_of, ascending
  for (size_t fi = 0; fi < all.fragments.size(); ++fi) {
    while (k < sel_c.fragment_of.size() && sel_c.fragment_of[k] < fi) ++k;
    while (ka < sel_a.fragment_of.size() && sel_a.fragment_of[ka] < fi) ++ka;
    const bool selected = k < sel_c.fragment_of.size() && sel_c.fragment_of[k] == fi;
    const bool sent = ka < sel_a.fragment_of.size() && sel_a.fragment_of[ka] == fi;
    if (!all.fragments[fi].lit) {
      if (selected) fail("culling kept a fragment that is not lit");
      continue;
    }
    const uint32_t with_cull = selected ? run_c.spec[k] : 0;
    const uint32_t without = sent ? run_a.spec[ka] : 0;
    if (with_cull != without)
      fail("culling changed a specular code at fragment", std::to_string(fi));
    if (without > static_cast<uint32_t>(fmt::kOutOne)) fail("spec above 1.0");
  }
  return 0;
}
