// brdf-vcddiff: compares two waveforms cycle by cycle (docs/waveforms.md).
//
//   brdf-vcddiff EXPECTED GOT [--scope-a P] [--scope-b P] [--only-shared]
//                [--clock NAME | --period TIME] [--max-diffs N]
//
// Exit 0: the same; 1: different (the first differences and a summary on
// stdout); 2: bad usage or an unreadable file (one line on stderr naming the
// file and, where it applies, the line).
#include <CLI/CLI.hpp>
#include <cinttypes>
#include <cstdio>
#include <string>

#include "compare.h"
#include "wave_io.h"

namespace {

constexpr const char* kTool = "brdf-vcddiff";

int bad_input(const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", kTool, what.c_str());
  return 2;
}

// "file:line: " or "file: ".
std::string where(const std::string& file, const brdf::wave::ParseResult& r) {
  return file + (r.line ? ":" + std::to_string(r.line) : "") + ": ";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Compares two waveforms (.vcd, or .fst through fst2vcd) cycle by cycle: signals matched "
      "by hierarchical name, values as bit vectors of their width, sampled at every rising "
      "edge of a clock (or every --period). Ignores $date, $version, comments, identifier "
      "codes and declaration order. Exit 0: the same; 1: different; 2: bad input."};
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    return bad_input(e.what());
  }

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

  std::string scopes;
  if (!opt.scope_a.empty() || !opt.scope_b.empty())
    scopes = " (A below '" + opt.scope_a + "', B below '" + opt.scope_b + "')";
  std::printf("%s: %s vs %s%s: %zu signals over %" PRIu64 " cycles, sampled %s\n", kTool,
              file_a.c_str(), file_b.c_str(), scopes.c_str(), r.compared, r.cycles,
              r.sampling.c_str());

  size_t printed = 0;
  for (const brdf::wave::Difference& d : r.differences) {
    if (printed++ == max_diffs) {
      std::printf("  ... %zu more\n", r.differences.size() - max_diffs);
      break;
    }
    if (d.note == "only in A" || d.note == "only in B") {
      const bool in_a = d.note == "only in A";
      std::printf("  %s: cycle 0: only in %s, missing from %s\n", d.name.c_str(),
                  (in_a ? file_a : file_b).c_str(), (in_a ? file_b : file_a).c_str());
    } else if (!d.note.empty()) {
      std::printf("  %s: cycle 0: %s\n", d.name.c_str(), d.note.c_str());
    } else {
      std::string at = brdf::wave::format_time(d.time_a, a.wave);
      const std::string at_b = brdf::wave::format_time(d.time_b, b.wave);
      if (at_b != at) at += " in A, " + at_b + " in B";
      std::printf("  %s: cycle %" PRIu64 ", time %s: expected %s, got %s (differs in %" PRIu64
                  " cycle%s)\n",
                  d.name.c_str(), d.cycle, at.c_str(), d.expected.c_str(), d.got.c_str(),
                  d.cycles_differ, d.cycles_differ == 1 ? "" : "s");
    }
  }
  if (r.cycles_a != r.cycles_b)
    std::printf("  cycles: %" PRIu64 " in %s, %" PRIu64 " in %s\n", r.cycles_a, file_a.c_str(),
                r.cycles_b, file_b.c_str());

  size_t differing = 0;
  for (const brdf::wave::Difference& d : r.differences) differing += d.note.rfind("only", 0) != 0;
  const std::string missing = std::to_string(r.only_a.size()) + " only in A, " +
                              std::to_string(r.only_b.size()) + " only in B" +
                              (opt.ignore_missing ? " (ignored)" : "");
  if (r.same()) {
    std::printf("%s: same: %zu signals equal over %" PRIu64 " cycles; %s\n", kTool, r.compared,
                r.cycles, missing.c_str());
    return 0;
  }
  std::string first;
  for (const brdf::wave::Difference& d : r.differences)
    if (d.note.empty()) {
      first = " (first at cycle " + std::to_string(d.cycle) + ")";
      break;
    }
  std::printf("%s: different: %zu of %zu signals differ%s; %s\n", kTool, differing, r.compared,
              first.c_str(), missing.c_str());
  return 1;
}
