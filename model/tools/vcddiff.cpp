// brdf-vcddiff: compares two waveforms cycle by cycle (docs/waveforms.md).
//
//   brdf-vcddiff EXPECTED GOT [--scope-a P] [--scope-b P] [--only-shared]
//                [--clock NAME | --period TIME] [--max-diffs N]
//
// Exit 0: the same; 1: different (the first differences and a summary on
// stdout); 2: bad usage or an unreadable file (one line on stderr naming the
// file and, where it applies, the line).
#include <cstdio>
#include <string>

#include "brdf/cli.h"
#include "compare.h"
#include "diff_report.h"
#include "wave_io.h"

namespace {

constexpr const char* kTool = "brdf-vcddiff";

int bad_input(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

// "file:line: " or "file: ".
std::string where(const std::string& file, const brdf::wave::ParseResult& r) {
  return file + (r.line ? ":" + std::to_string(r.line) : "") + ": ";
}

}  // namespace

int main(int argc, char** argv) {
  brdf::cli::App app{
      "Compares two waveforms (.vcd, or .fst through fst2vcd) cycle by cycle: signals matched "
      "by hierarchical name, values as bit vectors of their width, sampled at every rising "
      "edge of a clock (or every --period). Ignores $date, $version, comments, identifier "
      "codes and declaration order."};
  app.exit_codes("0 the same, 1 different, 2 bad usage or input.");
  std::string file_a, file_b;
  brdf::wave::CompareOptions opt;
  size_t max_diffs = 10;
  app.add_option("EXPECTED", file_a, "the reference waveform (A)")->required();
  app.add_option("GOT", file_b, "the waveform under test (B)")->required();
  app.add_option("--scope-a", opt.scope_a,
                 "compare only A's signals below this scope, by their names below it "
                 "(e.g. TOP.brdf_block)");
  app.add_option("--scope-b", opt.scope_b, "the same for B (e.g. SystemC.brdf_block)");
  app.add_flag("--only-shared,--ignore-missing", opt.ignore_missing,
               "signals in one file only are listed in the summary, not a difference");
  auto* clock = app.add_option("--clock", opt.clock,
                               "the 1-bit clock, named below the scope (default: the "
                               "shallowest signal named clk or clk_i)");
  app.add_option("--period", opt.period,
                 "sample every TIME instead of at clock edges: 10ns, or a number of A's "
                 "time units")
      ->excludes(clock);
  app.add_option("--max-diffs", max_diffs, "differences printed (one line per signal)")
      ->capture_default_str();
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;

  const brdf::wave::ParseResult a = brdf::wave::read_waveform(file_a);
  if (!a.ok()) return bad_input(where(file_a, a) + a.error);
  const brdf::wave::ParseResult b = brdf::wave::read_waveform(file_b);
  if (!b.ok()) return bad_input(where(file_b, b) + b.error);

  const brdf::wave::CompareResult r = brdf::wave::compare(a.wave, b.wave, opt);
  if (!r.error.empty()) {
    const std::string& file = r.error_file == 2 ? file_b : file_a;
    return bad_input(r.error_file ? file + ": " + r.error : r.error);
  }
  if (r.compared == 0)
    return bad_input(file_a + ", " + file_b +
                     ": no signal names in common (check --scope-a and --scope-b)");

  return brdf::wave::print_comparison(kTool, {file_a, file_b, a.wave, b.wave}, opt, r, max_diffs)
             ? 0
             : 1;
}
