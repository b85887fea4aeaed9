#include "render.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <utility>

#include "brdf/fixed.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/shading.h"
#include "brdf/temp_files.h"
#include "image.h"

namespace brdf::render {
namespace {

constexpr const char* kProg = "brdf-render";

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool bit_exact(Engine e) { return e != Engine::kExact; }
bool runs(Engine chosen, Engine e) {
  return chosen == e || (chosen == Engine::kAll && e != Engine::kExact);
}

int bad_input(const std::string& line) {
  std::fprintf(stderr, "%s: %s\n", kProg, line.c_str());
  return 2;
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

}  // namespace

const char* engine_name(Engine e) {
  switch (e) {
    case Engine::kExact:
      return "exact";
    case Engine::kGolden:
      return "golden";
    case Engine::kSystemc:
      return "systemc";
    case Engine::kRtl:
      return "rtl";
    case Engine::kAll:
      return "all";
  }
  return "?";
}

std::optional<Engine> parse_engine(const std::string& name) {
  for (Engine e : {Engine::kExact, Engine::kGolden, Engine::kSystemc, Engine::kRtl, Engine::kAll})
    if (name == engine_name(e)) return e;
  return std::nullopt;
}

std::string parse_fault(const std::string& text, Fault& out) {
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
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

int render(const Options& opt) {
  const auto t_start = Clock::now();
  std::vector<Stage> stages;

  // Parse and check everything before any work, so that bad input costs
  // nothing and writes nothing.
  auto t0 = Clock::now();
  ParsedScene parsed = load_scene(opt.scene);
  if (!parsed.scene) return bad_input(parsed.error);
  Scene scene = std::move(*parsed.scene);
  if (opt.width > 0 || opt.height > 0) {
    if (const std::string why = check_image_size(opt.width, opt.height, scene.lights.size());
        !why.empty())
      return bad_input("--size " + std::to_string(opt.width) + "x" + std::to_string(opt.height) +
                       ": " + why);
    scene.width = opt.width;
    scene.height = opt.height;
  }
  for (const Fault& f : opt.faults) {
    if (!runs(opt.engine, f.engine))
      return bad_input("--fault " + f.text + ": engine " + engine_name(f.engine) +
                       " does not run with --engine " + engine_name(opt.engine));
    if (f.x >= scene.width || f.y >= scene.height)
      return bad_input("--fault " + f.text + ": pixel outside the " + std::to_string(scene.width) +
                       "x" + std::to_string(scene.height) + " image");
    if (f.light >= static_cast<int>(scene.lights.size()))
      return bad_input("--fault " + f.text + ": the scene has " +
                       std::to_string(scene.lights.size()) + " lights");
  }
  if (!opt.wave.empty()) {
    if (!runs(opt.engine, Engine::kSystemc))
      return bad_input("--wave " + opt.wave +
                       ": only the systemc engine writes waveforms (--engine systemc or all)");
    if (!ends_with(opt.wave, ".vcd") || opt.wave.size() <= 4)
      return bad_input("--wave " + opt.wave + ": expected a file name ending in .vcd");
    // The rename at the end would fail, after the images are in place.
    struct stat st {};
    if (::stat(opt.wave.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      return bad_input("--wave " + opt.wave + ": is a directory; expected a file name");
  }
  if (!opt.heatmap.empty() && opt.engine == Engine::kExact)
    return bad_input("--heatmap " + opt.heatmap +
                     ": the error against exact needs a bit-exact engine (golden, systemc, rtl "
                     "or all)");
  const std::string output = opt.output.empty() ? base_name_png(opt.scene) : opt.output;
  stages.push_back({"parse", since(t0)});

  // The PROM image every bit-exact engine reads, and each material's c0.
  t0 = Clock::now();
  LoadedProm image;
  std::vector<int32_t> thresholds(scene.materials.size(), 0);
  if (bit_exact(opt.engine)) {
    const std::string prom = rtl_prom_file();
    image = load_checked_prom(prom);
    if (!image.error.empty()) return bad_input(image.error);
    // The RTL's widths are fixed when it is Verilated, from format.h.
    if (image.format.word_bits != fmt::kAWordDefault ||
        image.format.frac_bits != fmt::kAFracDefault)
      return bad_input(prom + ": word_bits " + std::to_string(image.format.word_bits) +
                       ", frac_bits " + std::to_string(image.format.frac_bits) + "; expected " +
                       std::to_string(fmt::kAWordDefault) + " and " +
                       std::to_string(fmt::kAFracDefault));
    for (size_t m = 0; m < scene.materials.size(); ++m)
      thresholds[m] =
          std::min(zero_threshold(image.words[scene.materials[m].n], image.format.frac_bits) +
                       opt.test_cull_offset,
                   fmt::kCosOne);
  }
  stages.push_back({"setup", since(t0)});

  t0 = Clock::now();
  const Casting casting = cast(scene, !opt.cull, opt.threads);
  stages.push_back({"ray casting", since(t0)});

  t0 = Clock::now();
  const Selection sel =
      select_fragments(scene, casting, opt.engine == Engine::kExact, opt.cull, thresholds);
  stages.push_back({"culling", since(t0)});

  // Faults name fragments; each must be one the engine sees.
  std::vector<std::pair<Engine, size_t>> fault_samples;
  for (const Fault& f : opt.faults) {
    const uint32_t pixel = static_cast<uint32_t>(f.y) * scene.width + f.x;
    const int64_t fi = find_fragment(casting.fragments, pixel, f.light);
    const auto it = fi < 0 ? sel.fragment_of.end()
                           : std::lower_bound(sel.fragment_of.begin(), sel.fragment_of.end(),
                                              static_cast<uint32_t>(fi));
    if (it == sel.fragment_of.end() || *it != static_cast<uint32_t>(fi))
      return bad_input("--fault " + f.text + ": that fragment does not go to the engine (" +
                       (fi < 0 ? "the pixel hits nothing" : "culled") + ")");
    fault_samples.emplace_back(f.engine, it - sel.fragment_of.begin());
  }

  const int64_t total = static_cast<int64_t>(casting.fragments.size());
  const int64_t evaluated = static_cast<int64_t>(sel.samples.size());
  const bool simulating =
      opt.engine == Engine::kSystemc || opt.engine == Engine::kRtl || opt.engine == Engine::kAll;
  const int64_t pixels = int64_t{scene.width} * scene.height;
  std::printf(
      "%s: scene %s, %dx%d, lights %zu, materials %zu, objects %zu, engine %s, culling %s\n", kProg,
      opt.scene.c_str(), scene.width, scene.height, scene.lights.size(), scene.materials.size(),
      scene.objects.size(), engine_name(opt.engine), opt.cull ? "on" : "off");
  std::printf("pixels %" PRId64 ": hit %" PRId64 ", missed %" PRId64 "\n", pixels,
              casting.pixels_hit, pixels - casting.pixels_hit);
  if (opt.cull)
    std::printf("fragments %" PRId64 ": %s %" PRId64 ", skipped %" PRId64 " (back-facing %" PRId64
                ", shadowed %" PRId64 ", below threshold %" PRId64 ")\n",
                total, simulating ? "simulated" : "evaluated", evaluated, total - evaluated,
                casting.back_facing, casting.shadowed, sel.below_threshold);
  else
    std::printf("fragments %" PRId64 ": %s %" PRId64 ", skipped 0 (no culling; back-facing %" PRId64
                ", shadowed %" PRId64 ")\n",
                total, simulating ? "simulated" : "evaluated", evaluated, casting.back_facing,
                casting.shadowed);
  std::printf("cos evaluations: phong %" PRId64 ", blinn %" PRId64 "\n", casting.cos_phong,
              casting.cos_blinn);
  if (bit_exact(opt.engine)) {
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

  // The engines.
  EngineRun golden, systemc, rtl;
  // The VCD keeps its temporary name until the images are written, so that
  // a run that fails writes neither; a run whose engines differ keeps it.
  struct RemoveOnReturn {
    std::string path;
    ~RemoveOnReturn() {
      if (path.empty()) return;
      std::remove(path.c_str());
      temp_files::remove(path);
    }
  } wave_tmp;
  auto publish_wave = [&]() -> std::string {
    if (wave_tmp.path.empty()) return {};
    std::string tmp;
    tmp.swap(wave_tmp.path);
    std::string why;
    if (std::rename(tmp.c_str(), opt.wave.c_str()) != 0) {
      why = opt.wave + ": cannot rename " + tmp + " into place: " + std::strerror(errno);
      std::remove(tmp.c_str());
    }
    temp_files::remove(tmp);
    return why;
  };
  const EngineRun* chosen = nullptr;   // the bit-exact engine whose codes are shaded
  std::vector<double> spec_of_sample;  // the exact engine's values
  const auto t_sim = Clock::now();
  if (opt.engine == Engine::kExact) {
    t0 = Clock::now();
    spec_of_sample.resize(sel.samples.size());
    for (size_t i = 0; i < sel.samples.size(); ++i)
      spec_of_sample[i] = ideal_spec(casting.fragments[sel.fragment_of[i]].cos, sel.samples[i].n);
    stages.push_back({"exact", since(t0)});
  } else if (sel.samples.empty()) {
    // Nothing can change the image: no engine runs, no kernel starts.
    chosen = &golden;
    stages.push_back({"engines (not run)", 0.0});
  } else {
    if (runs(opt.engine, Engine::kGolden)) golden = run_golden(sel.samples, image);
    // SystemC on this thread (its kernel is global), the RTL beside it.
    std::thread rtl_thread;
    if (runs(opt.engine, Engine::kRtl))
      rtl_thread = std::thread([&] { rtl = run_rtl(sel.samples); });
    if (runs(opt.engine, Engine::kSystemc)) systemc = run_systemc(sel.samples, image, opt.wave);
    wave_tmp.path = systemc.wave_tmp;
    if (rtl_thread.joinable()) rtl_thread.join();
    for (Engine e : {Engine::kGolden, Engine::kSystemc, Engine::kRtl}) {
      if (!runs(opt.engine, e)) continue;
      const EngineRun& r = e == Engine::kGolden ? golden : e == Engine::kSystemc ? systemc : rtl;
      stages.push_back({engine_name(e), r.seconds});
      if (!r.error.empty()) {
        std::fprintf(stderr, "%s: %s\n", kProg, r.error.c_str());
        publish_wave();
        return 1;
      }
    }
    if (simulating) stages.push_back({"simulation (wall)", since(t_sim)});
    for (const auto& [e, i] : fault_samples)
      (e == Engine::kGolden ? golden : e == Engine::kSystemc ? systemc : rtl).spec[i] ^= 1u;

    if (opt.engine == Engine::kAll) {
      for (size_t i = 0; i < sel.samples.size(); ++i) {
        if (golden.spec[i] == systemc.spec[i] && golden.spec[i] == rtl.spec[i]) continue;
        const Fragment& f = casting.fragments[sel.fragment_of[i]];
        const uint32_t bits = sel.samples[i].cos_bits;
        // The odd one out, when two agree.
        const uint32_t g = golden.spec[i], sc = systemc.spec[i], r = rtl.spec[i];
        const char* who = g == sc   ? "rtl differs"
                          : g == r  ? "systemc differs"
                          : sc == r ? "golden differs"
                                    : "all three differ";
        std::fprintf(stderr,
                     "%s: engines differ at pixel (%u, %u) light %u (%s; simulated fragment %zu "
                     "(from 0) of %zu, material %s, n %u, cos code %d = %.6f): golden %u, "
                     "systemc %u, rtl %u\n",
                     kProg, f.pixel % scene.width, f.pixel / scene.width, f.light, who, i,
                     sel.samples.size(), scene.materials[f.material].name.c_str(), sel.samples[i].n,
                     cos_code(bits), static_cast<double>(cos_code(bits)) / fmt::kCosOne, g, sc, r);
        publish_wave();
        return 1;
      }
    }
    chosen = opt.engine == Engine::kSystemc ? &systemc
             : opt.engine == Engine::kRtl   ? &rtl
                                            : &golden;
  }

  // Shading in double, and the error of the specular term against cos^n.
  t0 = Clock::now();
  const auto& frags = casting.fragments;
  std::vector<double> spec(frags.size(), 0.0);
  std::vector<uint32_t> spec_code(bit_exact(opt.engine) ? frags.size() : 0, 0);
  for (size_t i = 0; i < sel.samples.size(); ++i) {
    const uint32_t fi = sel.fragment_of[i];
    if (!frags[fi].lit) continue;  // without culling the engine saw it; shading ignores it
    if (chosen) {
      spec_code[fi] = chosen->spec[i];
      spec[fi] = static_cast<double>(chosen->spec[i]) / fmt::kOutOne;
    } else {
      spec[fi] = spec_of_sample[i];
    }
  }
  Image8 img{scene.width, scene.height, std::vector<uint8_t>(static_cast<size_t>(pixels) * 3)};
  Image8 heat{scene.width, scene.height, {}};
  std::vector<double> pixel_error(bit_exact(opt.engine) ? pixels : 0, 0.0);
  double worst = 0.0, error_sum = 0.0;
  int64_t lit = 0;
  int64_t worst_fragment = -1;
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
          c[k] += l.color[k] * (m.diffuse[k] * f.n_dot_l + m.specular[k] * spec[fi]);
        if (pixel_error.empty()) continue;
        const double err = std::fabs(spec[fi] - ideal_spec(f.cos, m.n));
        ++lit;
        error_sum += err;
        pixel_error[p] = std::max(pixel_error[p], err);
        if (err > worst || worst_fragment < 0)
          worst = err, worst_fragment = static_cast<int64_t>(fi);
      }
    }
    for (int k = 0; k < 3; ++k) img.rgb[3 * p + k] = srgb8(c[k]);
  }
  if (!opt.heatmap.empty()) {
    heat.rgb.resize(static_cast<size_t>(pixels) * 3);
    for (int64_t p = 0; p < pixels; ++p) {
      // Pixels that hit nothing are grey, apart from the scale's black.
      const std::array<uint8_t, 3> col =
          casting.pixel_material[p] < 0 ? std::array<uint8_t, 3>{64, 64, 64}
                                        : heat_color(worst > 0.0 ? pixel_error[p] / worst : 0.0);
      std::copy(col.begin(), col.end(), heat.rgb.begin() + 3 * p);
    }
  }
  stages.push_back({"shading", since(t0)});

  // The digest of the specular term of every fragment as shading used it:
  // equal digests mean equal inputs to the image, bit for bit.
  std::string digest_bytes;
  if (!spec_code.empty()) {
    digest_bytes.resize(spec_code.size() * 4);
    for (size_t i = 0; i < spec_code.size(); ++i)
      for (int b = 0; b < 4; ++b)
        digest_bytes[4 * i + b] = static_cast<char>(spec_code[i] >> 8 * b);
  } else {
    digest_bytes.assign(reinterpret_cast<const char*>(spec.data()), spec.size() * sizeof(double));
  }

  t0 = Clock::now();
  std::string png_error;
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(output, encode_png(img, png_error));
  if (!opt.heatmap.empty()) files.emplace_back(opt.heatmap, encode_png(heat, png_error));
  if (!png_error.empty()) return bad_input(output + ": " + png_error);
  if (const std::string why = write_files_atomically(files); !why.empty()) return bad_input(why);
  if (const std::string why = publish_wave(); !why.empty()) return bad_input(why);
  stages.push_back({"png", since(t0)});

  if (simulating) {
    if (evaluated == 0)
      std::printf("cycles: 0 (no fragment needs the block: nothing simulated)\n");
    else if (opt.engine == Engine::kAll)
      std::printf("cycles: systemc %" PRIu64 ", rtl %" PRIu64 "\n", systemc.cycles, rtl.cycles);
    else
      std::printf("cycles: %s %" PRIu64 "\n", engine_name(opt.engine),
                  opt.engine == Engine::kSystemc ? systemc.cycles : rtl.cycles);
  }
  if (opt.engine == Engine::kAll && evaluated > 0)
    std::printf("engines: golden, systemc and rtl agree on all %" PRId64 " simulated fragments\n",
                evaluated);
  if (bit_exact(opt.engine)) {
    if (worst_fragment < 0) {
      std::printf("specular error against exact: no lit fragment\n");
    } else {
      const Fragment& w = frags[worst_fragment];
      std::printf(
          "specular error against exact: worst %.6g at pixel (%u, %u) light %u (material "
          "%s, n %d, cos %.6f, spec %.6f, cos^n %.6f), mean %.3g over %" PRId64 " lit fragments\n",
          worst, w.pixel % scene.width, w.pixel / scene.width, w.light,
          scene.materials[w.material].name.c_str(), scene.materials[w.material].n, w.cos,
          spec[worst_fragment], ideal_spec(w.cos, scene.materials[w.material].n),
          error_sum / static_cast<double>(lit), lit);
    }
  }
  std::printf("spec digest: %s\n", sha256_hex(digest_bytes).c_str());
  std::printf("%s\n", stages_line(stages, since(t_start)).c_str());
  std::printf("image: %s\n", output.c_str());
  if (!opt.heatmap.empty())
    std::printf(
        "heat map: %s, |spec - cos^n| from 0 (black) through blue, red, yellow to %.6f "
        "(white); grey: no object\n",
        opt.heatmap.c_str(), worst);
  return 0;
}

}  // namespace brdf::render
