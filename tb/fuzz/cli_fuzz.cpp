// A libFuzzer target for one command-line tool (docs/robustness.md): the
// input becomes the tool's arguments (and optionally an input file), the
// real binary runs as a child process in a fresh directory, and the run must
// keep the project's CLI contract:
//   - it ends by itself with exit 0, 1 or 2 (no signal, no sanitizer report,
//     no other code);
//   - exit 2 (bad input): exactly one line on stderr, "TOOL: ...", and the
//     directory exactly as it was;
//   - whatever the exit, no temporary file left behind.
// A run that outlives the child timeout is killed and not held against the
// tool (a valid argument list may ask for minutes of work).
//
// Input: one argument per line; a line "%%" or "%% NAME" ends them, and the
// rest of the input becomes the file "in" (or NAME) in the run directory.
// Arguments holding '/' or NUL are refused, so a run reads and writes only
// its own directory and the one above it (the work root, wiped every run);
// the fixture files of the tool (kCliTarget.fixtures, '|'-separated) are
// copied in first.
//
// Coverage of the child is not visible to libFuzzer; instead each distinct
// outcome (exit code, stderr with the echoed arguments and numbers masked,
// the files written) sets one of libFuzzer's extra counters, so inputs that
// reach a new error message or a new output are kept.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli_fuzz_target.h"
#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using brdf::fuzz::ChildResult;

constexpr size_t kMaxArgs = 64;
// Outcomes seen, as libFuzzer's extra coverage counters (ELF section; in a
// plain replay build the array is just an array).
__attribute__((used, section("__libfuzzer_extra_counters"))) uint8_t outcome_counters[1 << 14];

struct Work {
  std::string root, run, nobin;
  std::vector<std::string> fixtures;
  double timeout_s = 3;
};

Work& work() {
  static Work* w = [] {
    auto* p = new Work;
    p->root = brdf::fuzz::make_temp_dir("brdf-cli-fuzz-");
    p->run = p->root + "/run";
    // An empty PATH: no fuzzed --gnuplot NAME can start another program.
    p->nobin = brdf::fuzz::make_temp_dir("brdf-cli-fuzz-nobin-");
    const std::string list = brdf::fuzz::kCliTarget.fixtures;
    for (size_t start = 0; start < list.size();) {
      size_t semi = list.find('|', start);
      if (semi == std::string::npos) semi = list.size();
      if (semi > start) p->fixtures.push_back(list.substr(start, semi - start));
      start = semi + 1;
    }
    if (const char* t = std::getenv("BRDF_FUZZ_CHILD_TIMEOUT")) p->timeout_s = std::atof(t);
    std::atexit([] {
      brdf::fuzz::remove_tree(work().root);
      brdf::fuzz::remove_tree(work().nobin);
    });
    return p;
  }();
  return *w;
}

std::string mask(std::string text, const std::vector<std::string>& args) {
  std::vector<std::string> sorted = args;
  std::sort(sorted.begin(), sorted.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& a : sorted) {
    if (a.size() < 2) continue;
    for (size_t at = text.find(a); at != std::string::npos; at = text.find(a, at + 1))
      text.replace(at, a.size(), "@");
  }
  std::string out;
  for (char c : text) {
    const bool digit = c >= '0' && c <= '9';
    if (digit && !out.empty() && out.back() == '#') continue;
    out += digit ? '#' : c;
  }
  return out;
}

void record_outcome(const ChildResult& r, const std::vector<std::string>& args,
                    const std::vector<std::string>& changed) {
  std::string key = r.describe() + "|";
  // The first lines of stderr name the error; later ones repeat progress.
  size_t lines = 0, cut = 0;
  while (cut < r.err.size() && lines < 4) {
    cut = r.err.find('\n', cut);
    cut = cut == std::string::npos ? r.err.size() : cut + 1;
    ++lines;
  }
  key += mask(r.err.substr(0, cut), args) + "|";
  for (const std::string& c : changed) key += mask(c, args) + ",";
  const size_t h = std::hash<std::string>{}(key);
  outcome_counters[h % sizeof outcome_counters] = 1;
}

[[noreturn]] void finding(const std::string& what, const std::vector<std::string>& args,
                          const ChildResult& r, const std::vector<std::string>& changed) {
  std::fprintf(stderr, "\n=== CLI contract broken: %s\n=== command:", what.c_str());
  for (const std::string& a : args) std::fprintf(stderr, " '%s'", a.c_str());
  std::fprintf(stderr, "\n=== in %s: %s after %.2f s\n", work().run.c_str(), r.describe().c_str(),
               r.seconds);
  for (const std::string& c : changed) std::fprintf(stderr, "=== file: %s\n", c.c_str());
  std::fprintf(stderr, "=== stderr (%zu bytes):\n%.4000s\n=== stdout (%zu bytes):\n%.2000s\n",
               r.err.size(), r.err.c_str(), r.out.size(), r.out.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  std::string file_name, file_bytes;
  bool has_file = false;
  for (size_t start = 0; start <= input.size();) {
    size_t nl = input.find('\n', start);
    if (nl == std::string::npos) nl = input.size();
    const std::string line = input.substr(start, nl - start);
    if (line == "%%" || line.rfind("%% ", 0) == 0) {
      has_file = true;
      file_name = line.size() > 3 ? line.substr(3) : "in";
      file_bytes = nl < input.size() ? input.substr(nl + 1) : "";
      break;
    }
    if (!(nl == input.size() && line.empty())) args.push_back(line);  // no final empty line
    start = nl + 1;
  }
  if (args.size() > kMaxArgs) return -1;
  for (const std::string& a : args)
    if (a.find('/') != std::string::npos || a.find('\0') != std::string::npos) return -1;
  if (has_file &&
      (file_name.empty() || file_name.find('/') != std::string::npos ||
       file_name.find('\0') != std::string::npos || file_name == "." || file_name == ".."))
    return -1;

  Work& w = work();
  for (const auto& e : fs::directory_iterator(w.root)) brdf::fuzz::remove_tree(e.path().string());
  fs::create_directory(w.run);
  brdf::fuzz::copy_into(w.fixtures, w.run);
  if (has_file) brdf::fuzz::write_file(w.run + "/" + file_name, file_bytes);
  const brdf::fuzz::Snapshot before = brdf::fuzz::snapshot(w.root);

  brdf::fuzz::ChildSpec spec;
  spec.argv.push_back(brdf::fuzz::kCliTarget.tool);
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  spec.cwd = w.run;
  spec.timeout_s = w.timeout_s;
  spec.file_size_limit = uint64_t{64} << 20;
  if (!brdf::fuzz::kCliTarget.sanitized) spec.address_space_limit = uint64_t{4} << 30;
  spec.env = {{"PATH", w.nobin},
              {"HOME", w.root},
              {"TMPDIR", w.root},
              {"LC_ALL", "C"},
              {"SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1"},
              {"ASAN_OPTIONS", "abort_on_error=1:detect_leaks=1:hard_rss_limit_mb=2048"},
              {"UBSAN_OPTIONS", "abort_on_error=1:halt_on_error=1:print_stacktrace=1"}};
  const ChildResult r = brdf::fuzz::run_child(spec);
  const brdf::fuzz::Snapshot after = brdf::fuzz::snapshot(w.root);
  const std::vector<std::string> changed = brdf::fuzz::changes(before, after);
  record_outcome(r, args, changed);

  if (!r.started) finding("the tool did not start", args, r, changed);
  if (r.timed_out) return 0;
  if (r.signal != 0) finding("ended by a signal", args, r, changed);
  if (r.exit_code < 0 || r.exit_code > 2)
    finding("exit code " + std::to_string(r.exit_code) + ", expected 0, 1 or 2", args, r, changed);
  const std::vector<std::string> temps = brdf::fuzz::temporaries(before, after);
  if (!temps.empty()) finding("a temporary file was left: " + temps.front(), args, r, changed);
  if (r.exit_code == 2) {
    const std::string tool = fs::path(brdf::fuzz::kCliTarget.tool).filename().string();
    if (brdf::fuzz::count_lines(r.err) != 1)
      finding("exit 2 with " + std::to_string(brdf::fuzz::count_lines(r.err)) +
                  " lines on stderr, expected one",
              args, r, changed);
    if (r.err.rfind(tool + ": ", 0) != 0)
      finding("exit 2 without the line \"" + tool + ": ...\" on stderr", args, r, changed);
    if (!changed.empty()) finding("exit 2 but files changed", args, r, changed);
  }
  return 0;
}
