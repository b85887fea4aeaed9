// brdf-cost: the stages of the cost sweep that need no Verilated model, and
// the report. scripts/cost runs them in order; each writes JSON into a
// work folder that `brdf-cost report` joins.
//
//   brdf-cost configs                  the configurations of configs.txt
//   brdf-cost software --out F         every golden method's accuracy (every n, every code)
//   brdf-cost pnr --config ID --device hx8k|up5k --work DIR --out F
//                                      Yosys + nextpnr-ice40 of one configuration
//   brdf-cost parse-report F           the figures of a nextpnr --report file
//   brdf-cost report --work DIR --out DIR
//
// Exit 0; 1 when the RTL and the golden model disagree (report); 2 bad
// input, a failed tool or a malformed log, with one line on stderr.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "brdf/prom_image.h"
#include "config.h"
#include "flow.h"
#include "report.h"
#include "results.h"
#include "software.h"

namespace {

namespace fmt = brdf::fmt;
namespace cost = brdf::cost;

constexpr const char* kTool = "brdf-cost";

// Writes one JSON file atomically, creating its folder: empty, or why not.
std::string write_json(const std::string& path, const nlohmann::json& j) {
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  return brdf::write_files_atomically({{path, j.dump(1) + "\n"}});
}

int fail(int rc, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", kTool, what.c_str());
  return rc;
}

std::string read_text(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  // Progress and results in order when stdout is a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app{"The cost sweep: configurations, golden accuracy, place and route, report."};
  app.require_subcommand(1);
  std::string configs_file = BRDF_COST_CONFIGS;

  CLI::App* configs_cmd = app.add_subcommand("configs",
                                             "list the configurations: id k cos_frac "
                                             "a_word a_frac, and 'yes' when the RTL can build it");
  configs_cmd->add_option("--configs", configs_file, "configurations file")->capture_default_str();

  CLI::App* sw_cmd = app.add_subcommand("software", "accuracy of every golden method");
  std::string sw_out, n_list;
  unsigned threads = 2;
  sw_cmd->add_option("--out", sw_out, "JSON file to write")->required();
  sw_cmd->add_option("--n-list", n_list, "only these n, increasing (default 1..1000)");
  sw_cmd->add_option("--threads", threads, "worker threads")->capture_default_str();

  CLI::App* pnr_cmd = app.add_subcommand("pnr", "Yosys and nextpnr-ice40 of one configuration");
  std::string config_id, device_id, pnr_out;
  cost::FlowOptions flow;
  flow.rtl_dir = BRDF_RTL_DIR_PATH;
  flow.harness = BRDF_COST_HARNESS;
  pnr_cmd->add_option("--configs", configs_file, "configurations file")->capture_default_str();
  pnr_cmd->add_option("--config", config_id, "the configuration's id")->required();
  pnr_cmd->add_option("--device", device_id, "hx8k or up5k")->required();
  pnr_cmd->add_option("--work", flow.work, "folder for the image, netlist and logs")->required();
  pnr_cmd->add_option("--out", pnr_out, "JSON file to write");
  pnr_cmd->add_option("--rtl-dir", flow.rtl_dir, "the RTL")->capture_default_str();
  pnr_cmd->add_option("--harness", flow.harness, "the timing harness")->capture_default_str();
  pnr_cmd->add_option("--yosys", flow.yosys, "Yosys executable")->capture_default_str();
  pnr_cmd->add_option("--nextpnr", flow.nextpnr, "nextpnr-ice40 executable")->capture_default_str();
  pnr_cmd->add_option("--freq", flow.freq_mhz, "target frequency, MHz")->capture_default_str();
  pnr_cmd->add_option("--seed", flow.seed, "placer seed")->capture_default_str();

  CLI::App* parse_cmd = app.add_subcommand("parse-report", "the figures of a nextpnr report");
  std::string report_file;
  parse_cmd->add_option("file", report_file, "nextpnr-ice40 --report JSON")->required();

  CLI::App* report_cmd = app.add_subcommand("report", "join the stages into the report");
  cost::ReportOptions ro;
  ro.configs = BRDF_COST_CONFIGS;
  ro.plot_dir = BRDF_COST_PLOT_DIR;
  ro.gnuplot = BRDF_GNUPLOT;
  bool no_png = false;
  report_cmd->add_option("--work", ro.work, "the stages' folder")->required();
  report_cmd->add_option("--out", ro.out, "folder for report.md, CSV and PNG")->required();
  report_cmd->add_option("--configs", ro.configs, "configurations file")->capture_default_str();
  report_cmd->add_option("--machine", ro.machine, "one line describing the machine");
  report_cmd->add_option("--command", ro.command, "how the sweep was run")->capture_default_str();
  report_cmd->add_option("--seconds", ro.seconds, "how long the sweep took");
  report_cmd->add_option("--gnuplot", ro.gnuplot, "gnuplot executable")->capture_default_str();
  report_cmd->add_flag("--no-png", no_png, "no plots");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      std::printf("%s",
                  (app.get_subcommands().empty() ? app : *app.get_subcommands()[0]).help().c_str());
      return 0;
    }
    return fail(2, e.what());
  }

  const auto load_configs = [&](std::vector<cost::HwConfig>& out) {
    bool ok = false;
    const std::string text = read_text(configs_file, ok);
    if (!ok) return configs_file + ": cannot read the configurations";
    std::string error;
    out = cost::parse_configs(text, configs_file, error);
    return error;
  };

  if (*configs_cmd) {
    std::vector<cost::HwConfig> configs;
    if (const std::string e = load_configs(configs); !e.empty()) return fail(2, e);
    for (const cost::HwConfig& c : configs)
      std::printf("%s %d %d %d %d\n", c.id.c_str(), c.k, c.cos_frac, c.a_word, c.a_frac);
    return 0;
  }

  if (*sw_cmd) {
    if (threads < 1 || threads > 64)
      return fail(2, "--threads: expected 1..64, got " + std::to_string(threads));
    std::vector<int> ns;
    if (n_list.empty()) {
      for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) ns.push_back(n);
    } else {
      std::string error;
      ns = cost::parse_n_list(n_list, error);
      if (!error.empty()) return fail(2, error);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<cost::MethodRow> rows =
        cost::software_accuracy(ns, threads, [&](int done, int total) {
          if (done % 100 == 0 || done == total)
            std::fprintf(stderr, "%s software: %d of %d n, every method and cos code, %.1f s\n",
                         kTool, done, total, seconds_since(t0));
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
    if (const std::string why = write_json(sw_out, j); !why.empty()) return fail(2, why);
    return 0;
  }

  if (*pnr_cmd) {
    std::vector<cost::HwConfig> configs;
    if (const std::string e = load_configs(configs); !e.empty()) return fail(2, e);
    const cost::HwConfig* c = cost::find_config(configs, config_id);
    if (!c) return fail(2, "--config: no configuration '" + config_id + "' in " + configs_file);
    const cost::Device* d = cost::find_device(device_id);
    if (!d) return fail(2, "--device: expected hx8k or up5k, got '" + device_id + "'");
    if (!(flow.freq_mhz > 0 && flow.freq_mhz < 1000))
      return fail(2, "--freq: expected a target in MHz, 0 .. 1000");
    const cost::FlowResult r = cost::run_flow(*c, *d, flow);
    if (!r.pnr && r.does_not_fit.empty()) return fail(2, r.error);
    if (r.pnr)
      std::printf(
          "%s pnr: %s on %s: fmax %.2f MHz, %d cycles = %.1f ns; %d LC of %d, %d DSP, %d "
          "RAM; synthesis %.1f s, place and route %.1f s\n",
          kTool, c->id.c_str(), d->id.c_str(), r.pnr->fmax_mhz, c->latency(),
          c->latency() * 1000.0 / r.pnr->fmax_mhz, r.pnr->lc, r.pnr->lc_available, r.pnr->dsp,
          r.pnr->ram, r.synth_seconds, r.pnr_seconds);
    else
      std::printf("%s pnr: %s on %s: does not fit, needs %s\n", kTool, c->id.c_str(), d->id.c_str(),
                  r.does_not_fit.c_str());
    if (!pnr_out.empty()) {
      const nlohmann::json j = {{"tool", "brdf-cost pnr"},
                                {"config", cost::to_json(*c)},
                                {"device", d->id},
                                {"freq_target_mhz", flow.freq_mhz},
                                {"seed", flow.seed},
                                {"figures", r.pnr ? cost::to_json(*r.pnr) : nlohmann::json()},
                                {"does_not_fit", r.does_not_fit},
                                {"synth_seconds", r.synth_seconds},
                                {"pnr_seconds", r.pnr_seconds}};
      if (const std::string why = write_json(pnr_out, j); !why.empty()) return fail(2, why);
    }
    return 0;
  }

  if (*parse_cmd) {
    bool ok = false;
    const std::string text = read_text(report_file, ok);
    if (!ok) return fail(2, report_file + ": cannot read the report");
    std::string error;
    const auto f = cost::parse_nextpnr_report(text, report_file, "clk_i", error);
    if (!f) return fail(2, error);
    std::printf("%s: clock %s, fmax %.2f MHz, %d LC of %d, %d DSP, %d RAM\n", report_file.c_str(),
                f->clock.c_str(), f->fmax_mhz, f->lc, f->lc_available, f->dsp, f->ram);
    return 0;
  }

  if (*report_cmd) {
    ro.png = !no_png;
    std::string error;
    const int rc = cost::write_report(ro, error);
    if (rc != 0) return fail(rc, error);
    std::printf("%s report: wrote %s/report.md, sweep.csv, precision.csv%s\n", kTool,
                ro.out.c_str(), ro.png ? " and the plots" : "");
    return 0;
  }
  return 2;
}
