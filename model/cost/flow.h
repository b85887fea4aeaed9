// Place and route of one hardware configuration on one iCE40: its design
// (the block, the stream wrapper or the pow unit) in the timing harness
// (brdf_timing_harness.v, its shell brdf_timing_shell.v) through Yosys' synth_ice40 and
// nextpnr-ice40, and the figures of nextpnr's JSON report.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brdf/cli.h"
#include "config.h"

namespace brdf::cost {

// The devices of the sweep. The HX8K has no DSP blocks: its multipliers are
// LUTs. The UP5K's eight SB_MAC16 are used (synth_ice40 -dsp).
struct Device {
  std::string id;       // "hx8k", "up5k"
  std::string package;  // nextpnr --package
  bool dsp = false;
};
const std::vector<Device>& devices();
const Device* find_device(const std::string& id);

// What nextpnr reports for the harness's clock and the utilisation.
struct PnrFigures {
  std::string clock;  // the net name, e.g. "clk_i$SB_IO_IN_$glb_clk"
  double fmax_mhz = 0.0;
  int lc = 0, lc_available = 0;  // ICESTORM_LC: logic cells (LUT4 + flip-flop)
  int dsp = 0;                   // ICESTORM_DSP (SB_MAC16)
  int ram = 0;                   // ICESTORM_RAM (SB_RAM40_4K, 4 kbit each)
};

// Parses the text of nextpnr-ice40's --report file. The clock is the one
// entry of "fmax" whose name starts with clock_port (nextpnr adds suffixes;
// the constant nets it also lists are skipped). Nothing, and error set to
// one line ("<file>: <field>: expected ..."), when the report is malformed.
std::optional<PnrFigures> parse_nextpnr_report(const std::string& text, const std::string& file,
                                               const std::string& clock_port, std::string& error);

// The placer's seeds of every row by default. Fmax moves by a few percent
// from seed to seed (docs/cost.md, "Noise"); the best of the same seeds for
// every row compares like with like.
const std::vector<int>& default_seeds();
constexpr int kSeedMax = 2147483647;  // nextpnr's --seed is an int

// --seeds into seeds (default_seeds() unless given): increasing seeds
// 1..kSeedMax separated by commas, a parse error otherwise.
void add_seeds_option(cli::App& app, std::vector<int>& seeds);

struct FlowOptions {
  std::string yosys = "yosys";
  std::string nextpnr = "nextpnr-ice40";
  std::string rtl_dir;      // every *.v there is read
  std::string harness;      // brdf_timing_harness.v; brdf_timing_shell.v beside it is read too
  std::string work;         // the PROM image, netlist, logs and report go here
  double freq_mhz = 100.0;  // the target: above what any configuration reaches
  std::vector<int> seeds = default_seeds();  // nextpnr runs once per seed on one netlist
};

// One seed's place and route.
struct SeedRun {
  int seed = 0;
  double fmax_mhz = 0.0;
  double seconds = 0.0;
};

// The index of the run with the highest Fmax, the first of equals (the
// order the seeds were given in); runs is not empty.
size_t best_run(const std::vector<SeedRun>& runs);

struct FlowResult {
  std::optional<PnrFigures> pnr;  // the best seed's
  std::vector<SeedRun> runs;      // every seed's, in the order of FlowOptions::seeds
  int best_seed = 0;
  // When the design needs more of a resource than the device has (nextpnr:
  // "no BELs remaining"): e.g. "9 of 8 ICESTORM_DSP". A result, not an error;
  // the first seed tells (packing, before any placement), the others do not run.
  std::string does_not_fit;
  double synth_seconds = 0.0, pnr_seconds = 0.0;  // pnr: every seed's
  std::string error;  // one line when both pnr and does_not_fit are empty
};

// The arguments of Yosys' chparam on the harness's top for c's design
// (` -set Design "block" -set CosW 18 ...`; Pipeline and OutReg only when
// they are not 0), and the image files they name in work, (path, text), for
// run_flow to write. Nothing is written here; error set for an unknown pow
// configuration.
struct HarnessParams {
  std::string params;
  std::vector<std::pair<std::string, std::string>> images;
  std::string error;
};
HarnessParams harness_params(const HwConfig& c, const std::string& work);

// Writes <work>/<id>.hex (the configuration's PROM image; a pow row's two
// tables, <id>_log2.hex and <id>_exp2.hex), then runs Yosys once and nextpnr
// once per seed, with their logs in <work>/<id>-<device>.* (nextpnr's
// <work>/<id>-<device>-seed<seed>.*). Fmax is the best seed's.
FlowResult run_flow(const HwConfig& c, const Device& d, const FlowOptions& o);

// Runs argv with stdout and stderr into output_path; the exit status, or -1
// when it could not be started (error set).
int run_command(const std::vector<std::string>& argv, const std::string& output_path,
                std::string& error);

// The first line of a log that starts with "ERROR:" or holds ": ERROR: "
// (after a source's place), or "".
std::string first_error_line(const std::string& log_text);

// From a nextpnr log that failed for want of a resource, "<used> of
// <available> <cell type>" (its utilisation table); "" for any other failure.
std::string resource_overflow(const std::string& log_text);

}  // namespace brdf::cost
