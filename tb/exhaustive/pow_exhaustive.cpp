// brdf-pow-exhaustive: every (n, cos) input code, 2^10 x 2^18, through the
// Verilated log2/exp2 pow unit (rtl/brdf_pow.v) of every configuration,
// compared bit for bit with its golden model (brdf::pow::pow_unit, through
// PowEvaluator) at the configuration's latency: spec_o, range_err_o and
// out_valid_o at every cycle. docs/pow.md.
//
// The tables are checked first (brdf::pow::load_checked_pow_tables: the
// manifest, the line count, the widths, the SHA-256; then every word equal
// to pow_tables()) and handed to the RTL's ROMs, one copy per unit, so that
// a fault can be planted in one unit's copy alone (--fault-table).
//
// The model is brdf_pow_lanes (written by tb/exhaustive/CMakeLists.txt):
// BRDF_POW_LANES units of each configuration side by side, one eval()
// clocking all of them; lane l of every configuration takes the cos codes
// l, l + lanes, ... of every n, as brdf-exhaustive's lanes do.
//
// --check-trace ID:FILE checks instead a trace of another simulator's run
// of the unit (tb/icarus/brdf_pow_tb.v under Icarus: every edge's inputs and
// the outputs after it) against configuration ID's golden model, line by
// line, at the latency the model defines.
//
// Exit: 0 all equal, 1 a mismatch (or a table that differs from
// pow_tables()), 2 bad usage or an unreadable/malformed table or trace.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "Vbrdf_pow_lanes.h"
#include "brdf/cli.h"
#include "brdf/datapath.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/pow_image.h"
#include "brdf/pow_unit.h"
#include "brdf/verilated_block.h"
#include "brdf/verilated_pow.h"
#include "lane_check.h"
#include "pow_models.h"  // BRDF_POW_MODELS(X): X(id, index), the model's configurations
#include "trace_check.h"

namespace {

namespace fmt = brdf::fmt;
namespace pw = brdf::pow;
namespace vl = brdf::verilated;

using namespace brdf::exhaustive;  // NOLINT: the checks' shared vocabulary

constexpr const char* kTool = "brdf-pow-exhaustive";
constexpr int kLanes = BRDF_POW_LANES;  // per configuration
constexpr int kConfigs = BRDF_POW_CONFIG_COUNT;
constexpr int kUnits = kConfigs * kLanes;  // unit k * kLanes + l
// The configurations whose units are a mutant netlist (the mutation run,
// docs/mutation.md): their tables are built in, and their ROMs ask for none.
constexpr unsigned kNetlists = BRDF_POW_NETLIST_MASK;
constexpr bool is_netlist(int k) { return ((kNetlists >> k) & 1u) != 0; }
constexpr int asking_roms() {
  int roms = 0;
  for (int k = 0; k < kConfigs; ++k) roms += is_netlist(k) ? 0 : 2 * kLanes;
  return roms;
}

// The configurations of the model, in the order of its units.
const char* const kModelIds[kConfigs] = {
#define BRDF_POW_ID(cfg_id, index) #cfg_id,
    BRDF_POW_MODELS(BRDF_POW_ID)
#undef BRDF_POW_ID
};

struct Fault {
  int config = 0;  // index in the model
  vl::PowTable table = vl::PowTable::kNone;
  int segment = 0;
  int bit = 0;
  int lane = 0;
};

struct Shared {
  std::vector<pw::PowEvaluator> golden;  // per configuration of the model
  std::optional<Fault> fault;
  std::atomic<bool> stop{false};
};

// The hex text of a table as one unit's copy of it: the fault flipped in.
std::string table_text(const pw::TableFields& tf, std::vector<uint64_t> words,
                       const std::optional<Fault>& fault, int config, vl::PowTable which,
                       int lane) {
  if (fault && fault->config == config && fault->table == which && fault->lane == lane)
    words.at(static_cast<size_t>(fault->segment)) ^= uint64_t{1} << fault->bit;
  return pw::table_hex(tf, words);
}

// The configuration of the unit whose ROM asks: "cfg_<id>." in its scope.
int config_of_scope(const char* scope) {
  for (int k = 0; k < kConfigs; ++k)
    if (std::strstr(scope, (std::string(".cfg_") + kModelIds[k] + ".").c_str()) != nullptr)
      return k;
  return -1;
}

// The first evaluation (each ROM of each unit reads its own copy), then the
// reset. False unless every ROM of the RTL asked once.
bool start_units(const Shared& sh, Vbrdf_pow_lanes& m) {
  std::vector<vl::PromImage> log2, exp2;  // per unit
  for (int k = 0; k < kConfigs; ++k) {
    const pw::PowConfig& cfg = sh.golden[k].config();
    const pw::PowTables& t = sh.golden[k].tables();
    for (int l = 0; l < kLanes; ++l) {
      log2.push_back(vl::PromImage::of_text(
          table_text(pw::log2_fields(cfg), t.log2, sh.fault, k, vl::PowTable::kLog2, l)));
      exp2.push_back(vl::PromImage::of_text(
          table_text(pw::exp2_fields(cfg), t.exp2, sh.fault, k, vl::PowTable::kExp2, l)));
    }
  }
  int asked = 0;
  start_model(m, [&](const char* scope) {
    const vl::PowRom rom = vl::pow_rom_of_scope(scope);
    const int k = config_of_scope(scope);
    if (k < 0 || is_netlist(k) || rom.lane < 0 || rom.lane >= kLanes ||
        rom.table == vl::PowTable::kNone)
      return std::string();
    ++asked;
    const size_t u = static_cast<size_t>(k * kLanes + rom.lane);
    return rom.table == vl::PowTable::kLog2 ? log2[u].path() : exp2[u].path();
  });
  return asked == asking_roms();
}

void run_units(Shared& sh, Job& job) {
  VerilatedContext context;
  Vbrdf_pow_lanes m(&context, "TOP");
  if (!start_units(sh, m)) {
    job.refused = "the Verilated model's ROMs did not each ask for one table";
    m.final();
    return;
  }
  // Each configuration's latency as the datapath description gives it: the
  // run proves it.
  const brdf::Datapath& pow = brdf::find_datapath("pow");
  int latency[kConfigs];
  for (int k = 0; k < kConfigs; ++k) latency[k] = pow.configuration(kModelIds[k]).latency;
  static const std::vector<uint32_t> codes = [] {
    std::vector<uint32_t> all(kCosCodes);
    for (uint32_t c = 0; c < kCosCodes; ++c) all[c] = c;
    return all;
  }();
  const auto golden = [&sh](uint32_t n) {
    const uint32_t n_mapped = pw::map_n(n);
    const bool range_err = brdf::fixed::range_error(n);
    return [&sh, n_mapped, range_err](int k, uint32_t cos) {
      const uint32_t c = brdf::fixed::rg2_saturate(brdf::fixed::decode_cos(cos));
      return pack(sh.golden[k].spec(c, n_mapped), range_err, false);
    };
  };
  check_lanes<kLanes, kConfigs, 64>(m, latency, codes, golden, sh.stop, job);
  m.final();
}

// One configuration's golden model alone over the same codes: the reference speed.
uint32_t run_golden(const pw::PowEvaluator& golden, uint32_t n_lo, uint32_t n_hi) {
  uint32_t sum = 0;
  for (uint32_t n = n_lo; n <= n_hi; ++n)
    for (uint32_t cos = 0; cos < kCosCodes; ++cos) {
      const pw::PowResult r = golden(n, cos);
      sum += pack(r.spec, r.range_err, in_valid_of(n, cos));
    }
  return sum;
}

int usage_error(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

struct Options : LaneRunOptions {
  std::string rom_dir = std::string(BRDF_ROM_DIR) + "/pow";
};

// Every word of the loaded tables equal to pow_tables(): 0, or 1 after saying which differs.
int compare_tables(const pw::PowConfig& cfg, const pw::LoadedPowTables& img,
                   const pw::PowTables& golden) {
  const struct {
    const std::string& path;
    const std::vector<uint64_t>& got;
    const std::vector<uint64_t>& want;
    int bits;
  } tables[] = {{img.log2_path, img.tables.log2, golden.log2, pw::log2_fields(cfg).word_bits()},
                {img.exp2_path, img.tables.exp2, golden.exp2, pw::exp2_fields(cfg).word_bits()}};
  for (const auto& [path, got, want, bits] : tables)
    for (size_t i = 0; i < want.size(); ++i)
      if (got[i] != want[i]) {
        std::fprintf(
            stderr, "%s: %s: word of segment %zu is 0x%0*llx, pow_tables() gives 0x%0*llx\n", kTool,
            path.c_str(), i, (bits + 3) / 4, static_cast<unsigned long long>(got[i]),
            (bits + 3) / 4, static_cast<unsigned long long>(want[i]));
        return 1;
      }
  return 0;
}

// --fault-table ID:TABLE:SEGMENT:BIT: 0, or 2 after saying why.
int parse_fault(const Options& o, const Shared& sh, std::optional<Fault>& fault) {
  if (o.fault_text.empty()) return 0;
  const std::string& t = o.fault_text;
  const size_t c1 = t.find(':');
  const size_t c2 = c1 == std::string::npos ? c1 : t.find(':', c1 + 1);
  const std::string id = t.substr(0, c1);
  const std::string table = c1 == std::string::npos ? "" : t.substr(c1 + 1, c2 - c1 - 1);
  int k = -1;
  for (int i = 0; i < kConfigs; ++i)
    if (id == kModelIds[i]) k = i;
  int segment = -1, bit = -1;
  if (c2 != std::string::npos)
    if (const auto pair = brdf::cli::parse_unsigned_pair(t.substr(c2 + 1), ':', INT32_MAX)) {
      segment = static_cast<int>(pair->first);
      bit = static_cast<int>(pair->second);
    }
  const bool log2 = table == "log2";
  const pw::TableFields tf = k < 0  ? pw::TableFields{}
                             : log2 ? pw::log2_fields(sh.golden[k].config())
                                    : pw::exp2_fields(sh.golden[k].config());
  if (k < 0 || (!log2 && table != "exp2") || segment < 0 || segment >= tf.depth() || bit < 0 ||
      bit >= tf.word_bits())
    return usage_error(
        "--fault-table: expected ID:log2|exp2:SEGMENT:BIT with ID a configuration, "
        "SEGMENT and BIT within its table, got '" +
        t + "'");
  if (is_netlist(k))
    return usage_error("--fault-table: the units of " + id +
                       " are a mutant netlist with its tables built in");
  fault = Fault{k, log2 ? vl::PowTable::kLog2 : vl::PowTable::kExp2, segment, bit, o.fault_lane};
  return 0;
}

// --check-trace ID:FILE: a trace of tb/icarus/brdf_pow_tb.v against
// configuration ID's golden model (trace_check.h).
int check_trace(const Shared& sh, const std::string& text) {
  const size_t colon = text.find(':');
  const std::string id = text.substr(0, colon);
  int k = -1;
  for (int i = 0; i < kConfigs; ++i)
    if (id == kModelIds[i]) k = i;
  if (colon == std::string::npos || k < 0 || colon + 1 == text.size())
    return usage_error("--check-trace: expected ID:FILE with ID a configuration, got '" + text +
                       "'");
  const pw::PowEvaluator& golden = sh.golden[k];
  return check_trace_file(kTool, id, text.substr(colon + 1), golden.config().latency,
                          [&golden](uint32_t n, uint32_t cos) { return golden(n, cos); });
}

}  // namespace

// The command line into o: the exit status when the run ends here.
std::optional<int> parse_options(int argc, char** argv, Options& o) {
  brdf::cli::App app{
      "Drives every (n, cos) code through the Verilated log2/exp2 pow unit of every "
      "configuration and compares each output with its golden model (docs/pow.md)."};
  app.exit_codes(
      "0 all equal, 1 a mismatch (or a table that differs from its golden one), 2 bad usage or "
      "an unreadable or malformed table or trace.");
  app.add_option("--rom-dir", o.rom_dir,
                 "directory of the tables <id>_log2.hex, <id>_exp2.hex, <id>.json")
      ->capture_default_str();
  add_n_range(app, o.n_range);
  app.add_option(
      "--fault-table", o.fault_text,
      "ID:TABLE:SEGMENT:BIT (TABLE log2 or exp2): flip that bit of one unit's copy of "
      "configuration ID's table after the check (shows that a corrupted word is caught)");
  add_lane_run_options(
      app, o, kLanes, "--fault-table",
      "ID:FILE: check a trace of brdf_pow_tb.v, another simulator's run of configuration ID");
  return brdf::cli::parse(app, argc, argv, kTool);
}

// Every configuration of the model: in pow_configs(), its tables checked
// and equal to pow_tables(), its golden model in sh. 0, or the exit status.
int load_configs(const Options& o, Shared& sh) {
  for (const char* id : kModelIds) {
    const pw::PowConfig* cfg = pw::find_pow_config(id);
    if (cfg == nullptr)
      return usage_error(std::string("the model's configuration ") + id +
                         " is not in pow_configs(); rebuild");
    const pw::LoadedPowTables img = pw::load_checked_pow_tables(*cfg, o.rom_dir);
    if (!img.error.empty()) return usage_error(img.error);
    const pw::PowTables golden_tables = pw::pow_tables(*cfg);
    if (const int rc = compare_tables(*cfg, img, golden_tables); rc != 0) return rc;
    std::printf("%s: %s: tables %s, %s: %d + %d words, equal to pow_tables()\n", kTool, id,
                img.log2_path.c_str(), img.exp2_path.c_str(), pw::log2_fields(*cfg).depth(),
                pw::exp2_fields(*cfg).depth());
    sh.golden.emplace_back(*cfg, golden_tables);
  }
  return 0;
}

// Each golden model alone over the jobs' codes, and the ratio to rtl_s.
void time_golden(const Shared& sh, const std::vector<Job>& jobs, double rtl_s) {
  double golden_s = 0;
  for (int k = 0; k < kConfigs; ++k) {
    const GoldenAlone g = time_golden_alone(
        jobs, [&](uint32_t lo, uint32_t hi) { return run_golden(sh.golden[k], lo, hi); });
    std::printf("%s: %s: golden alone %.2f s (checksum %08x)\n", kTool, kModelIds[k], g.seconds,
                g.checksum);
    golden_s += g.seconds;
  }
  std::printf("%s: golden alone, every configuration: %.2f s; RTL run / golden = %.1f\n", kTool,
              golden_s, rtl_s / golden_s);
}

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = parse_options(argc, argv, o)) return *rc;

  uint32_t n_lo = 0, n_hi = fmt::kPromDepth - 1;
  if (const std::string why = parse_n_range(o.n_range, n_lo, n_hi); !why.empty())
    return usage_error(why);

  Shared sh;
  if (const int rc = load_configs(o, sh); rc != 0) return rc;
  if (!o.check_trace.empty()) {
    if (const std::string why = o.trace_conflict("--fault-table"); !why.empty())
      return usage_error(why);
    return check_trace(sh, o.check_trace);
  }
  if (const int rc = parse_fault(o, sh, sh.fault); rc != 0) return rc;
  std::printf("%s: RTL: %d lanes of brdf_pow per configuration, %d configurations in one model%s\n",
              kTool, kLanes, kConfigs,
              sh.fault ? (std::string(", fault planted in ") + kModelIds[sh.fault->config] +
                          " lane " + std::to_string(sh.fault->lane) + "'s copy")
                             .c_str()
                       : "");
  std::fflush(stdout);

  std::vector<Job> jobs = split_jobs(n_lo, n_hi, o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  brdf::parallel_for(jobs.size(), jobs.size(), [&](size_t i) { run_units(sh, jobs[i]); });
  const double rtl_s = brdf::seconds_since(t0);
  for (const Job& j : jobs)
    if (!j.refused.empty()) return usage_error(j.refused);
  for (const Job& j : jobs) {
    if (!j.mismatch) continue;
    const Mismatch& mm = *j.mismatch;
    std::fprintf(stderr,
                 "%s: %s: mismatch at n=%u cos=0x%05x in lane %d (output cycle %llu of n %u..%u): "
                 "expected %s, got %s\n",
                 kTool, kModelIds[mm.unit / kLanes], mm.n, mm.cos, mm.unit % kLanes,
                 static_cast<unsigned long long>(mm.cycle), j.n_lo, j.n_hi,
                 describe(mm.expected).c_str(), describe(mm.got).c_str());
    return 1;
  }
  uint64_t vectors = 0;
  for (const Job& j : jobs) vectors += j.vectors;
  for (const char* id : kModelIds)
    std::printf("%s: %s: %llu vectors (n %u..%u x %u cos codes), all equal\n", kTool, id,
                static_cast<unsigned long long>(vectors), n_lo, n_hi, kCosCodes);
  std::printf("%s: RTL + golden, every configuration: %.2f s on %zu thread(s)\n", kTool, rtl_s,
              jobs.size());
  if (o.time_golden) time_golden(sh, jobs, rtl_s);
  return 0;
}
