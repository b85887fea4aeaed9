#include "render.h"


#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <thread>
#include <utility>

#include "brdf/fields.h"
#include "brdf/fixed.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/shading.h"
#include "brdf/stopwatch.h"
#include "brdf/temp_files.h"
#include "image.h"
#include "sheet.h"

namespace brdf::render {
namespace {

constexpr const char* kProg = "brdf-render";

using Clock = std::chrono::steady_clock;
bool bit_exact(Engine e) { return e != Engine::kExact; }
// Whether engine e runs for these options: all is every bit-exact engine
// the configuration has (a pow unit and the segmented quadratic have no
// SystemC engine here).
bool has_systemc(const Options& opt) { return opt.pow.empty() && !opt.seg; }
bool runs(const Options& opt, Engine e) {
  if (e == Engine::kSystemc && !has_systemc(opt)) return false;
  return opt.engine == e || (opt.engine == Engine::kAll && e != Engine::kExact);
}

std::string base_name_png(const std::string& path) {
  const size_t slash = path.rfind('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name + ".png";
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The index of the fragment of (pixel, light), or -1.
int64_t find_fragment(const std::vector<Fragment>& fragments, uint32_t pixel, int light) {
  const auto it =
      std::lower_bound(fragments.begin(), fragments.end(), std::make_pair(pixel, light),
                       [](const Fragment& f, const std::pair<uint32_t, int>& key) {
                         return std::make_pair(f.pixel, static_cast<int>(f.light)) < key;
                       });
  if (it == fragments.end() || it->pixel != pixel || it->light != light) return -1;
  return it - fragments.begin();
}

struct Stage {
  std::string name;
  double seconds;
};

std::string stages_line(const std::vector<Stage>& stages, double total) {
  std::string s = "time:";
  char buf[96];
  for (const Stage& st : stages) {
    std::snprintf(buf, sizeof buf, " %s %.3f s,", st.name.c_str(), st.seconds);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, " total %.3f s", total);
  return s + buf;
}

// What is wrong with the request for this scene ("" if nothing), checked
// before any work so that bad input costs nothing and writes nothing; the
// size override is applied to the scene.
std::string check_request(const Options& opt, Scene& scene) {
  if (opt.width > 0 || opt.height > 0) {
    if (const std::string why = check_image_size(opt.width, opt.height, scene.lights.size());
        !why.empty())
      return "--size " + std::to_string(opt.width) + "x" + std::to_string(opt.height) + ": " + why;
    scene.width = opt.width;
    scene.height = opt.height;
  }
  for (const Fault& f : opt.faults) {
    if (!runs(opt, f.engine))
      return "--fault " + f.text + ": engine " + engine_name(f.engine) +
             " does not run with --engine " + engine_name(opt.engine) +
             (opt.pow.empty() ? "" : " --pow " + opt.pow) + (opt.seg ? " --seg" : "");
    if (f.x >= scene.width || f.y >= scene.height)
      return "--fault " + f.text + ": pixel outside the " + std::to_string(scene.width) + "x" +
             std::to_string(scene.height) + " image";
    if (f.light >= static_cast<int>(scene.lights.size()))
      return "--fault " + f.text + ": the scene has " + std::to_string(scene.lights.size()) +
             " lights";
  }
  if (opt.engine == Engine::kSystemc && !has_systemc(opt))
    return opt.seg ? std::string("--engine systemc: no SystemC engine for the segmented quadratic "
                                 "(--seg); expected golden, rtl or all")
                   : "--engine systemc: the pow units have no SystemC model (--pow " + opt.pow +
                         "); expected golden, rtl or all";
  if (!opt.wave.empty()) {
    if (!runs(opt, Engine::kSystemc))
      return "--wave " + opt.wave +
             ": only the systemc engine writes waveforms (--engine systemc or all)";
    if (!ends_with(opt.wave, ".vcd") || opt.wave.size() <= 4)
      return "--wave " + opt.wave + ": expected a file name ending in .vcd";
  }
  if (!opt.heatmap.empty() && opt.engine == Engine::kExact)
    return "--heatmap " + opt.heatmap +
           ": the error against exact needs a bit-exact engine (golden, systemc, rtl or all)";
  return "";
}

// The configuration every bit-exact engine models and each material's c0
// (the lowest code, below every other, where culling is off); "" or what
// is wrong with the options or the image.
std::string load_block_config(const Options& opt, const Scene& scene, BlockConfig& config,
                              std::vector<int32_t>& thresholds) {
  thresholds.assign(scene.materials.size(), 0);
  if (const std::string why = load_config(opt.prom, opt.squarings, opt.pow, opt.seg, config); !why.empty())
    return why;
  thresholds = material_thresholds(config, scene, opt.test_cull_offset);
  return "";
}

using FaultSamples = std::vector<std::pair<Engine, size_t>>;

// Faults name fragments; each must be one the engine sees. "" or why not.
std::string find_fault_samples(const Options& opt, const Scene& scene, const Casting& casting,
                               const Selection& sel, FaultSamples& out) {
  for (const Fault& f : opt.faults) {
    const uint32_t pixel = static_cast<uint32_t>(f.y) * scene.width + f.x;
    const int64_t fi = find_fragment(casting.fragments, pixel, f.light);
    const auto it = fi < 0 ? sel.fragment_of.end()
                           : std::lower_bound(sel.fragment_of.begin(), sel.fragment_of.end(),
                                              static_cast<uint32_t>(fi));
    if (it == sel.fragment_of.end() || *it != static_cast<uint32_t>(fi))
      return "--fault " + f.text + ": that fragment does not go to the engine (" +
             (fi < 0 ? "the pixel hits nothing" : "culled") + ")";
    out.emplace_back(f.engine, it - sel.fragment_of.begin());
  }
  return "";
}

bool simulating(Engine e) {
  return e == Engine::kSystemc || e == Engine::kRtl || e == Engine::kAll;
}

// What the configuration is, for the report.
std::string config_kind(const BlockConfig& c) {
  const std::string latency = ", latency " + std::to_string(c.latency());
  if (c.pow) return std::string("pow unit ") + c.pow_config.id + latency;
  if (c.seg) return std::string("segmented quadratic ") + c.name + latency + ", PROM " + c.seg_table.path;
  return "block, squarings " + std::to_string(c.squarings) + latency + ", PROM " + c.prom_path;
}

// The scene, the casting and the culling, before the engines run.
void print_scene(const Options& opt, const BlockConfig& config, const Scene& scene,
                 const Casting& casting, const Selection& sel,
                 const std::vector<int32_t>& thresholds) {
  const int64_t total = static_cast<int64_t>(casting.fragments.size());
  const int64_t evaluated = static_cast<int64_t>(sel.samples.size());
  const char* what = simulating(opt.engine) ? "simulated" : "evaluated";
  const int64_t pixels = int64_t{scene.width} * scene.height;
  std::printf(
      "%s: scene %s, %dx%d, lights %zu, materials %zu, objects %zu, engine %s, configuration %s "
      "(%s), culling %s\n",
      kProg, opt.scene.c_str(), scene.width, scene.height, scene.lights.size(),
      scene.materials.size(), scene.objects.size(), engine_name(opt.engine), config.name.c_str(),
      config_kind(config).c_str(), opt.cull ? "on" : "off");
  if (!scene.meshes.empty()) {
    size_t triangles = 0;
    for (const Mesh& m : scene.meshes) triangles += m.triangles();
    std::printf("meshes %zu: triangles %zu\n", scene.meshes.size(), triangles);
  }
  std::printf("pixels %" PRId64 ": hit %" PRId64 ", missed %" PRId64 "\n", pixels,
              casting.pixels_hit, pixels - casting.pixels_hit);
  if (opt.cull)
    std::printf("fragments %" PRId64 ": %s %" PRId64 ", skipped %" PRId64 " (back-facing %" PRId64
                ", shadowed %" PRId64 ", below threshold %" PRId64 ", no specular term %" PRId64
                ")\n",
                total, what, evaluated, total - evaluated, casting.back_facing, casting.shadowed,
                sel.below_threshold, sel.no_specular);
  else
    std::printf("fragments %" PRId64 ": %s %" PRId64 ", skipped %" PRId64
                " (no culling; back-facing %" PRId64 ", shadowed %" PRId64
                ", no specular term %" PRId64 ")\n",
                total, what, evaluated, sel.no_specular, casting.back_facing, casting.shadowed,
                sel.no_specular);
  std::printf("cos evaluations: phong %" PRId64 ", blinn %" PRId64 "\n", casting.cos_phong,
              casting.cos_blinn);
  if (bit_exact(opt.engine) && !config.monotonic) {
    std::printf(
        "zero thresholds: none (spec is not proven monotonic in cos for this image: every lit "
        "fragment is simulated)\n");
  } else if (bit_exact(opt.engine)) {
    std::string line = "zero thresholds c0 (largest cos code with spec 0):";
    for (size_t m = 0; m < scene.materials.size(); ++m) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %s n %d c0 %d (%.5f)", m ? "," : "",
                    scene.materials[m].name.c_str(), scene.materials[m].n, thresholds[m],
                    static_cast<double>(thresholds[m]) / fmt::kCosOne);
      line += buf;
    }
    std::printf("%s\n", line.c_str());
  }
  std::fflush(stdout);
}

// The SystemC engine's VCD under its temporary name until the images are
// written, so that a run that fails writes neither; a run whose engines
// differ keeps it.
class PendingWave {
 public:
  explicit PendingWave(std::string target) : target_(std::move(target)) {}
  PendingWave(const PendingWave&) = delete;
  PendingWave& operator=(const PendingWave&) = delete;
  ~PendingWave() {
    if (tmp_.empty()) return;
    std::remove(tmp_.c_str());
    temp_files::remove(tmp_);
  }
  void set(const std::string& tmp) { tmp_ = tmp; }
  // Into place; "" or why not.
  std::string publish() {
    if (tmp_.empty()) return {};
    std::string tmp;
    tmp.swap(tmp_);
    std::string why;
    if (std::rename(tmp.c_str(), target_.c_str()) != 0) {
      why = target_ + ": cannot rename " + tmp + " into place: " + std::strerror(errno);
      std::remove(tmp.c_str());
    }
    temp_files::remove(tmp);
    return why;
  }

 private:
  std::string target_, tmp_;
};

// The engines' results: the bit-exact one whose codes are shaded, or the
// exact engine's values.
struct Engines {
  EngineRun golden, systemc, rtl;
  const EngineRun* chosen = nullptr;
  std::vector<double> exact;

  EngineRun& of(Engine e) {
    return e == Engine::kGolden ? golden : e == Engine::kSystemc ? systemc : rtl;
  }
};

// With --engine all: the first sample on which the engines differ,
// reported; false if they agree on all.
bool engines_differ(const Options& opt, const Scene& scene, const Casting& casting,
                    const Selection& sel, const Engines& en) {
  const bool with_systemc = runs(opt, Engine::kSystemc);
  for (size_t i = 0; i < sel.samples.size(); ++i) {
    const uint32_t g = en.golden.spec[i], r = en.rtl.spec[i];
    const uint32_t sc = with_systemc ? en.systemc.spec[i] : g;
    if (g == sc && g == r) continue;
    const Fragment& f = casting.fragments[sel.fragment_of[i]];
    const uint32_t bits = sel.samples[i].cos_bits;
    // The odd one out, when two agree.
    const char* who = !with_systemc ? "golden and rtl differ"
                      : g == sc     ? "rtl differs"
                      : g == r      ? "systemc differs"
                      : sc == r     ? "golden differs"
                                    : "all three differ";
    char codes[96];
    if (with_systemc)
      std::snprintf(codes, sizeof codes, "golden %u, systemc %u, rtl %u", g, sc, r);
    else
      std::snprintf(codes, sizeof codes, "golden %u, rtl %u", g, r);
    std::fprintf(stderr,
                 "%s: engines differ at pixel (%u, %u) light %u (%s; simulated fragment %zu "
                 "(from 0) of %zu, material %s, n %u, cos code %d = %.6f): %s\n",
                 kProg, f.pixel % scene.width, f.pixel / scene.width, f.light, who, i,
                 sel.samples.size(), scene.materials[f.material].name.c_str(), sel.samples[i].n,
                 cos_code(bits), static_cast<double>(cos_code(bits)) / fmt::kCosOne, codes);
    return true;
  }
  return false;
}

// Runs the chosen engines on the selected samples, faults applied; 0, or 1
// when an engine fails or they differ (reported, the waveform kept).
int run_engines(const Options& opt, const Scene& scene, const Casting& casting,
                const Selection& sel, const BlockConfig& config, const FaultSamples& faults,
                PendingWave& wave, Engines& en, std::vector<Stage>& stages) {
  const auto t_sim = Clock::now();
  if (opt.engine == Engine::kExact) {
    const auto t0 = Clock::now();
    en.exact.resize(sel.samples.size());
    for (size_t i = 0; i < sel.samples.size(); ++i)
      en.exact[i] = ideal_spec(casting.fragments[sel.fragment_of[i]].cos, sel.samples[i].n);
    stages.push_back({"exact", brdf::seconds_since(t0)});
    return 0;
  }
  if (sel.samples.empty()) {
    // Nothing can change the image: no engine runs, no kernel starts.
    en.chosen = &en.golden;
    stages.push_back({"engines (not run)", 0.0});
    return 0;
  }
  if (runs(opt, Engine::kGolden)) en.golden = run_golden(sel.samples, config);
  // SystemC on this thread (its kernel is global), the RTL beside it.
  std::thread rtl_thread;
  if (runs(opt, Engine::kRtl))
    rtl_thread = std::thread([&] { en.rtl = run_rtl(sel.samples, config); });
  if (runs(opt, Engine::kSystemc)) en.systemc = run_systemc(sel.samples, config.image, opt.wave);
  wave.set(en.systemc.wave_tmp);
  if (rtl_thread.joinable()) rtl_thread.join();
  for (Engine e : {Engine::kGolden, Engine::kSystemc, Engine::kRtl}) {
    if (!runs(opt, e)) continue;
    const EngineRun& r = en.of(e);
    stages.push_back({engine_name(e), r.seconds});
    if (!r.error.empty()) {
      std::fprintf(stderr, "%s: %s\n", kProg, r.error.c_str());
      wave.publish();
      return 1;
    }
  }
  if (simulating(opt.engine)) stages.push_back({"simulation (wall)", brdf::seconds_since(t_sim)});
  for (const auto& [e, i] : faults) en.of(e).spec[i] ^= 1u;
  if (opt.engine == Engine::kAll && engines_differ(opt, scene, casting, sel, en)) {
    wave.publish();
    return 1;
  }
  en.chosen = opt.engine == Engine::kSystemc ? &en.systemc
              : opt.engine == Engine::kRtl   ? &en.rtl
                                             : &en.golden;
  return 0;
}

// The shaded image, the heat map and the specular term's error against
// cos^n.
struct Shading {
  std::vector<double> spec;         // per fragment, as shading used it
  std::vector<uint32_t> spec_code;  // the same as codes (bit-exact engines)
  Image8 img, heat;
  double worst = 0.0, error_sum = 0.0;
  int64_t lit = 0;
  int64_t worst_fragment = -1;
};

// Each fragment's specular term, from the engine's results.
void fill_spec(const Options& opt, const Casting& casting, const Selection& sel, const Engines& en,
               Shading& s) {
  const auto& frags = casting.fragments;
  s.spec.assign(frags.size(), 0.0);
  s.spec_code.assign(bit_exact(opt.engine) ? frags.size() : 0, 0);
  for (size_t i = 0; i < sel.samples.size(); ++i) {
    const uint32_t fi = sel.fragment_of[i];
    if (!frags[fi].lit) continue;  // without culling the engine saw it; shading ignores it
    if (en.chosen) {
      s.spec_code[fi] = en.chosen->spec[i];
      s.spec[fi] = static_cast<double>(en.chosen->spec[i]) / fmt::kOutOne;
    } else {
      s.spec[fi] = en.exact[i];
    }
  }
}

// Shading in double, and the error of the specular term against cos^n.
Shading shade(const Options& opt, const Scene& scene, const Casting& casting, const Selection& sel,
              const Engines& en) {
  Shading s;
  fill_spec(opt, casting, sel, en, s);
  const auto& frags = casting.fragments;
  const int64_t pixels = int64_t{scene.width} * scene.height;
  s.img = Image8{scene.width, scene.height, std::vector<uint8_t>(static_cast<size_t>(pixels) * 3)};
  s.heat = Image8{scene.width, scene.height, {}};
  std::vector<double> pixel_error(bit_exact(opt.engine) ? pixels : 0, 0.0);
  size_t fi = 0;
  for (int64_t p = 0; p < pixels; ++p) {
    const int32_t mi = casting.pixel_material[p];
    Rgb c = scene.background;
    if (mi >= 0) {
      const Material& m = scene.materials[mi];
      for (int k = 0; k < 3; ++k) c[k] = scene.ambient[k] * m.diffuse[k];
      for (; fi < frags.size() && frags[fi].pixel == p; ++fi) {
        const Fragment& f = frags[fi];
        if (!f.lit) continue;
        const Light& l = scene.lights[f.light];
        for (int k = 0; k < 3; ++k)
          c[k] += l.color[k] * (m.diffuse[k] * f.n_dot_l + m.specular[k] * s.spec[fi]);
        if (pixel_error.empty() || !m.specular_term) continue;
        const double err = std::fabs(s.spec[fi] - ideal_spec(f.cos, m.n));
        ++s.lit;
        s.error_sum += err;
        pixel_error[p] = std::max(pixel_error[p], err);
        if (err > s.worst || s.worst_fragment < 0)
          s.worst = err, s.worst_fragment = static_cast<int64_t>(fi);
      }
    }
    for (int k = 0; k < 3; ++k) s.img.rgb[3 * p + k] = srgb8(c[k]);
  }
  if (!opt.heatmap.empty()) {
    s.heat.rgb.resize(static_cast<size_t>(pixels) * 3);
    for (int64_t p = 0; p < pixels; ++p) {
      // Pixels that hit nothing are grey, apart from the scale's black.
      const std::array<uint8_t, 3> col =
          casting.pixel_material[p] < 0
              ? std::array<uint8_t, 3>{64, 64, 64}
              : heat_color(s.worst > 0.0 ? pixel_error[p] / s.worst : 0.0);
      std::copy(col.begin(), col.end(), s.heat.rgb.begin() + 3 * p);
    }
  }
  return s;
}

// The digest of the specular term of every fragment as shading used it:
// equal digests mean equal inputs to the image, bit for bit.
std::string spec_digest(const Shading& s) {
  std::string bytes;
  if (!s.spec_code.empty()) {
    bytes.resize(s.spec_code.size() * 4);
    for (size_t i = 0; i < s.spec_code.size(); ++i)
      for (int b = 0; b < 4; ++b) bytes[4 * i + b] = static_cast<char>(s.spec_code[i] >> 8 * b);
  } else {
    bytes.assign(reinterpret_cast<const char*>(s.spec.data()), s.spec.size() * sizeof(double));
  }
  return sha256_hex(bytes);
}

// The image and the heat map at once, then the waveform, into place; ""
// or why not.
std::string write_images(const Options& opt, const std::string& output, const Shading& s,
                         PendingWave& wave) {
  std::string png_error;
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(output, encode_png(s.img, png_error));
  if (!opt.heatmap.empty()) files.emplace_back(opt.heatmap, encode_png(s.heat, png_error));
  if (!png_error.empty()) return output + ": " + png_error;
  if (const std::string why = write_files_atomically(files); !why.empty()) return why;
  return wave.publish();
}

// The cycles simulated, the engines' agreement and the error, after the
// images are written.
void print_results(const Options& opt, const Scene& scene, const Casting& casting,
                   const Selection& sel, const Engines& en, const Shading& s) {
  const int64_t evaluated = static_cast<int64_t>(sel.samples.size());
  if (simulating(opt.engine)) {
    if (evaluated == 0)
      std::printf("cycles: 0 (no fragment needs the block: nothing simulated)\n");
    else if (opt.engine == Engine::kAll && runs(opt, Engine::kSystemc))
      std::printf("cycles: systemc %" PRIu64 ", rtl %" PRIu64 "\n", en.systemc.cycles,
                  en.rtl.cycles);
    else if (opt.engine == Engine::kAll)
      std::printf("cycles: rtl %" PRIu64 "\n", en.rtl.cycles);
    else
      std::printf("cycles: %s %" PRIu64 "\n", engine_name(opt.engine),
                  opt.engine == Engine::kSystemc ? en.systemc.cycles : en.rtl.cycles);
  }
  if (opt.engine == Engine::kAll && evaluated > 0)
    std::printf("engines: %s agree on all %" PRId64 " simulated fragments\n",
                runs(opt, Engine::kSystemc) ? "golden, systemc and rtl" : "golden and rtl",
                evaluated);
  if (!bit_exact(opt.engine)) return;
  if (s.worst_fragment < 0) {
    std::printf("specular error against exact: no lit fragment\n");
    return;
  }
  const Fragment& w = casting.fragments[s.worst_fragment];
  const Material& m = scene.materials[w.material];
  std::printf(
      "specular error against exact: worst %.6g at pixel (%u, %u) light %u (material "
      "%s, n %d, cos %.6f, spec %.6f, cos^n %.6f), mean %.3g over %" PRId64 " lit fragments\n",
      s.worst, w.pixel % scene.width, w.pixel / scene.width, w.light, m.name.c_str(), m.n, w.cos,
      s.spec[s.worst_fragment], ideal_spec(w.cos, m.n), s.error_sum / static_cast<double>(s.lit),
      s.lit);
}

}  // namespace

namespace {

// In the order of Engine.
constexpr const char* kEngineNames[] = {"exact", "golden", "systemc", "rtl", "all"};
static_assert(std::size(kEngineNames) == static_cast<size_t>(Engine::kAll) + 1);

}  // namespace

const char* engine_name(Engine e) { return kEngineNames[static_cast<size_t>(e)]; }

std::optional<Engine> parse_engine(const std::string& name) {
  for (size_t i = 0; i < std::size(kEngineNames); ++i)
    if (name == kEngineNames[i]) return static_cast<Engine>(i);
  return std::nullopt;
}

std::string parse_fault(const std::string& text, Fault& out) {
  const std::vector<std::string> parts = brdf::cli::split_fields(text, ':');
  const std::string where = "--fault " + text + ": ";
  if (parts.size() != 4) return where + "expected ENGINE:X:Y:LIGHT";
  const auto e = parse_engine(parts[0]);
  if (!e || *e == Engine::kExact || *e == Engine::kAll)
    return where + "ENGINE: expected golden, systemc or rtl, got '" + parts[0] + "'";
  int v[3];
  const char* names[3] = {"X", "Y", "LIGHT"};
  for (int i = 0; i < 3; ++i) {
    const std::string& p = parts[i + 1];
    if (p.empty() || p.size() > 6 || p.find_first_not_of("0123456789") != std::string::npos)
      return where + names[i] + ": expected a non-negative integer, got '" + p + "'";
    v[i] = std::stoi(p);
  }
  out = Fault{*e, v[0], v[1], v[2], text};
  return {};
}

int bad_input(const std::string& line) {
  std::fprintf(stderr, "%s: %s\n", kProg, line.c_str());
  return 2;
}

std::string load_request(const Options& opt, Scene& scene, std::vector<std::string>& warnings) {
  ParsedScene parsed = load_scene(opt.scene);
  if (!parsed.scene) return parsed.error;
  scene = std::move(*parsed.scene);
  warnings = std::move(parsed.warnings);
  return check_request(opt, scene);
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "%s: warning: %s\n", kProg, w.c_str());
}

Frame render_frame(const Options& opt, const BlockConfig& config, const Scene& scene,
                   const Casting& casting) {
  Options o = opt;
  o.heatmap = "sheet";  // any name: shade() then colours the heat map
  Frame f;
  // The exact engine culls by cos > 0 alone: no thresholds.
  const std::vector<int32_t> thresholds =
      bit_exact(o.engine) ? material_thresholds(config, scene, o.test_cull_offset)
                          : std::vector<int32_t>(scene.materials.size(), 0);
  const Selection sel =
      select_fragments(scene, casting, o.engine == Engine::kExact, o.cull, thresholds);
  PendingWave wave("");
  Engines en;
  std::vector<Stage> stages;
  if (run_engines(o, scene, casting, sel, config, {}, wave, en, stages) != 0) {
    f.error = "the engines failed";
    return f;
  }
  Shading s = shade(o, scene, casting, sel, en);
  f.img = std::move(s.img);
  f.heat = std::move(s.heat);
  f.spec = std::move(s.spec);
  f.worst = s.worst;
  f.mean = s.lit > 0 ? s.error_sum / static_cast<double>(s.lit) : 0.0;
  f.evaluated = static_cast<int64_t>(sel.samples.size());
  return f;
}

int render(const Options& opt) {
  const auto t_start = Clock::now();
  std::vector<Stage> stages;

  // Parse and check everything before any work, so that bad input costs
  // nothing and writes nothing.
  auto t0 = Clock::now();
  if (!opt.compare.empty()) return render_sheet(opt);
  Scene scene;
  std::vector<std::string> warnings;
  if (const std::string why = load_request(opt, scene, warnings); !why.empty())
    return bad_input(why);
  const std::string output = opt.output.empty() ? base_name_png(opt.scene) : opt.output;
  if (const std::string why = check_writable({output, opt.heatmap, opt.wave}); !why.empty())
    return bad_input(why);
  stages.push_back({"parse", brdf::seconds_since(t0)});

  t0 = Clock::now();
  BlockConfig config;
  std::vector<int32_t> thresholds;
  if (const std::string why = load_block_config(opt, scene, config, thresholds); !why.empty())
    return bad_input(why);
  stages.push_back({"setup", brdf::seconds_since(t0)});

  t0 = Clock::now();
  const Casting casting = cast(scene, !opt.cull, opt.threads);
  stages.push_back({"ray casting", brdf::seconds_since(t0)});

  t0 = Clock::now();
  const Selection sel =
      select_fragments(scene, casting, opt.engine == Engine::kExact, opt.cull, thresholds);
  stages.push_back({"culling", brdf::seconds_since(t0)});

  FaultSamples faults;
  if (const std::string why = find_fault_samples(opt, scene, casting, sel, faults); !why.empty())
    return bad_input(why);
  print_warnings(warnings);
  print_scene(opt, config, scene, casting, sel, thresholds);

  PendingWave wave(opt.wave);
  Engines engines;
  if (const int rc = run_engines(opt, scene, casting, sel, config, faults, wave, engines, stages))
    return rc;

  t0 = Clock::now();
  const Shading shading = shade(opt, scene, casting, sel, engines);
  stages.push_back({"shading", brdf::seconds_since(t0)});
  const std::string digest = spec_digest(shading);

  t0 = Clock::now();
  if (const std::string why = write_images(opt, output, shading, wave); !why.empty())
    return bad_input(why);
  stages.push_back({"png", brdf::seconds_since(t0)});

  print_results(opt, scene, casting, sel, engines, shading);
  std::printf("spec digest: %s\n", digest.c_str());
  std::printf("%s\n", stages_line(stages, brdf::seconds_since(t_start)).c_str());
  std::printf("image: %s\n", output.c_str());
  if (!opt.heatmap.empty())
    std::printf(
        "heat map: %s, |spec - cos^n| from 0 (black) through blue, red, yellow to %.6f "
        "(white); grey: no object\n",
        opt.heatmap.c_str(), shading.worst);
  return 0;
}

}  // namespace brdf::render
