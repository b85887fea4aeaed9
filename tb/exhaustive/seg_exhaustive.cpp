// brdf-seg-exhaustive: every (n, cos) input code, 2^10 x 2^18, through the
// Verilated segmented quadratic (rtl/brdf_seg.v, docs/seg.md), compared bit
// for bit with its golden model (brdf::seg::seg_unit) at the datapath's
// latency: spec_o, range_err_o and out_valid_o at every cycle.
//
// The image is checked first (brdf::seg::load_checked_seg_table: the
// manifest, the line count, the widths, the SHA-256; then every word equal
// to seg_table()) and handed to the RTL's PROMs, one copy per unit, so that
// a fault can be planted in one unit's copy alone (--fault-prom). With
// --prom-style case the units read the case ROM rom/seg/seg8.v instead,
// which has its words built in.
//
// The model is brdf_seg_lanes_<style> (written by tb/exhaustive/CMakeLists.txt):
// BRDF_SEG_LANES units side by side (BRDF_SEG_CASE_LANES with the case ROM),
// one eval() clocking all of them, checked by check_lanes (lane_check.h)
// as brdf-exhaustive's and brdf-pow-exhaustive's lanes are.
//
// --check-trace FILE checks instead a trace of another simulator's run of
// the unit (tb/icarus/brdf_seg_tb.v under Icarus, trace_check.h).
//
// Exit: 0 all equal, 1 a mismatch (or an image that differs from
// seg_table()), 2 bad usage or an unreadable/malformed image or trace.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "Vbrdf_seg_lanes_case.h"
#include "Vbrdf_seg_lanes_file.h"
#include "brdf/cli.h"
#include "brdf/datapath.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/pow_image.h"
#include "brdf/seg_image.h"
#include "brdf/seg_unit.h"
#include "brdf/verilated_block.h"
#include "lane_check.h"
#include "trace_check.h"

namespace {

namespace fmt = brdf::fmt;
namespace sg = brdf::seg;
namespace vl = brdf::verilated;

using namespace brdf::exhaustive;  // NOLINT: the checks' shared vocabulary

constexpr const char* kTool = "brdf-seg-exhaustive";
constexpr int kFileLanes = BRDF_SEG_LANES;
constexpr int kCaseLanes = BRDF_SEG_CASE_LANES;

struct Shared {
  std::vector<uint64_t> table;  // seg_table(), equal to the checked image
  std::optional<LaneFault> fault;
  std::atomic<bool> stop{false};
};

// The first evaluation (each "file" PROM reads its lane's own copy of the
// image, the fault in its lane's), then the reset. The number of PROMs that
// asked: 0 for the case ROM and a mutant netlist, which have their words
// built in.
template <typename Model, int kLanes>
int start_units(const Shared& sh, Model& m) {
  std::vector<vl::PromImage> images;
  for (int l = 0; l < kLanes; ++l) {
    std::vector<uint64_t> words = sh.table;
    if (sh.fault && sh.fault->lane == l)
      words.at(static_cast<size_t>(sh.fault->address)) ^= uint64_t{1} << sh.fault->bit;
    images.push_back(vl::PromImage::of_text(brdf::pow::hex_image(words, sg::kWordBits)));
  }
  return start_model(m, [&images](const char* scope) {
    const int lane = lane_of_scope(scope);
    return lane >= 0 && lane < kLanes ? images[static_cast<size_t>(lane)].path() : std::string();
  });
}

template <typename Model, int kLanes>
void run_units(Shared& sh, Job& job) {
  VerilatedContext context;
  Model m(&context, "TOP");
  const int asked = start_units<Model, kLanes>(sh, m);
  if (asked == 0 && sh.fault) {
    job.refused = "--fault-prom: this model's PROMs have their words built in";
  } else if (asked != 0 && asked != kLanes) {
    job.refused = "the Verilated model's PROMs did not each ask for one image";
  } else {
    // The latency the datapath description gives: the run proves it.
    const int latency[1] = {brdf::find_datapath("seg").configuration(sg::kConfigId).latency};
    const auto golden = [&sh](uint32_t n_bits) {
      const uint32_t n = sg::map_n(n_bits);
      const bool range_err = brdf::fixed::range_error(n_bits);
      return [&sh, n, range_err](int, uint32_t cos) {
        const uint32_t c = brdf::fixed::rg2_saturate(brdf::fixed::decode_cos(cos));
        return pack(sg::seg_spec(sh.table, n, c), range_err, false);
      };
    };
    static const std::vector<uint32_t> codes = [] {
      std::vector<uint32_t> all(kCosCodes);
      for (uint32_t c = 0; c < kCosCodes; ++c) all[c] = c;
      return all;
    }();
    check_lanes<kLanes, 1, sg::kLatency>(m, latency, codes, golden, sh.stop, job);
  }
  m.final();
}

// The golden model alone over the same codes: the reference speed.
uint32_t run_golden(const Shared& sh, uint32_t n_lo, uint32_t n_hi) {
  uint32_t sum = 0;
  for (uint32_t n = n_lo; n <= n_hi; ++n)
    for (uint32_t cos = 0; cos < kCosCodes; ++cos) {
      const sg::SegResult r = sg::seg_unit(sh.table, n, cos);
      sum += pack(r.spec, r.range_err, in_valid_of(n, cos));
    }
  return sum;
}

int usage_error(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

struct Options : LaneRunOptions {
  std::string rom_dir = std::string(BRDF_ROM_DIR) + "/seg";
  std::string prom_style = "file";
};

// The command line into o: the exit status when the run ends here.
std::optional<int> parse_options(int argc, char** argv, Options& o) {
  brdf::cli::App app{
      "Drives every (n, cos) code through the Verilated segmented quadratic and compares each "
      "output with its golden model (docs/seg.md)."};
  app.exit_codes(
      "0 all equal, 1 a mismatch (or an image that differs from seg_table()), 2 bad usage or "
      "an unreadable or malformed image or trace.");
  app.add_option("--rom-dir", o.rom_dir, "directory of the image seg8.hex and seg8.json")
      ->capture_default_str();
  add_n_range(app, o.n_range);
  app.add_option("--prom-style", o.prom_style,
                 "file (the checked image, a copy per unit) or case (rom/seg/seg8.v)")
      ->capture_default_str()
      ->check(brdf::cli::IsMember({"file", "case"}));
  app.add_option("--fault-prom", o.fault_text,
                 "ADDR:BIT: flip that bit of one unit's copy of the image after the check "
                 "(shows that a corrupted word is caught)");
  add_lane_run_options(app, o, kFileLanes, "--fault-prom",
                       "FILE: check a trace of brdf_seg_tb.v, another simulator's run of the unit");
  return brdf::cli::parse(app, argc, argv, kTool);
}

// The image in o.rom_dir, checked and equal to seg_table(), into sh.table;
// --fault-prom into sh.fault. 0, or the exit status.
int load_image(const Options& o, Shared& sh) {
  const sg::LoadedSegTable img = sg::load_checked_seg_table(o.rom_dir);
  if (!img.error.empty()) return usage_error(img.error);
  sh.table = sg::seg_table();
  for (size_t i = 0; i < sh.table.size(); ++i)
    if (img.words[i] != sh.table[i]) {
      std::fprintf(stderr,
                   "%s: %s: word at address %zu is 0x%014llx, seg_table() gives 0x%014llx\n", kTool,
                   img.path.c_str(), i, static_cast<unsigned long long>(img.words[i]),
                   static_cast<unsigned long long>(sh.table[i]));
      return 1;
    }
  std::printf("%s: image %s: %d words, equal to seg_table()\n", kTool, img.path.c_str(),
              sg::kPromDepth);
  const std::string why =
      parse_lane_fault(o.fault_text, o.fault_lane, sg::kPromDepth, sg::kWordBits, sh.fault);
  return why.empty() ? 0 : usage_error(why);
}

// The units of the chosen style over the jobs: the run's time, or the exit status.
int run_style(const Options& o, Shared& sh, std::vector<Job>& jobs, double& rtl_s) {
  const bool use_case = o.prom_style == "case";
  if (use_case && sh.fault) return usage_error("--fault-prom: the case ROM has its words built in");
  const int lanes = use_case ? kCaseLanes : kFileLanes;
  std::printf(
      "%s: RTL: %d lanes of brdf_seg, %s PROM%s\n", kTool, lanes, o.prom_style.c_str(),
      sh.fault ? (", fault planted in lane " + std::to_string(sh.fault->lane) + "'s copy").c_str()
               : "");
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  brdf::parallel_for(jobs.size(), jobs.size(), [&](size_t i) {
    if (use_case)
      run_units<Vbrdf_seg_lanes_case, kCaseLanes>(sh, jobs[i]);
    else
      run_units<Vbrdf_seg_lanes_file, kFileLanes>(sh, jobs[i]);
  });
  rtl_s = brdf::seconds_since(t0);
  for (const Job& j : jobs)
    if (!j.refused.empty()) return usage_error(j.refused);
  for (const Job& j : jobs) {
    if (!j.mismatch) continue;
    const Mismatch& mm = *j.mismatch;
    std::fprintf(stderr,
                 "%s: mismatch at n=%u cos=0x%05x in lane %d (output cycle %llu of n %u..%u): "
                 "expected %s, got %s\n",
                 kTool, mm.n, mm.cos, mm.unit, static_cast<unsigned long long>(mm.cycle), j.n_lo,
                 j.n_hi, describe(mm.expected).c_str(), describe(mm.got).c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = parse_options(argc, argv, o)) return *rc;
  uint32_t n_lo = 0, n_hi = fmt::kPromDepth - 1;
  if (const std::string why = parse_n_range(o.n_range, n_lo, n_hi); !why.empty())
    return usage_error(why);
  Shared sh;
  if (const int rc = load_image(o, sh); rc != 0) return rc;
  if (!o.check_trace.empty()) {
    if (const std::string why = o.trace_conflict("--fault-prom"); !why.empty())
      return usage_error(why);
    return check_trace_file(
        kTool, sg::kConfigId, o.check_trace, sg::kLatency,
        [&sh](uint32_t n, uint32_t cos) { return sg::seg_unit(sh.table, n, cos); });
  }
  std::vector<Job> jobs = split_jobs(n_lo, n_hi, o.threads);
  double rtl_s = 0;
  if (const int rc = run_style(o, sh, jobs, rtl_s); rc != 0) return rc;
  uint64_t vectors = 0;
  for (const Job& j : jobs) vectors += j.vectors;
  std::printf("%s: %llu vectors (n %u..%u x %u cos codes), all equal\n", kTool,
              static_cast<unsigned long long>(vectors), n_lo, n_hi, kCosCodes);
  std::printf("%s: RTL + golden: %.2f s on %zu thread(s)\n", kTool, rtl_s, jobs.size());
  if (!o.time_golden) return 0;
  const GoldenAlone g =
      time_golden_alone(jobs, [&](uint32_t lo, uint32_t hi) { return run_golden(sh, lo, hi); });
  std::printf("%s: golden alone %.2f s (checksum %08x); RTL run / golden = %.1f\n", kTool,
              g.seconds, g.checksum, rtl_s / g.seconds);
  return 0;
}
