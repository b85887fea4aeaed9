// Unit tests of the renderer's parts that need no simulator: the scene
// parser, ray casting, the zero thresholds and the fragment selection.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"
#include "cull.h"
#include "engines.h"
#include "image.h"
#include "scene.h"
#include "trace.h"

namespace br = brdf::render;

namespace {

// The hand-checked 2x2 scene of tests/tiny.json: the bottom row sees the
// floor, the top row nothing; light 0 lights the floor, light 1 is below it,
// the sphere (above the camera, out of view) shadows light 2, and light 3
// gives a negative Phong cos.
const char* kTiny = R"({
  "image": {"width": 2, "height": 2},
  "camera": {"position": [0, 1, 0], "look_at": [0, 1, -1], "up": [0, 1, 0], "fov_deg": 90},
  "lights": [
    {"type": "directional", "direction": [0, -1, 0], "color": [1, 1, 1]},
    {"type": "directional", "direction": [0, 1, 0], "color": [1, 1, 1]},
    {"type": "point", "position": [0, 4, 2], "color": [1, 1, 1]},
    {"type": "directional", "direction": [0, -0.5, -1], "color": [1, 1, 1]}
  ],
  "materials": {
    "matte": {"diffuse": [0.5, 0.5, 0.5], "specular": [0.5, 0.5, 0.5], "n": 1, "model": "phong"}
  },
  "objects": [
    {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "matte"},
    {"type": "sphere", "center": [0, 2, 0], "radius": 0.8, "material": "matte"}
  ]
})";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  const br::ParsedScene p = br::parse_scene(text, "s.json");
  REQUIRE(!p.scene);
  return p.error;
}

}  // namespace

TEST_CASE("the tiny scene parses to what it says") {
  const br::ParsedScene p = br::parse_scene(kTiny, "tiny.json");
  REQUIRE(p.error.empty());
  const br::Scene& s = *p.scene;
  CHECK(s.width == 2);
  CHECK(s.height == 2);
  CHECK(s.camera.fov_deg == 90.0);
  REQUIRE(s.lights.size() == 4);
  CHECK(s.lights[2].type == br::Light::Type::kPoint);
  CHECK(s.lights[2].position == brdf::Vec3{0, 4, 2});
  REQUIRE(s.materials.size() == 1);
  CHECK(s.materials[0].name == "matte");
  CHECK(s.materials[0].n == 1);
  CHECK(s.materials[0].model == br::CosModel::kPhong);
  REQUIRE(s.objects.size() == 2);
  CHECK(s.objects[1].radius == 0.8);
  CHECK(s.ambient == br::kDefaultAmbient);
  CHECK(s.background == br::kDefaultBackground);
}

TEST_CASE("parse errors name the file and the field") {
  // kTiny with `from` replaced by `to`, and the error it gives.
  const struct {
    const char* from;
    const char* to;
    const char* error;
  } cases[] = {
      {"\"n\": 1", "\"n\": 1001",
       "s.json: materials.matte.n: expected an integer 1..1000, got 1001"},
      {"\"n\": 1", "\"n\": 1.5",
       "s.json: materials.matte.n: expected an integer, got a number 1.5"},
      {"\"radius\": 0.8", "\"radius\": -1",
       "s.json: objects[1].radius: expected a length in (0, 1e6], got -1"},
      {"\"fov_deg\": 90", "\"fov_deg\": 90, \"zoom\": 2",
       "s.json: camera.zoom: unknown key (expected position, look_at, up, fov_deg)"},
      {"\"fov_deg\": 90", "\"fov_deg\": 90, \"fov_deg\": 80",
       "s.json: camera.fov_deg: duplicate key"},
      {", \"fov_deg\": 90", "", "s.json: camera.fov_deg: missing (required)"},
      {"\"material\": \"matte\"}\n", "\"material\": \"glass\"}\n",
       "s.json: objects[1].material: unknown material \"glass\""},
      {"\"model\": \"phong\"", "\"model\": \"ward\"",
       "s.json: materials.matte.model: expected \"phong\" or \"blinn\", got \"ward\""},
      {"\"normal\": [0, 1, 0]", "\"normal\": [0, 0, 0]",
       "s.json: objects[0].normal: expected a non-zero vector"},
      {"\"width\": 2", "\"width\": 0",
       "s.json: image.width: expected a width of 1..4096 pixels, got 0"},
      {"[0, 4, 2]", "[0, 4, 1e999]",
       "s.json: lights[2].position[2]: malformed JSON: number overflow parsing '1e999' (NaN and "
       "Inf are not numbers)"},
  };
  for (const auto& c : cases) {
    INFO(c.from << " -> " << c.to);
    CHECK(error_of(replaced(kTiny, c.from, c.to)) == c.error);
  }
  // A syntax error is placed by the path the parser had reached.
  const std::string nan = error_of(replaced(kTiny, "\"radius\": 0.8", "\"radius\": NaN"));
  CHECK(nan.rfind("s.json: objects[1].radius: malformed JSON: parse error at line 15, column ",
                  0) == 0);
  CHECK(error_of(replaced(kTiny, "[1, 1, 1]}\n  ],", "[1, 1, 1]}\n  ")) ==
        "s.json: lights[4]: malformed JSON: parse error at line 10, column 13: syntax error while "
        "parsing array - unexpected string literal; expected ']'");
  // Once a key's value is complete, an error before the next key is not
  // placed at it: here a missing comma after camera's object.
  CHECK(error_of(replaced(kTiny, "\"fov_deg\": 90},", "\"fov_deg\": 90}")) ==
        "s.json: malformed JSON: parse error at line 4, column 10: syntax error while parsing "
        "object - unexpected string literal; expected '}'");
}

TEST_CASE("a scene cut short anywhere is reported at its end, not at a key") {
  const std::string tiny = kTiny;
  const size_t close = tiny.rfind('}');
  for (size_t cut = 0; cut <= close; ++cut) {
    const std::string text = tiny.substr(0, cut);
    INFO("cut after " << cut << " bytes: ..." << text.substr(text.size() - std::min<size_t>(20, text.size())));
    const size_t line = text.empty() ? 1 : 1 + std::count(text.begin(), text.end() - 1, '\n');
    CHECK(error_of(text) == "s.json: line " + std::to_string(line) +
                                ": malformed JSON: unexpected end of input " +
                                (cut == 0 ? "(an empty file)" : "(cut short: a value is not complete)"));
  }
}

TEST_CASE("each zero threshold c0 is the last code the golden datapath maps to 0") {
  const std::vector<uint32_t> table = brdf::prom_table();
  const int frac = brdf::fmt::kAFracDefault;
  CHECK(br::zero_threshold(table[1], frac) == 0);  // n = 1 passes cos through
  for (int n = brdf::fmt::kNMin; n <= brdf::fmt::kNMax; ++n) {
    const int32_t c0 = br::zero_threshold(table[n], frac);
    REQUIRE(c0 >= 0);
    REQUIRE(c0 < brdf::fmt::kCosOne);
    REQUIRE(brdf::fixed::spec(table[n], static_cast<uint32_t>(c0 + 1), frac) > 0);
    // Every code below, not only c0 itself: the cull relies on it.
    for (int32_t c = 0; c <= c0; ++c)
      if (brdf::fixed::spec(table[n], static_cast<uint32_t>(c), frac) != 0)
        FAIL("n " << n << " c " << c << " gives " << brdf::fixed::spec(table[n], c, frac));
  }
}

TEST_CASE("cos is quantized to the nearest SQ1.16 code") {
  CHECK(br::quantize_cos(1.0) == 65536u);
  CHECK(br::quantize_cos(0.0) == 0u);
  CHECK(br::cos_code(br::quantize_cos(-1.0)) == -65536);
  CHECK(br::quantize_cos(-1.0) == ((1u << brdf::fmt::kCosBits) - 65536u));
  CHECK(br::quantize_cos(0.4 / 65536) == 0u);
  CHECK(br::quantize_cos(0.6 / 65536) == 1u);
  CHECK(br::cos_code(br::quantize_cos(-0.6 / 65536)) == -1);
}

TEST_CASE("ray casting of the tiny scene gives the hand-checked fragments") {
  const br::Scene s = *br::parse_scene(kTiny, "tiny.json").scene;
  for (int threads : {1, 2}) {
    const br::Casting c = br::cast(s, false, threads);
    CHECK(c.pixel_material == std::vector<int32_t>{-1, -1, 0, 0});
    CHECK(c.pixels_hit == 2);
    REQUIRE(c.fragments.size() == 8);
    CHECK(c.back_facing == 2);
    CHECK(c.shadowed == 2);
    CHECK(c.cos_phong == 4);  // only the lit fragments
    CHECK(c.cos_blinn == 0);
    for (int p = 0; p < 2; ++p) {
      const br::Fragment* f = &c.fragments[4 * p];
      CHECK(f[0].pixel == 2u + p);
      CHECK(f[0].lit);
      CHECK(f[1].faces_light == false);
      CHECK(f[2].faces_light);
      CHECK(f[2].lit == false);
      CHECK(f[3].lit);
      // L = N: the Phong cos is N.V = 0.5 / |(0.5, 0.5, 1)|.
      CHECK(f[0].n_dot_l == Approx(1.0));
      CHECK(f[0].cos == Approx(0.5 / std::sqrt(1.5)));
      CHECK(f[3].cos < 0.0);
    }
    const br::Selection sel = br::select_fragments(s, c, false, true, {0});
    CHECK(sel.fragment_of == std::vector<uint32_t>{0, 4});
    CHECK(sel.below_threshold == 2);
    REQUIRE(sel.samples.size() == 2);
    CHECK(sel.samples[0].n == 1u);
    CHECK(sel.samples[0].cos_bits == 26755u);  // round(0.408248 * 65536)
    // Without culling every fragment goes, and cos is computed for each.
    const br::Casting all = br::cast(s, true, threads);
    CHECK(all.cos_phong == 8);
    CHECK(br::select_fragments(s, all, false, false, {0}).samples.size() == 8);
  }
}

TEST_CASE("the sRGB encoding and the heat scale have exact end points") {
  CHECK(br::srgb8(0.0) == 0);
  CHECK(br::srgb8(1.0) == 255);
  CHECK(br::srgb8(2.0) == 255);
  CHECK(br::srgb8(0.5) == 188);
  CHECK(br::heat_color(0.0) == std::array<uint8_t, 3>{0, 0, 0});
  CHECK(br::heat_color(0.5) == std::array<uint8_t, 3>{255, 0, 0});
  CHECK(br::heat_color(1.0) == std::array<uint8_t, 3>{255, 255, 255});
}
