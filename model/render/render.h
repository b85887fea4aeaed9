// The renderer: scene -> ray casting -> the fragments that need the block ->
// the chosen engine -> shading -> PNG, with a report of what each stage cost.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cull.h"
#include "engines.h"
#include "image.h"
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
  // PROM image, a pow unit, or the segmented quadratic.
  int squarings = -1;
  std::string prom;
  std::string pow;
  bool seg = false;
  // The contact sheet (sheet.h): the exact image and one per configuration
  // named here, with a CSV of the same figures when csv is not empty.
  std::vector<std::string> compare;
  std::string csv;
};

// Renders as the options say and prints the report on stdout. Returns the
// exit code: 0 done, 1 the engines differ or one misbehaved (stderr says
// where), 2 bad input (one line on stderr; nothing written).
int render(const Options& options);

// Bad input: the line on stderr after the program's name; exit code 2.
int bad_input(const std::string& line);

// For the sheet, which casts a scene once and renders it through several
// configurations. The scene of the options, parsed and checked with their
// overrides; "" or the bad-input line.
std::string load_request(const Options& opt, Scene& scene, std::vector<std::string>& warnings);
// The scene's warnings (an MTL's Ns clamped) on stderr, one line each: once
// every input is known good, so that bad input stays one line.
void print_warnings(const std::vector<std::string>& warnings);
// One frame of the casting through the options' engine (exact, golden or
// rtl) under config (ignored by exact), with its heat map.
struct Frame {
  Image8 img, heat;
  std::vector<double> spec;  // per fragment, as shading used it
  double worst = 0.0, mean = 0.0;  // |spec - cos^n| over the lit fragments
  int64_t evaluated = 0;           // fragments the engine saw
  std::string error;               // the engine misbehaved (printed)
};
Frame render_frame(const Options& opt, const BlockConfig& config, const Scene& scene,
                   const Casting& casting);

}  // namespace brdf::render
