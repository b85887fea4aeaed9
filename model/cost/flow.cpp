#include "flow.h"

#include <fcntl.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "brdf/pow_image.h"
#include "brdf/pow_unit.h"
#include "brdf/process.h"
#include "brdf/prom_image.h"
#include "brdf/seg_unit.h"
#include "brdf/squarings.h"
#include "brdf/stopwatch.h"

namespace brdf::cost {

namespace {

using nlohmann::json;

constexpr const char* kHarnessTop = "brdf_timing_harness";
// The harness's shell, read from the harness's folder.
constexpr const char* kShellFile = "brdf_timing_shell.v";
constexpr const char* kClockPort = "clk_i";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Yosys' command language splits at white space and takes quotes literally
// only around the one string parameter: refuse paths that would need more.
bool plain_path(const std::string& p) {
  return !p.empty() && p.find_first_of(" \t\n\"'\\;") == std::string::npos;
}

// The used count of one utilisation entry.
std::optional<int> used_of(const json& util, const char* name, const std::string& file,
                           std::string& error, int* available = nullptr) {
  const auto it = util.find(name);
  if (it == util.end() || !it->is_object() || !it->contains("used") ||
      !(*it)["used"].is_number_integer() || (*it)["used"].get<int>() < 0) {
    error = file + ": utilization." + name + ".used: expected a count";
    return std::nullopt;
  }
  if (available) {
    if (!it->contains("available") || !(*it)["available"].is_number_integer()) {
      error = file + ": utilization." + name + ".available: expected a count";
      return std::nullopt;
    }
    *available = (*it)["available"].get<int>();
  }
  return (*it)["used"].get<int>();
}

// The harness's files (the harness and its shell) and the chparam arguments
// of its top for a configuration's design, with the image files they name
// written into the work folder first (as brdf-promgen would write them).
struct Harness {
  std::vector<std::string> files;
  std::string params, error;
};

Harness set_up_harness(const HwConfig& c, const FlowOptions& o) {
  Harness h;
  h.files = {(std::filesystem::path(o.harness).parent_path() / kShellFile).string(), o.harness};
  const HarnessParams p = harness_params(c, o.work);
  if (!p.error.empty()) {
    h.error = p.error;
    return h;
  }
  h.params = p.params;
  for (const std::string& f : h.files) {
    if (!plain_path(f)) {
      h.error = f + ": a path with white space, quotes or ';' cannot be passed to Yosys";
      return h;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(o.work, ec);
  h.error = write_files_atomically(p.images);
  return h;
}

}  // namespace

HarnessParams harness_params(const HwConfig& c, const std::string& work) {
  HarnessParams h;
  std::ostringstream params;
  params << " -set Design \"" << design_name(c.design) << "\"";
  if (c.design == Design::kSeg) {
    // The segmented quadratic's PROM, as brdf-promgen --seg writes
    // rom/seg/seg8.hex.
    const std::string hex = work + "/" + c.id + ".hex";
    h.images = {{hex, pow::hex_image(seg::seg_table(), seg::kWordBits)}};
    params << " -set PromFile \"" << hex << "\"";
  } else if (c.design == Design::kPow) {
    const pow::PowConfig* pc = pow::find_pow_config(c.pow_id);
    if (!pc) {
      h.error = c.id + ": no pow configuration '" + c.pow_id + "'";
      return h;
    }
    const pow::PowTables t = pow::pow_tables(*pc);
    const std::string log2 = work + "/" + c.id + "_log2.hex";
    const std::string exp2 = work + "/" + c.id + "_exp2.hex";
    h.images = {{log2, pow::table_hex(pow::log2_fields(*pc), t.log2)},
                {exp2, pow::table_hex(pow::exp2_fields(*pc), t.exp2)}};
    params << " -set Degree " << pc->degree << " -set Log2Index " << pc->log2_index
           << " -set Log2Frac " << pc->log2_frac << " -set Exp2InFrac " << pc->exp2_in_frac
           << " -set Exp2Index " << pc->exp2_index << " -set Exp2Frac " << pc->exp2_frac
           << " -set Log2File \"" << log2 << "\" -set Exp2File \"" << exp2 << "\"";
  } else {
    const std::string hex = work + "/" + c.id + ".hex";
    const PromFormat f = c.prom_format();
    const std::vector<uint32_t> words = prom_table_squarings(c.k, f);
    const PromFormat word_format{squarings_word_bits(c.k, f), f.frac_bits};
    h.images = {{hex, prom_hex(words, word_format)}};
    // The stream wrapper has the default widths only (parse_configs checks
    // it, and the harness stops elaboration otherwise).
    params << " -set CosW " << c.cos_bits() << " -set AW " << c.a_word << " -set AFrac "
           << c.a_frac << " -set OutW " << c.out_bits() << " -set Squarings " << c.k << " -set PromFile \"" << hex << "\"";
    // Only when set, so that the command of every other row stays as it was
    // (the harness hands them on only when they are not 0).
    if (c.pipeline != 0) params << " -set Pipeline " << c.pipeline;
    if (c.out_reg) params << " -set OutReg 1";
  }
  h.params = params.str();
  return h;
}

const std::vector<Device>& devices() {
  static const std::vector<Device> d{{"hx8k", "ct256", false}, {"up5k", "sg48", true}};
  return d;
}

const Device* find_device(const std::string& id) {
  for (const Device& d : devices())
    if (d.id == id) return &d;
  return nullptr;
}

std::optional<PnrFigures> parse_nextpnr_report(const std::string& text, const std::string& file,
                                               const std::string& clock_port, std::string& error) {
  const json r = json::parse(text, nullptr, false);
  if (r.is_discarded() || !r.is_object()) {
    error = file + ": expected nextpnr's JSON report (an object), got no valid JSON";
    return std::nullopt;
  }
  PnrFigures f;
  if (!r.contains("fmax") || !r["fmax"].is_object()) {
    error = file + ": fmax: expected an object of clocks";
    return std::nullopt;
  }
  int clocks = 0;
  for (const auto& [name, entry] : r["fmax"].items()) {
    if (name.rfind(clock_port, 0) != 0) continue;
    ++clocks;
    if (!entry.is_object() || !entry.contains("achieved") || !entry["achieved"].is_number() ||
        !(entry["achieved"].get<double>() > 0)) {
      error = file + ": fmax." + name + ".achieved: expected a frequency in MHz above 0";
      return std::nullopt;
    }
    f.clock = name;
    f.fmax_mhz = entry["achieved"].get<double>();
  }
  if (clocks != 1) {
    error = file + ": fmax: expected one clock named " + clock_port + "..., found " +
            std::to_string(clocks);
    return std::nullopt;
  }
  if (!r.contains("utilization") || !r["utilization"].is_object()) {
    error = file + ": utilization: expected an object of cell types";
    return std::nullopt;
  }
  const json& u = r["utilization"];
  const auto lc = used_of(u, "ICESTORM_LC", file, error, &f.lc_available);
  if (!lc) return std::nullopt;
  if (*lc == 0) {
    error = file + ": utilization.ICESTORM_LC.used: expected logic cells, got 0";
    return std::nullopt;
  }
  f.lc = *lc;
  // An HX8K has no DSP: nextpnr then lists none.
  if (u.contains("ICESTORM_DSP")) {
    const auto dsp = used_of(u, "ICESTORM_DSP", file, error);
    if (!dsp) return std::nullopt;
    f.dsp = *dsp;
  }
  const auto ram = used_of(u, "ICESTORM_RAM", file, error);
  if (!ram) return std::nullopt;
  f.ram = *ram;
  return f;
}

int run_command(const std::vector<std::string>& argv, const std::string& output_path,
                std::string& error) {
  brdf::process::Spawn child;
  child.open(1, output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  child.dup2(1, 2);
  child.open(0, "/dev/null", O_RDONLY);
  pid_t pid = 0;
  if (const int rc = child.start(argv, pid); rc != 0) {
    error = argv[0] + ": cannot run: " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  if (const int rc = brdf::process::wait_for(pid, status); rc != 0) {
    error = argv[0] + ": wait: " + std::strerror(rc);
    return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  error = argv[0] + ": killed by signal " + std::to_string(WTERMSIG(status));
  return -1;
}

std::string first_error_line(const std::string& log_text) {
  std::istringstream in(log_text);
  // Yosys puts the source's place before some: "x.v:0: ERROR: ...".
  for (std::string line; std::getline(in, line);)
    if (line.rfind("ERROR:", 0) == 0 || line.find(": ERROR: ") != std::string::npos) return line;
  return {};
}

std::string resource_overflow(const std::string& log_text) {
  static const std::regex kNoBels(R"(no BELs remaining to implement cell type '(\w+)')");
  std::smatch m;
  if (!std::regex_search(log_text, m, kNoBels)) return {};
  const std::string type = m[1];
  const std::regex row("\\b" + type + R"(:\s+(\d+)/\s*(\d+))");
  if (!std::regex_search(log_text, m, row)) return "more " + type + " than the device has";
  return std::string(m[1]) + " of " + std::string(m[2]) + " " + type;
}

namespace {

// Yosys on the harness around c's design, into <base>.json: empty, or the
// error's one line.
std::string synthesize(const Harness& h, const Device& d, const FlowOptions& o,
                       const std::string& base, const std::string& what, double& seconds) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> sources;
  for (const auto& e : fs::directory_iterator(o.rtl_dir, ec))
    if (e.path().extension() == ".v") sources.push_back(e.path().string());
  std::sort(sources.begin(), sources.end());
  sources.insert(sources.end(), h.files.begin(), h.files.end());
  // -defer: brdf_block, a submodule here, is elaborated only with the
  // harness's parameters; elaborated with its defaults, a "file" PROM
  // without PromFile, it would stop hierarchy (rtl/brdf_block.v).
  std::ostringstream ys;
  ys << "read_verilog -defer -I" << o.rtl_dir;
  for (const std::string& s : sources) ys << " " << s;
  ys << "; chparam" << h.params << " " << kHarnessTop << "; synth_ice40" << (d.dsp ? " -dsp" : "")
     << " -top " << kHarnessTop << " -json " << base << ".json"
     << "; check -assert";
  const std::string yosys_log = base + ".yosys.log";
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  const int rc =
      run_command({o.yosys, "-q", "-l", yosys_log, "-p", ys.str()}, base + ".yosys.out", error);
  seconds = brdf::seconds_since(t0);
  if (rc == 0) return {};
  if (rc < 0) return error;
  const std::string line = first_error_line(read_text(yosys_log) + read_text(base + ".yosys.out"));
  return "yosys failed (exit " + std::to_string(rc) + ") for " + what + ": " +
         (line.empty() ? "no ERROR line" : line) + " (log " + yosys_log + ")";
}

// nextpnr at one seed on <base>.json: its figures, or does_not_fit, or the
// error's one line in r.
std::optional<PnrFigures> place_and_route(const Device& d, const FlowOptions& o, int seed,
                                          const std::string& base, const std::string& what,
                                          FlowResult& r) {
  namespace fs = std::filesystem;
  const std::string run = base + "-seed" + std::to_string(seed);
  const std::string report = run + ".report.json", pnr_log = run + ".nextpnr.log";
  std::error_code ec;
  fs::remove(report, ec);
  char freq[32];
  std::snprintf(freq, sizeof freq, "%g", o.freq_mhz);
  std::string error;
  const int rc = run_command(
      {o.nextpnr, "--" + d.id, "--package", d.package, "--json", base + ".json", "--freq", freq,
       "--seed", std::to_string(seed), "--pcf-allow-unconstrained", "--timing-allow-fail",
       "--report", report, "-l", pnr_log, "-q"},
      run + ".nextpnr.out", error);
  if (rc != 0) {
    const std::string text = read_text(pnr_log) + read_text(run + ".nextpnr.out");
    r.does_not_fit = resource_overflow(text);
    if (rc > 0 && !r.does_not_fit.empty()) return std::nullopt;
    r.does_not_fit.clear();
    const std::string line = first_error_line(text);
    r.error = rc < 0 ? error
                     : "nextpnr-ice40 failed (exit " + std::to_string(rc) + ") for " + what +
                           ", seed " + std::to_string(seed) + ": " +
                           (line.empty() ? "no ERROR line" : line) + " (log " + pnr_log + ")";
    return std::nullopt;
  }
  if (!fs::exists(report, ec)) {
    r.error = report + ": nextpnr-ice40 exited 0 but wrote no report for " + what;
    return std::nullopt;
  }
  return parse_nextpnr_report(read_text(report), report, kClockPort, r.error);
}

}  // namespace

const std::vector<int>& default_seeds() {
  static const std::vector<int> s{1, 2, 3};
  return s;
}

void add_seeds_option(cli::App& app, std::vector<int>& seeds) {
  std::string list;
  for (const int s : default_seeds()) list += (list.empty() ? "" : ",") + std::to_string(s);
  cli::add_increasing_list(app, "--seeds", seeds, 1, kSeedMax, "seeds",
                           "nextpnr's placer seeds, increasing, e.g. 1,2,3; Fmax is the best "
                           "seed's (default " + list + ")");
}

size_t best_run(const std::vector<SeedRun>& runs) {
  size_t best = 0;
  for (size_t i = 1; i < runs.size(); ++i)
    if (runs[i].fmax_mhz > runs[best].fmax_mhz) best = i;
  return best;
}

FlowResult run_flow(const HwConfig& c, const Device& d, const FlowOptions& o) {
  FlowResult result;
  const std::string what = c.id + " on " + d.id;
  const std::string base = o.work + "/" + c.id + "-" + d.id;
  for (const std::string& p : {o.rtl_dir, o.work}) {
    if (!plain_path(p)) {
      result.error = p + ": a path with white space, quotes or ';' cannot be passed to Yosys";
      return result;
    }
  }
  if (o.seeds.empty()) {
    result.error = "seeds: expected at least one";
    return result;
  }
  const Harness h = set_up_harness(c, o);
  if (!h.error.empty()) {
    result.error = h.error;
    return result;
  }
  result.error = synthesize(h, d, o, base, what, result.synth_seconds);
  if (!result.error.empty()) return result;
  // One netlist, placed and routed at each seed.
  std::vector<PnrFigures> figures;
  for (const int seed : o.seeds) {
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<PnrFigures> f = place_and_route(d, o, seed, base, what, result);
    const double seconds = brdf::seconds_since(t0);
    result.pnr_seconds += seconds;
    if (!f) return result;  // does not fit, or an error
    result.runs.push_back({seed, f->fmax_mhz, seconds});
    figures.push_back(*f);
  }
  const size_t best = best_run(result.runs);
  result.pnr = figures[best];
  result.best_seed = result.runs[best].seed;
  return result;
}

}  // namespace brdf::cost
