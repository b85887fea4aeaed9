// The renderer: scene -> ray casting -> the fragments that need the block ->
// the chosen engine -> shading -> PNG, with a report of what each stage cost.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cull.h"
#include "engines.h"
#include "scene.h"
#include "trace.h"

namespace brdf::render {

enum class Engine { kExact, kGolden, kSystemc, kRtl, kAll };
const char* engine_name(Engine e);
std::optional<Engine> parse_engine(const std::string& name);

// A test-only fault: bit 0 of one engine's result for one fragment flipped
// in the renderer's adapter (the engines themselves are untouched).
struct Fault {
  Engine engine;  // golden, systemc or rtl
  int x, y, light;
  std::string text;  // as given, for messages
};
// "ENGINE:X:Y:LIGHT"; empty on success, else what was expected.
std::string parse_fault(const std::string& text, Fault& out);

struct Options {
  std::string scene;
  Engine engine = Engine::kGolden;
  std::string output;   // PNG; empty: the scene's base name + ".png"
  std::string heatmap;  // PNG of |spec - cos^n|, or empty
  std::string wave;     // VCD of the SystemC engine's ports, or empty
  bool cull = true;
  int width = 0, height = 0;  // overrides of the scene's image size when > 0
  int threads = 1;            // for ray casting
  // Test only: added to every material's c0, so that culling drops
  // fragments the block does not give 0 (proves the identity check bites).
  int test_cull_offset = 0;
  std::vector<Fault> faults;
  // The configuration the bit-exact engines model (docs/render.md): the
  // block with squarings k (-1: not given, the paper's k = 0), a user's
  // PROM image, or a pow unit.
  int squarings = -1;
  std::string prom;
  std::string pow;
};

// Renders as the options say and prints the report on stdout. Returns the
// exit code: 0 done, 1 the engines differ or one misbehaved (stderr says
// where), 2 bad input (one line on stderr; nothing written).
int render(const Options& options);

}  // namespace brdf::render
