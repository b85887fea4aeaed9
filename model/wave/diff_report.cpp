#include "diff_report.h"

#include <cinttypes>
#include <cstdio>

namespace brdf::wave {

bool print_comparison(const std::string& tool, const ComparedFiles& files,
                      const CompareOptions& opt, const CompareResult& r, size_t max_diffs) {
  const char* kTool = tool.c_str();
  const std::string& file_a = files.path_a;
  const std::string& file_b = files.path_b;
  const Waveform& a = files.a;
  const Waveform& b = files.b;
  std::string scopes;
  if (!opt.scope_a.empty() || !opt.scope_b.empty())
    scopes = " (A below '" + opt.scope_a + "', B below '" + opt.scope_b + "')";
  std::printf("%s: %s vs %s%s: %zu signals over %" PRIu64 " cycles, sampled %s\n", kTool,
              file_a.c_str(), file_b.c_str(), scopes.c_str(), r.compared, r.cycles,
              r.sampling.c_str());

  size_t printed = 0;
  for (const Difference& d : r.differences) {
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
      std::string at = format_time(d.time_a, a);
      const std::string at_b = format_time(d.time_b, b);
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
  for (const Difference& d : r.differences) differing += d.note.rfind("only", 0) != 0;
  const std::string missing = std::to_string(r.only_a.size()) + " only in A, " +
                              std::to_string(r.only_b.size()) + " only in B" +
                              (opt.ignore_missing ? " (ignored)" : "");
  if (r.same()) {
    std::printf("%s: same: %zu signals equal over %" PRIu64 " cycles; %s\n", kTool, r.compared,
                r.cycles, missing.c_str());
    return true;
  }
  std::string first;
  for (const Difference& d : r.differences)
    if (d.note.empty()) {
      first = " (first at cycle " + std::to_string(d.cycle) + ")";
      break;
    }
  std::printf("%s: different: %zu of %zu signals differ%s; %s\n", kTool, differing, r.compared,
              first.c_str(), missing.c_str());
  return false;
}

}  // namespace brdf::wave
