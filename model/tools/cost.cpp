// brdf-cost: the stages of the cost sweep that need no Verilated model, and
// the report. scripts/cost runs them in order; each writes JSON into a
// work folder that `brdf-cost report` joins.
//
//   brdf-cost configs                  the configurations of configs.txt
//   brdf-cost software --out F         every golden method's accuracy (every n, every code)
//   brdf-cost pnr --config ID --device hx8k|up5k --work DIR --out F [--seeds 1,2,3]
//                                      Yosys + nextpnr-ice40 of one configuration,
//                                      Fmax the best of the seeds
//   brdf-cost seeds [--seeds L]        the seeds pnr would run (checks a --seeds value)
//   brdf-cost parse-report F           the figures of a nextpnr --report file
//   brdf-cost report --work DIR --out DIR
//
// Exit 0; 1 when the RTL and the golden model disagree (report); 2 bad
// input, a failed tool or a malformed log, with one line on stderr.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "brdf/cli.h"
#include "brdf/prom_image.h"
#include "brdf/stopwatch.h"
#include "config.h"
#include "flow.h"
#include "report.h"
#include "results.h"
#include "software.h"

namespace {

namespace cost = brdf::cost;

constexpr const char* kTool = "brdf-cost";

int fail(int rc, const std::string& what) { return brdf::cli::fail(kTool, rc, what); }

std::string read_text(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every subcommand's options.
struct Options {
  std::string configs_file = BRDF_COST_CONFIGS;
  std::string sw_out;
  std::vector<int> ns;
  unsigned threads = 2;
  std::string config_id, device_id, pnr_out;
  cost::FlowOptions flow;
  std::string report_file;
  cost::ReportOptions ro;
  bool no_png = false;
};

std::string load_configs(const std::string& file, std::vector<cost::HwConfig>& out) {
  bool ok = false;
  const std::string text = read_text(file, ok);
  if (!ok) return file + ": cannot read the configurations";
  std::string error;
  out = cost::parse_configs(text, file, error);
  return error;
}

int run_configs(const Options& o) {
  std::vector<cost::HwConfig> configs;
  if (const std::string e = load_configs(o.configs_file, configs); !e.empty()) return fail(2, e);
  for (const cost::HwConfig& c : configs)
    std::printf("%s %d %d %d %d %s %d %d\n", c.id.c_str(), c.k, c.cos_frac, c.a_word, c.a_frac,
                cost::design_name(c.design), c.pipeline, c.out_reg ? 1 : 0);
  return 0;
}

// A list of numbers as "a<sep>b<sep>c".
template <typename T, typename F>
std::string joined(const std::vector<T>& items, const char* sep, F text) {
  std::string s;
  for (const T& x : items) s += (s.empty() ? "" : sep) + text(x);
  return s;
}

std::string seed_text(int seed) { return std::to_string(seed); }

int run_seeds(const Options& o) {
  std::printf("%s\n", joined(o.flow.seeds, " ", seed_text).c_str());
  return 0;
}

int run_software(const Options& o) {
  if (const std::string why = brdf::cost::check_json_output(o.sw_out); !why.empty()) return fail(2, why);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<cost::MethodRow> rows =
      cost::software_accuracy(o.ns, o.threads, [&](int done, int total) {
        if (done % 100 == 0 || done == total)
          std::fprintf(stderr, "%s software: %d of %d n, every method and cos code, %.1f s\n",
                       kTool, done, total, brdf::seconds_since(t0));
      });
  nlohmann::json j = {{"tool", "brdf-cost software"}, {"rows", nlohmann::json::array()}};
  for (const cost::MethodRow& r : rows) {
    j["rows"].push_back({{"id", r.id},
                         {"name", r.name},
                         {"hardware", r.hardware},
                         {"k", r.k},
                         {"accuracy", cost::to_json(r.accuracy)}});
    std::printf("%s software: %-40s rel %.4g %% (n <= 1000), abs %.4g\n", kTool, r.name.c_str(),
                100 * r.accuracy.rel_1000.value, r.accuracy.abs.value);
  }
  if (const std::string why = cost::write_json(o.sw_out, j); !why.empty()) return fail(2, why);
  return 0;
}

int run_pnr(const Options& o) {
  std::vector<cost::HwConfig> configs;
  if (const std::string e = load_configs(o.configs_file, configs); !e.empty()) return fail(2, e);
  const cost::HwConfig* c = cost::find_config(configs, o.config_id);
  if (!c) return fail(2, "--config: no configuration '" + o.config_id + "' in " + o.configs_file);
  const cost::Device* d = cost::find_device(o.device_id);
  if (!d) return fail(2, "--device: expected hx8k or up5k, got '" + o.device_id + "'");
  if (!(o.flow.freq_mhz > 0 && o.flow.freq_mhz < 1000))
    return fail(2, "--freq: expected a target in MHz, 0 .. 1000");
  if (const std::string why = brdf::cost::check_json_output(o.pnr_out); !why.empty()) return fail(2, why);
  const cost::FlowResult r = cost::run_flow(*c, *d, o.flow);
  if (!r.pnr && r.does_not_fit.empty()) return fail(2, r.error);
  if (r.pnr) {
    const std::string seeds =
        "best of seeds " + joined(o.flow.seeds, "/", seed_text) + ": " +
        joined(r.runs, "/", [](const cost::SeedRun& s) {
          char b[32];
          std::snprintf(b, sizeof b, "%.2f", s.fmax_mhz);
          return std::string(b);
        }) +
        " MHz (seed " + std::to_string(r.best_seed) + ")";
    std::printf(
        "%s pnr: %s on %s: fmax %.2f MHz, %d cycles = %.1f ns; %d LC of %d, %d DSP, %d "
        "RAM; %s; synthesis %.1f s, place and route %.1f s\n",
        kTool, c->id.c_str(), d->id.c_str(), r.pnr->fmax_mhz, c->latency(),
        c->latency() * 1000.0 / r.pnr->fmax_mhz, r.pnr->lc, r.pnr->lc_available, r.pnr->dsp,
        r.pnr->ram, seeds.c_str(), r.synth_seconds, r.pnr_seconds);
  } else {
    std::printf("%s pnr: %s on %s: does not fit, needs %s\n", kTool, c->id.c_str(), d->id.c_str(),
                r.does_not_fit.c_str());
  }
  if (o.pnr_out.empty()) return 0;
  if (const std::string why =
          cost::write_json(o.pnr_out, cost::to_json(cost::pnr_record(*c, *d, o.flow, r)));
      !why.empty())
    return fail(2, why);
  return 0;
}

int run_parse_report(const Options& o) {
  bool ok = false;
  const std::string text = read_text(o.report_file, ok);
  if (!ok) return fail(2, o.report_file + ": cannot read the report");
  std::string error;
  const auto f = cost::parse_nextpnr_report(text, o.report_file, "clk_i", error);
  if (!f) return fail(2, error);
  std::printf("%s: clock %s, fmax %.2f MHz, %d LC of %d, %d DSP, %d RAM\n", o.report_file.c_str(),
              f->clock.c_str(), f->fmax_mhz, f->lc, f->lc_available, f->dsp, f->ram);
  return 0;
}

int run_report(Options& o) {
  o.ro.png = !o.no_png;
  std::string error;
  const int rc = cost::write_report(o.ro, error);
  if (rc != 0) return fail(rc, error);
  std::printf("%s report: wrote %s/report.md, sweep.csv, precision.csv%s\n", kTool,
              o.ro.out.c_str(), o.ro.png ? " and the plots" : "");
  return 0;
}

brdf::cli::App* add_configs(brdf::cli::App& app, Options& o) {
  brdf::cli::App* cmd = app.add_subcommand("configs",
                                     "list the configurations: id k cos_frac "
                                     "a_word a_frac design (block, stream, pow or seg) "
                                     "pipeline outreg");
  cmd->add_option("--configs", o.configs_file, "configurations file")->capture_default_str();
  return cmd;
}

brdf::cli::App* add_software(brdf::cli::App& app, Options& o) {
  brdf::cli::App* cmd = app.add_subcommand("software", "accuracy of every golden method");
  cmd->add_option("--out", o.sw_out, "JSON file to write")->required();
  brdf::cli::add_n_list(*cmd, o.ns);
  brdf::cli::add_threads(*cmd, o.threads, "worker threads");
  return cmd;
}

brdf::cli::App* add_pnr(brdf::cli::App& app, Options& o) {
  brdf::cli::App* cmd = app.add_subcommand("pnr", "Yosys and nextpnr-ice40 of one configuration");
  o.flow.rtl_dir = BRDF_RTL_DIR_PATH;
  o.flow.harness = BRDF_COST_HARNESS;
  cmd->add_option("--configs", o.configs_file, "configurations file")->capture_default_str();
  cmd->add_option("--config", o.config_id, "the configuration's id")->required();
  cmd->add_option("--device", o.device_id, "hx8k or up5k")->required();
  cmd->add_option("--work", o.flow.work, "folder for the image, netlist and logs")->required();
  cmd->add_option("--out", o.pnr_out, "JSON file to write");
  cmd->add_option("--rtl-dir", o.flow.rtl_dir, "the RTL")->capture_default_str();
  cmd->add_option("--harness", o.flow.harness,
                  "the timing harness of every design (its shell, brdf_timing_shell.v, beside it)")
      ->capture_default_str();
  cmd->add_option("--yosys", o.flow.yosys, "Yosys executable")->capture_default_str();
  cmd->add_option("--nextpnr", o.flow.nextpnr, "nextpnr-ice40 executable")->capture_default_str();
  cmd->add_option("--freq", o.flow.freq_mhz, "target frequency, MHz")->capture_default_str();
  cost::add_seeds_option(*cmd, o.flow.seeds);
  return cmd;
}

brdf::cli::App* add_seeds(brdf::cli::App& app, Options& o) {
  brdf::cli::App* cmd =
      app.add_subcommand("seeds", "the seeds pnr runs, one line (checks a --seeds value)");
  cost::add_seeds_option(*cmd, o.flow.seeds);
  return cmd;
}

brdf::cli::App* add_parse_report(brdf::cli::App& app, Options& o) {
  brdf::cli::App* cmd = app.add_subcommand("parse-report", "the figures of a nextpnr report");
  cmd->add_option("file", o.report_file, "nextpnr-ice40 --report JSON")->required();
  return cmd;
}

brdf::cli::App* add_report(brdf::cli::App& app, Options& o) {
  brdf::cli::App* cmd = app.add_subcommand("report", "join the stages into the report");
  o.ro.configs = BRDF_COST_CONFIGS;
  o.ro.plot_dir = BRDF_COST_PLOT_DIR;
  o.ro.gnuplot = BRDF_GNUPLOT;
  cmd->add_option("--work", o.ro.work, "the stages' folder")->required();
  cmd->add_option("--out", o.ro.out, "folder for report.md, CSV and PNG")->required();
  cmd->add_option("--configs", o.ro.configs, "configurations file")->capture_default_str();
  cmd->add_option("--machine", o.ro.machine, "one line describing the machine");
  cmd->add_option("--command", o.ro.command, "how the sweep was run")->capture_default_str();
  cmd->add_option("--seconds", o.ro.seconds, "how long the sweep took");
  cmd->add_option("--gnuplot", o.ro.gnuplot, "gnuplot executable")->capture_default_str();
  cmd->add_flag("--no-png", o.no_png, "no plots");
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  // Progress and results in order when stdout is a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  brdf::cli::App app{"The cost sweep: configurations, golden accuracy, place and route, report."};
  app.require_subcommand(1);
  app.exit_codes(
      "0 done, 1 the RTL and the golden model disagree, 2 bad input, a failed tool or a "
      "malformed log.");
  Options o;
  brdf::cli::App* configs = add_configs(app, o);
  brdf::cli::App* software = add_software(app, o);
  brdf::cli::App* pnr = add_pnr(app, o);
  brdf::cli::App* seeds = add_seeds(app, o);
  brdf::cli::App* parse_report = add_parse_report(app, o);
  brdf::cli::App* report = add_report(app, o);
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (configs->parsed()) return run_configs(o);
  if (software->parsed()) return run_software(o);
  if (pnr->parsed()) return run_pnr(o);
  if (seeds->parsed()) return run_seeds(o);
  if (parse_report->parsed()) return run_parse_report(o);
  if (report->parsed()) return run_report(o);
  return 2;
}
