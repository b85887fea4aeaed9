#include "sheet.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "brdf/fields.h"
#include "brdf/prom_image.h"
#include "font.h"
#include "metrics.h"

namespace brdf::render {
namespace {

constexpr const char* kProg = "brdf-render";

// What the sheet refuses: options that name one configuration or one image.
std::string check_sheet_options(const Options& opt) {
  if (opt.engine != Engine::kGolden && opt.engine != Engine::kRtl)
    return std::string("--compare: expected --engine golden or rtl, got ") +
           engine_name(opt.engine) + " (--engine all checks one configuration at a time)";
  if (opt.squarings >= 0 || !opt.prom.empty() || !opt.pow.empty() || opt.seg)
    return "--compare: the list names the configurations; expected no --squarings, --prom, "
           "--pow or --seg beside it";
  if (!opt.heatmap.empty() || !opt.wave.empty() || !opt.faults.empty())
    return "--compare: the sheet holds the heat maps; expected no --heatmap, --wave or --fault";
  if (opt.output.empty()) return "--compare: expected -o SHEET.png";
  return "";
}

// One row of the sheet: a configuration's frame and its figures.
struct Row {
  BlockConfig config;
  Frame frame;
  double psnr = 0, ssim = 0, spec_psnr = 0, spec_ssim = 0;
  SweepRow sweep;
};

// Each pixel's largest specular term over the lights that light it (0
// where none): the specular image, one channel in [0, 1].
Plane spec_plane(const Scene& scene, const Casting& casting, const std::vector<double>& spec) {
  Plane p{scene.width, scene.height, 1,
          std::vector<double>(static_cast<size_t>(scene.width) * scene.height, 0.0)};
  for (size_t i = 0; i < casting.fragments.size(); ++i) {
    const Fragment& f = casting.fragments[i];
    if (f.lit) p.v[f.pixel] = std::max(p.v[f.pixel], spec[i]);
  }
  return p;
}

std::string fixed_text(double v, const char* format) {
  if (std::isinf(v)) return "inf";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "86.2 ns hx8k", or that the sweep has no figure for the device.
std::string ns_text(const std::string& ns, const char* device) {
  if (ns.empty()) return std::string("none for ") + device;
  return fixed_text(std::stod(ns), "%.1f") + " ns " + device;
}

std::vector<std::string> caption(const Row& r, int64_t fragments) {
  const BlockConfig& c = r.config;
  const std::string kind = c.pow   ? "pow unit"
                           : c.seg ? "segmented quadratic"
                                   : "block, squarings " + std::to_string(c.squarings);
  const std::string latency =
      r.sweep.found ? ns_text(r.sweep.hx8k_ns, "hx8k") + ", " + ns_text(r.sweep.up5k_ns, "up5k")
                    : "not in the cost sweep";
  return {
      c.name + " (" + kind + ")",
      "image:    psnr " + fixed_text(r.psnr, "%.2f") + " db, ssim " + fixed_text(r.ssim, "%.6f"),
      "specular: psnr " + fixed_text(r.spec_psnr, "%.2f") + " db, ssim " +
          fixed_text(r.spec_ssim, "%.6f"),
      "spec error: worst " + fixed_text(r.frame.worst, "%.4f") + ", mean " +
          fixed_text(r.frame.mean, "%.2e"),
      "simulated " + std::to_string(r.frame.evaluated) + " of " + std::to_string(fragments) +
          " fragments",
      "latency " + std::to_string(c.latency()) + " cycles: " + latency,
  };
}

constexpr int kMargin = 6, kGap = 6, kLine = kGlyphHeight + 4, kCaptionChars = 48;
constexpr std::array<uint8_t, 3> kBackground{24, 24, 24}, kText{235, 235, 235};

void blit(Image8& dst, const Image8& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    std::copy_n(src.rgb.begin() + static_cast<size_t>(y) * src.width * 3, src.width * 3,
                dst.rgb.begin() + (static_cast<size_t>(y0 + y) * dst.width + x0) * 3);
}

void draw_lines(Image8& img, int x, int y, const std::vector<std::string>& lines) {
  for (size_t i = 0; i < lines.size(); ++i)
    draw_text(img, x, y + static_cast<int>(i) * kLine, lines[i], kText);
}

// The exact image on top, then a row per configuration: image, heat map,
// caption.
Image8 compose(const Options& opt, const Scene& scene, const Frame& exact,
               const std::vector<Row>& rows, int64_t fragments) {
  const int w = scene.width, h = scene.height;
  const int caption_lines = 6;
  const int row_h = std::max(h, caption_lines * kLine);
  const int caption_x = kMargin + 2 * (w + kGap);
  Image8 sheet;
  sheet.width = caption_x + kCaptionChars * kGlyphAdvance + kMargin;
  sheet.height = kMargin + static_cast<int>(rows.size() + 1) * (row_h + kGap) + kMargin - kGap;
  sheet.rgb.resize(static_cast<size_t>(sheet.width) * sheet.height * 3);
  for (size_t i = 0; i < sheet.rgb.size(); ++i) sheet.rgb[i] = kBackground[i % 3];
  blit(sheet, exact.img, kMargin, kMargin);
  draw_lines(sheet, kMargin + w + kGap, kMargin,
             {"exact: pow in double", "scene " + opt.scene.substr(opt.scene.rfind('/') + 1),
              std::to_string(w) + "x" + std::to_string(h) + ", " + std::to_string(fragments) +
                  " fragments",
              "right of each image: |spec - cos^n|,", "0 black to the worst white"});
  for (size_t i = 0; i < rows.size(); ++i) {
    const int y = kMargin + static_cast<int>(i + 1) * (row_h + kGap);
    blit(sheet, rows[i].frame.img, kMargin, y);
    blit(sheet, rows[i].frame.heat, kMargin + w + kGap, y);
    draw_lines(sheet, caption_x, y, caption(rows[i], fragments));
  }
  return sheet;
}

std::string csv_number(double v) { return fixed_text(v, "%.9g"); }

std::string csv_text(const std::vector<Row>& rows, int64_t fragments) {
  std::string out =
      "configuration,kind,squarings,sweep_id,psnr_db,ssim,spec_psnr_db,spec_ssim,spec_error_worst,"
      "spec_error_mean,fragments_simulated,fragments,latency_cycles,hx8k_latency_ns,"
      "up5k_latency_ns\n";
  for (const Row& r : rows) {
    const BlockConfig& c = r.config;
    out += c.name + "," + (c.pow ? "pow" : c.seg ? "seg" : "block") + "," +
           (c.pow || c.seg ? "" : std::to_string(c.squarings)) + "," + c.sweep_id() + "," +
           csv_number(r.psnr) + "," + csv_number(r.ssim) + "," + csv_number(r.spec_psnr) + "," +
           csv_number(r.spec_ssim) + "," + csv_number(r.frame.worst) + "," +
           csv_number(r.frame.mean) + "," + std::to_string(r.frame.evaluated) + "," +
           std::to_string(fragments) + "," + std::to_string(c.latency()) + "," + r.sweep.hx8k_ns +
           "," + r.sweep.up5k_ns + "\n";
  }
  return out;
}

// Every configuration loaded and its sweep row read; "" or the bad-input line.
std::string load_rows(const Options& opt, std::vector<Row>& rows) {
  std::vector<std::string> ids;
  for (const std::string& name : opt.compare) {
    Row r;
    if (const std::string why = load_named_config(name, r.config); !why.empty()) return why;
    ids.push_back(r.config.sweep_id());
    rows.push_back(std::move(r));
  }
  std::vector<SweepRow> sweep;
  if (const std::string why = read_sweep(sweep_csv(), ids, sweep); !why.empty()) return why;
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].sweep = sweep[i];
    if (sweep[i].found && sweep[i].latency_cycles != rows[i].config.latency())
      return sweep_csv() + ": row " + ids[i] + ": latency_cycles " +
             std::to_string(sweep[i].latency_cycles) + "; expected " +
             std::to_string(rows[i].config.latency()) + " (the datapath description)";
  }
  return "";
}

void print_row(const Row& r, int64_t fragments) {
  std::string line;
  for (const std::string& l : caption(r, fragments)) line += (line.empty() ? "" : "; ") + l;
  std::printf("%s\n", line.c_str());
}

}  // namespace

std::string sweep_csv() { return BRDF_RENDER_SWEEP_CSV; }

std::string read_sweep(const std::string& path, const std::vector<std::string>& ids,
                       std::vector<SweepRow>& out) {
  std::ifstream in(path);
  std::string header;
  if (!in || !std::getline(in, header)) return path + ": cannot read the cost sweep";
  const std::vector<std::string> names = cli::split_fields(header, ',');
  const char* wanted[] = {"id", "latency_cycles", "hx8k_latency_ns", "up5k_latency_ns"};
  size_t col[4];
  for (int k = 0; k < 4; ++k) {
    const auto it = std::find(names.begin(), names.end(), wanted[k]);
    if (it == names.end()) return path + ": no column " + wanted[k];
    col[k] = static_cast<size_t>(it - names.begin());
  }
  out.assign(ids.size(), SweepRow{});
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> f = cli::split_fields(line, ',');
    if (f.size() != names.size())
      return path + ": a row of " + std::to_string(f.size()) + " fields; expected " +
             std::to_string(names.size());
    for (size_t i = 0; i < ids.size(); ++i) {
      if (ids[i].empty() || f[col[0]] != ids[i]) continue;
      out[i] = SweepRow{true, std::atoi(f[col[1]].c_str()), f[col[2]], f[col[3]]};
    }
  }
  return "";
}

int render_sheet(const Options& opt) {
  if (const std::string why = check_sheet_options(opt); !why.empty()) return bad_input(why);
  std::vector<Row> rows;
  if (const std::string why = load_rows(opt, rows); !why.empty()) return bad_input(why);
  Scene scene;
  std::vector<std::string> warnings;
  if (const std::string why = load_request(opt, scene, warnings); !why.empty())
    return bad_input(why);
  if (scene.width < 11 || scene.height < 11)
    return bad_input("--compare: the SSIM window needs images of at least 11x11 pixels, got " +
                     std::to_string(scene.width) + "x" + std::to_string(scene.height));
  if (const std::string why = check_writable({opt.output, opt.csv}); !why.empty())
    return bad_input(why);
  print_warnings(warnings);

  const Casting casting = cast(scene, !opt.cull, opt.threads);
  const auto fragments = static_cast<int64_t>(casting.fragments.size());
  Options exact_opt = opt;
  exact_opt.engine = Engine::kExact;
  const Frame exact = render_frame(exact_opt, rows.front().config, scene, casting);
  const Plane exact_img = plane_of(exact.img);
  const Plane exact_spec = spec_plane(scene, casting, exact.spec);
  std::printf("%s: sheet of scene %s, %dx%d, %" PRId64 " fragments, engine %s, against exact\n",
              kProg, opt.scene.c_str(), scene.width, scene.height, fragments,
              engine_name(opt.engine));
  for (Row& r : rows) {
    r.frame = render_frame(opt, r.config, scene, casting);
    if (!r.frame.error.empty()) return 1;
    const Plane img = plane_of(r.frame.img), spec = spec_plane(scene, casting, r.frame.spec);
    r.psnr = psnr(exact_img, img, 255.0);
    r.ssim = ssim(exact_img, img, 255.0);
    r.spec_psnr = psnr(exact_spec, spec, 1.0);
    r.spec_ssim = ssim(exact_spec, spec, 1.0);
    print_row(r, fragments);
  }
  std::string png_error;
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(opt.output,
                     encode_png(compose(opt, scene, exact, rows, fragments), png_error));
  if (!png_error.empty()) return bad_input(opt.output + ": " + png_error);
  if (!opt.csv.empty()) files.emplace_back(opt.csv, csv_text(rows, fragments));
  if (const std::string why = write_files_atomically(files); !why.empty()) return bad_input(why);
  std::printf("sheet: %s\n", opt.output.c_str());
  if (!opt.csv.empty()) std::printf("csv: %s\n", opt.csv.c_str());
  return 0;
}

}  // namespace brdf::render
