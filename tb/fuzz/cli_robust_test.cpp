// The command-line contract of every tool (docs/robustness.md), case by
// case: nonsense arguments, a missing input, an unreadable input, an
// unwritable output, a full disk, a second run over existing outputs and an
// interrupt in the middle of a long run. Bad input and failed writes: exit 2,
// one line "TOOL: ..." on stderr naming the file, the directory as it was.
//
// The tests run as root on CI, where chmod 000 does not stop a read: an
// unreadable input is a directory given as the file, or /proc/self/mem
// (opens, then every read fails with EIO); an unwritable output lies under
// /proc; a full disk is RLIMIT_FSIZE, under which a write fails with EFBIG.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "brdf/temp_files.h"
#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using brdf::fuzz::ChildResult;
using brdf::fuzz::ChildSpec;
using brdf::fuzz::count_lines;
using brdf::fuzz::Snapshot;

const std::string kTiny = BRDF_RENDER_TESTS "/tiny.json";
const std::string kDefaultScene = BRDF_SCENES "/default.json";
const std::string kStim = BRDF_FUZZ_FIXTURES "/stim.txt";
const std::string kVcdA = BRDF_FUZZ_FIXTURES "/a.vcd";
const std::string kFig3 = BRDF_FUZZ_FIXTURES "/fig3.csv";

// One tool, or one subcommand of it, and the argument lists its cases use.
// @OUT@ is a directory the run may write to, @IN@ the input under test.
struct Tool {
  std::string name;  // the program, as it names itself on stderr
  std::string path;
  std::vector<std::string> valid;       // a quick run that writes below @OUT@ only
  std::vector<std::string> reads;       // reads @IN@
  std::vector<std::string> unwritable;  // writes below /proc
  std::vector<std::string> long_run;    // seconds of work, writing what valid writes
  std::vector<std::string> prepare;     // run in the test directory before long_run
  // long_run writes a waveform under a temporary name as it goes: the
  // interrupt comes once that file exists.
  bool streams = false;
  // Progress lines "TOOL: ..." on stderr may come before the error line.
  bool progress_on_stderr = false;
};

struct Run {
  ChildResult r;
  Snapshot before, after;
  std::vector<std::string> changed, temps;
};

struct Scratch {
  std::string dir = brdf::fuzz::make_temp_dir("case-", BRDF_ROBUST_WORK);
  std::string out = dir + "/out";
  Scratch() { fs::create_directory(out); }
  ~Scratch() { brdf::fuzz::remove_tree(dir); }
};

std::vector<std::string> expand(const Tool& t, const std::vector<std::string>& args,
                                const Scratch& s, const std::string& in = "") {
  std::vector<std::string> argv{t.path};
  for (std::string a : args) {
    for (size_t at; (at = a.find("@OUT@")) != std::string::npos;) a.replace(at, 5, s.out);
    for (size_t at; (at = a.find("@IN@")) != std::string::npos;) a.replace(at, 4, in);
    argv.push_back(a);
  }
  return argv;
}

std::string report(const Run& run) {
  std::string s = run.r.describe() + " after " + std::to_string(run.r.seconds) + " s";
  for (const std::string& c : run.changed) s += "\n  file: " + c;
  s += "\n  stderr: " + run.r.err.substr(0, 2000);
  s += "\n  stdout: " + run.r.out.substr(0, 1000);
  return s;
}

Run run_in(const Scratch& s, const std::vector<std::string>& argv, ChildSpec spec = {}) {
  Run run;
  run.before = brdf::fuzz::snapshot(s.dir);
  spec.argv = argv;
  spec.cwd = s.dir;
  spec.timeout_s = 120;
  run.r = brdf::fuzz::run_child(spec);
  run.after = brdf::fuzz::snapshot(s.dir);
  run.changed = brdf::fuzz::changes(run.before, run.after);
  run.temps = brdf::fuzz::temporaries(run.before, run.after);
  return run;
}

void prepare(const Tool& t, const Scratch& s) {
  if (t.prepare.empty()) return;
  const Run run = run_in(s, expand(t, t.prepare, s));
  INFO("preparing: " << report(run));
  REQUIRE(run.r.exited(0));
}

// Exit 2, one line naming the tool (and `mention`), nothing changed.
void check_refused(const Tool& t, const Run& run, const std::string& mention) {
  INFO(t.name << ": " << report(run));
  CHECK(run.r.exited(2));
  std::string last = run.r.err;
  if (t.progress_on_stderr && count_lines(last) > 1) {
    for (size_t nl; (nl = last.find('\n')) != std::string::npos && nl + 1 < last.size();) {
      CHECK(last.rfind(t.name + ": ", 0) == 0);
      last.erase(0, nl + 1);
    }
  }
  CHECK(count_lines(last) == 1);
  CHECK(last.rfind(t.name + ": ", 0) == 0);
  if (!mention.empty()) CHECK(last.find(mention) != std::string::npos);
  CHECK(run.changed.empty());
}

void nonsense(const Tool& t) {
  Scratch s;
  for (const char* arg : {"--no-such-option", "stray-positional-argument"}) {
    std::vector<std::string> args = t.valid.empty() ? t.reads : t.valid;
    args.push_back(arg);
    for (std::string& a : args)  // a valid @IN@, so that only the nonsense is wrong
      if (a == "@IN@") a = t.name == "brdf-vcddiff" ? kVcdA : kTiny;
    check_refused(t, run_in(s, expand(t, args, s)), arg);
  }
}

void missing_input(const Tool& t) {
  Scratch s;
  const std::string in = s.dir + "/no-such-input.vcd";
  check_refused(t, run_in(s, expand(t, t.reads, s, in)), in);
}

void unreadable_input(const Tool& t, bool proc_mem) {
  Scratch s;
  std::string in = "/proc/self/mem";
  if (!proc_mem) {
    in = s.dir + "/a-directory.vcd";
    fs::create_directory(in);
  }
  check_refused(t, run_in(s, expand(t, t.reads, s, in)), in);
}

void unwritable_output(const Tool& t) {
  Scratch s;
  check_refused(t, run_in(s, expand(t, t.unwritable, s)), "/proc");
}

// The outputs of a first run stay as they are when the second cannot write.
void full_disk(const Tool& t) {
  Scratch s;
  const Run first = run_in(s, expand(t, t.valid, s));
  INFO("first run: " << report(first));
  REQUIRE(first.r.exited(0));
  ChildSpec limited;
  limited.file_size_limit = 1;
  check_refused(t, run_in(s, expand(t, t.valid, s), limited), "");
}

// A file's bytes, a waveform's as VCD text without its $date (FST through
// fst2vcd): waveforms carry the date of the run, nothing else may differ.
std::string comparable(const std::string& path) {
  std::string text = brdf::fuzz::read_file(path);
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".fst") == 0) {
    ChildSpec spec;
    spec.argv = {BRDF_FST2VCD, "-f", path};
    spec.output_limit = size_t{1} << 30;
    const ChildResult r = brdf::fuzz::run_child(spec);
    if (!r.exited(0)) return "fst2vcd failed: " + r.describe();
    text = r.out;
  }
  const size_t at = text.find("$date");
  const size_t end = at == std::string::npos ? at : text.find("$end", at);
  return end == std::string::npos ? text : text.substr(0, at) + text.substr(end);
}

void second_run(const Tool& t) {
  Scratch s;
  const Run first = run_in(s, expand(t, t.valid, s));
  INFO("first run: " << report(first));
  REQUIRE(first.r.exited(0));
  REQUIRE(!first.changed.empty());
  std::vector<std::string> keep, saved;
  for (const auto& [path, what] : first.after) {
    if (what == "dir") continue;
    keep.push_back(path);
    saved.push_back(comparable(s.dir + "/" + path));
  }

  const Run second = run_in(s, expand(t, t.valid, s));
  INFO("second run: " << report(second));
  CHECK(second.r.exited(0));
  CHECK(second.temps.empty());
  for (const std::string& c : second.changed) {
    // A changed file must differ in its VCD date alone.
    const std::string path = c.substr(c.find(' ') + 1);
    INFO(c);
    REQUIRE(c.rfind("changed ", 0) == 0);
    const size_t i = std::find(keep.begin(), keep.end(), path) - keep.begin();
    REQUIRE(i < keep.size());
    CHECK((comparable(s.dir + "/" + path) == saved[i]));
  }
}

// Ctrl-C in the middle of a long run: the run stops, no temporary is left,
// and the outputs of an earlier run are as they were.
void interrupt(const Tool& t, int signal) {
  Scratch s;
  prepare(t, s);
  if (!t.valid.empty()) {
    const Run first = run_in(s, expand(t, t.valid, s));
    INFO("first run: " << report(first));
    REQUIRE(first.r.exited(0));
  }
  ChildSpec spec;
  spec.interrupt_signal = signal;
  spec.interrupt_after_s = 1.0;
  if (t.streams) {
    spec.interrupt_watch_dir = s.out;
    spec.interrupt_marker = ".tmp";
    spec.interrupt_after_s = 0.3;
  }
  const Run run = run_in(s, expand(t, t.long_run, s), spec);
  INFO(t.name << ": " << report(run));
  REQUIRE(run.r.interrupted);
  CHECK(!run.r.timed_out);
  CHECK(!run.r.exited(0));
  CHECK(run.temps.empty());
  CHECK(run.changed.empty());
}

const Tool kPromgen{"brdf-promgen",
                    BRDF_TOOL_PROMGEN,
                    {"--out-dir", "@OUT@", "--formats", "hex,json", "--quiet"},
                    {},
                    {"--out-dir", "/proc", "--formats", "hex"},
                    {},
                    {}};
const Tool kAccuracy{"brdf-accuracy", BRDF_TOOL_ACCURACY, {}, {}, {}, {}, {}};
const Tool kLockstep{"brdf-lockstep",
                     BRDF_TOOL_LOCKSTEP,
                     {"--stimulus", "wave", "--seed", "1", "--trace-rtl", "@OUT@/rtl.vcd"},
                     {"--prom", "@IN@", "--stimulus", "directed"},
                     {"--stimulus", "wave", "--seed", "1", "--trace-rtl", "/proc/rtl.vcd"},
                     {"--stimulus", "random", "--cycles", "1000000000", "--seed", "1",
                      "--trace-rtl", "@OUT@/rtl.vcd"},
                     {},
                     true};
// The SystemC model's waveform: VCD from SystemC's own writer.
const Tool kLockstepSc{"brdf-lockstep",
                       BRDF_TOOL_LOCKSTEP,
                       {"--stimulus", "wave", "--seed", "1", "--trace-sc", "@OUT@/sc.vcd"},
                       {},
                       {},
                       {},
                       {}};
const Tool kExhaustive{"brdf-exhaustive",
                       BRDF_TOOL_EXHAUSTIVE,
                       {"--n-range", "1:1", "--trace", "@OUT@/t.fst"},
                       {"--prom", "@IN@", "--n-range", "1:1"},
                       {"--n-range", "1:1", "--trace", "/proc/t.fst"},
                       {"--trace", "@OUT@/t.fst"},
                       {},
                       true};
const Tool kVectorsGen{"brdf-vectors",
                       BRDF_TOOL_VECTORS,
                       {"gen", "--random", "10", "--out", "@OUT@/stim.txt"},
                       {},
                       {"gen", "--random", "10", "--out", "/proc/stim.txt"},
                       {},
                       {}};
const Tool kVectorsRun{
    "brdf-vectors",
    BRDF_TOOL_VECTORS,
    {"run", "--stim", kStim, "--out", "@OUT@/o.txt", "--trace", "@OUT@/w.vcd"},
    {"run", "--stim", "@IN@", "--out", "@OUT@/o.txt"},
    {"run", "--stim", kStim, "--out", "/proc/o.txt"},
    {"run", "--stim", "big.txt", "--out", "@OUT@/o.txt", "--trace", "@OUT@/w.vcd"},
    {"gen", "--random", "1000000", "--out", "big.txt"},
    true};
const Tool kRender{"brdf-render",
                   BRDF_TOOL_RENDER,
                   {kTiny, "--engine", "systemc", "-o", "@OUT@/tiny.png", "--heatmap",
                    "@OUT@/heat.png", "--wave", "@OUT@/w.vcd"},
                   {"@IN@", "-o", "@OUT@/x.png"},
                   {kTiny, "-o", "/proc/x.png"},
                   {kDefaultScene, "--size", "2048x2048", "--engine", "systemc", "-o",
                    "@OUT@/tiny.png", "--wave", "@OUT@/w.vcd"},
                   {},
                   true};
const Tool kFigures{"brdf-figures",
                    BRDF_TOOL_FIGURES,
                    {"--out", "@OUT@", "--only", "fig2"},
                    {"--prom", "@IN@", "--out", "@OUT@", "--only", "fig2"},
                    {"--out", "/proc/figures", "--only", "fig2", "--no-png"},
                    {"--out", "@OUT@"},
                    {}};
const Tool kFiguresCheck{
    "brdf-figures", BRDF_TOOL_FIGURES, {}, {"--check-fig3", "@IN@"}, {}, {}, {}};
const Tool kMethods{"brdf-methods",
                    BRDF_TOOL_METHODS,
                    {"--n-list", "5", "--no-png", "--out", "@OUT@"},
                    {},
                    {"--n-list", "5", "--no-png", "--out", "/proc/methods"},
                    {"--no-png", "--out", "@OUT@"},
                    {},
                    false,
                    true};
const Tool kVcddiff{"brdf-vcddiff", BRDF_TOOL_VCDDIFF, {}, {kVcdA, "@IN@"}, {}, {}, {}};

// A case above as a test: its name, @IN@ standing for what the tool reads
// and @OUT@ for what it writes, and its run.
struct Case {
  std::string name;
  void (*run)(const Tool&);
  const char* tags = "";
};

const Case kNonsense{"nonsense arguments", nonsense};
const Case kMissing{"missing @IN@", missing_input};
const Case kDirectory{"@IN@ is a directory", [](const Tool& t) { unreadable_input(t, false); }};
const Case kUnreadable{"@IN@ unreadable", [](const Tool& t) { unreadable_input(t, true); }};
const Case kUnwritable{"unwritable @OUT@", unwritable_output};
const Case kFullDisk{"full disk", full_disk};
const Case kSecondRun{"second run", second_run};
const Case kInterrupt{"interrupt", [](const Tool& t) { interrupt(t, SIGINT); }};
const Case kTerminate{"terminate", [](const Tool& t) { interrupt(t, SIGTERM); }};

// An open finding (docs/robustness.md), listed as open(kCase): tagged
// [!shouldfail], its test passes while the tool still fails it, and fails
// once the tool is fixed, to drop the open().
[[maybe_unused]] Case open(Case c) {
  c.tags = "[!shouldfail]";
  return c;
}

// One tool's tests, "<label>: <case>": input names what @IN@ is, output
// what @OUT@ is.
struct Contract {
  std::string label;
  const Tool& tool;
  std::string input, output;
  std::vector<Case> cases;
};

const Contract kContracts[] = {
    {"promgen", kPromgen, "", "output directory", {kNonsense, kUnwritable, kFullDisk, kSecondRun}},
    {"accuracy", kAccuracy, "", "", {kNonsense, kInterrupt}},
    {"lockstep",
     kLockstep,
     "PROM image",
     "waveform",
     {kNonsense, kMissing, kDirectory, kUnreadable, kUnwritable, kFullDisk, kSecondRun,
      kInterrupt}},
    {"exhaustive",
     kExhaustive,
     "PROM image",
     "waveform",
     {kNonsense, kMissing, kDirectory, kUnreadable, kUnwritable, kFullDisk, kSecondRun,
      kInterrupt}},
    {"vectors gen", kVectorsGen, "", "output", {kNonsense, kUnwritable, kFullDisk, kSecondRun}},
    {"vectors run",
     kVectorsRun,
     "stimulus",
     "output",
     {kMissing, kDirectory, kUnreadable, kUnwritable, kFullDisk, kSecondRun, kInterrupt}},
    {"render",
     kRender,
     "scene",
     "image",
     {kNonsense, kMissing, kDirectory, kUnreadable, kUnwritable, kFullDisk, kSecondRun, kInterrupt,
      kTerminate}},
    {"figures",
     kFigures,
     "PROM image",
     "output directory",
     {kNonsense, kMissing, kDirectory, kUnwritable, kFullDisk, kSecondRun, kInterrupt}},
    {"figures check", kFiguresCheck, "CSV", "", {kMissing, kDirectory, kUnreadable}},
    {"methods",
     kMethods,
     "",
     "output directory",
     {kNonsense, kUnwritable, kFullDisk, kSecondRun, kInterrupt}},
    {"vcddiff", kVcddiff, "waveform", "", {kNonsense, kMissing, kDirectory}},
};

// Each case of each contract a test of its own, registered as TEST_CASE
// registers one, under the name made here.
class ContractTest : public Catch::ITestInvoker {
 public:
  ContractTest(const Tool& t, void (*run)(const Tool&)) : tool_(t), run_(run) {}
  void invoke() const override { run_(tool_); }

 private:
  const Tool& tool_;
  void (*run_)(const Tool&);
};

const bool kContractsRegistered = [] {
  for (const Contract& c : kContracts)
    for (const Case& k : c.cases) {
      std::string name = c.label + ": " + k.name;
      for (size_t at; (at = name.find("@IN@")) != std::string::npos;) name.replace(at, 4, c.input);
      for (size_t at; (at = name.find("@OUT@")) != std::string::npos;)
        name.replace(at, 5, c.output);
      Catch::AutoReg(new ContractTest(c.tool, k.run), CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
                     Catch::NameAndTags{name, k.tags});
    }
  return true;
}();

}  // namespace

TEST_CASE("lockstep: full disk, SystemC waveform") { full_disk(kLockstepSc); }
TEST_CASE("figures: gnuplot missing") {
  Scratch s;
  check_refused(kFigures,
                run_in(s, expand(kFigures, {"--out", "@OUT@", "--gnuplot", "no-such-gnuplot"}, s)),
                "no-such-gnuplot");
}
TEST_CASE("methods: gnuplot missing") {
  Scratch s;
  check_refused(
      kMethods,
      run_in(s, expand(kMethods,
                       {"--n-list", "5", "--out", "@OUT@", "--gnuplot", "/nonexistent/gp"}, s)),
      "/nonexistent/gp");
}

// ------------------------------------------------------------ numbers
// One rule for every number on every command line (brdf/cli.h): digits
// only, no blank, nothing after them, within the type. Each tool's numeric
// options are read off its --help (CLI11 prints INT, UINT or FLOAT), so a
// new option is covered as soon as it exists.

// A program and the words before its options ("gen" of brdf-vectors).
struct Command {
  std::string name, path;
  std::vector<std::string> words;
  std::vector<std::string> expect_numeric;  // must be among the options found
};

std::vector<Command> commands_with_numbers() {
  std::vector<Command> c = {
      {"brdf-promgen", BRDF_TOOL_PROMGEN, {}, {"--squarings", "--word-bits", "--frac-bits"}},
      {"brdf-accuracy", BRDF_TOOL_ACCURACY, {}, {"--ordinate", "--word-bits", "--threads"}},
      {"brdf-lockstep", BRDF_TOOL_LOCKSTEP, {}, {"--seed", "--cycles", "--squarings"}},
      {"brdf-exhaustive", BRDF_TOOL_EXHAUSTIVE, {}, {"--threads", "--fault-lane"}},
      {"brdf-vectors", BRDF_TOOL_VECTORS, {"gen"}, {"--seed", "--random"}},
      {"brdf-render", BRDF_TOOL_RENDER, {}, {"--threads"}},
      {"brdf-methods", BRDF_TOOL_METHODS, {}, {"--threads"}},
      {"brdf-vcddiff", BRDF_TOOL_VCDDIFF, {}, {"--max-diffs"}},
  };
#ifdef BRDF_TOOL_VCDEDIT
  c.push_back({"brdf-vcdedit", BRDF_TOOL_VCDEDIT, {}, {"--code-offset"}});
#endif
#ifdef BRDF_TOOL_SC_EXHAUSTIVE
  c.push_back({"brdf-sc-exhaustive", BRDF_TOOL_SC_EXHAUSTIVE, {}, {"--threads", "--n-lo"}});
#endif
#ifdef BRDF_TOOL_POW_EXHAUSTIVE
  c.push_back({"brdf-pow-exhaustive", BRDF_TOOL_POW_EXHAUSTIVE, {}, {"--threads"}});
#endif
#ifdef BRDF_TOOL_STABILITY
  c.push_back({"brdf-stability", BRDF_TOOL_STABILITY, {}, {"--plant-k"}});
#endif
#ifdef BRDF_TOOL_COST
  c.push_back({"brdf-cost", BRDF_TOOL_COST, {"software"}, {"--threads"}});
  c.push_back({"brdf-cost", BRDF_TOOL_COST, {"pnr"}, {"--freq"}});
  c.push_back({"brdf-cost", BRDF_TOOL_COST, {"report"}, {"--seconds"}});
#endif
#ifdef BRDF_TOOL_COST_RTL_PAPER
  c.push_back({"brdf-cost-rtl-paper", BRDF_TOOL_COST_RTL_PAPER, {}, {"--bench-seconds"}});
#endif
#ifdef BRDF_TOOL_MESHGEN
  c.push_back({"brdf-meshgen", BRDF_TOOL_MESHGEN, {}, {"--subdivisions", "--segments", "--sides"}});
#endif
#ifdef BRDF_TOOL_CASTBENCH
  c.push_back({"brdf-castbench", BRDF_TOOL_CASTBENCH, {}, {"--threads"}});
#endif
  return c;
}

// (option, CLI11's type) of every numeric option in a command's --help.
std::vector<std::pair<std::string, std::string>> numeric_options(const Command& c) {
  Scratch s;
  std::vector<std::string> argv{c.path};
  argv.insert(argv.end(), c.words.begin(), c.words.end());
  argv.push_back("--help");
  const Run run = run_in(s, argv);
  INFO(c.name << " --help: " << report(run));
  REQUIRE(run.r.exited(0));
  std::vector<std::pair<std::string, std::string>> found;
  std::istringstream lines(run.r.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string names, type;
    if (!(words >> names >> type) || names.rfind("-", 0) != 0) continue;
    const std::string option = names.substr(names.rfind(',') + 1);
    type = type.substr(0, type.find_first_of(":="));
    if (option.rfind("--", 0) == 0 && (type == "INT" || type == "UINT" || type == "FLOAT"))
      found.emplace_back(option, type);
  }
  return found;
}

// The option with a bad value (after the arguments `rest`): exit 2, one
// line that names the option and the value (the bad item of a list),
// nothing written.
void check_bad_number(const Command& c, const std::string& option, const std::string& value,
                      const std::vector<std::string>& rest = {}, std::string mention = "") {
  Scratch s;
  const Tool as_tool{c.name, c.path, {}, {}, {}, {}, {}};
  std::vector<std::string> args = c.words;
  args.insert(args.end(), rest.begin(), rest.end());
  args.push_back(option);
  args.push_back(value);
  INFO(option << " '" << value << "'");
  const Run run = run_in(s, expand(as_tool, args, s));
  check_refused(as_tool, run, option);
  CHECK(run.r.err.find(mention.empty() ? value : mention) != std::string::npos);
}

std::vector<std::string> bad_numbers(const std::string& type) {
  if (type == "FLOAT") return {"1e999", " 1", "1x", "nan"};
  std::vector<std::string> bad = {"99999999999999999999", " 1", "1x", "+1"};
  if (type == "UINT") bad.push_back("-1");
  return bad;
}

TEST_CASE("numbers: every numeric option refuses a sign, overflow, a blank and garbage") {
  size_t checked = 0;
  for (const Command& c : commands_with_numbers()) {
    const auto found = numeric_options(c);
    for (const std::string& want : c.expect_numeric) {
      INFO(c.name << " " << (c.words.empty() ? "" : c.words[0]) << ": " << want);
      CHECK(std::any_of(found.begin(), found.end(), [&](const auto& f) { return f.first == want; }));
    }
    for (const auto& [option, type] : found)
      for (const std::string& value : bad_numbers(type)) {
        check_bad_number(c, option, value);
        ++checked;
      }
  }
  CHECK(checked >= 80);
}

// Numbers that a tool splits out of one value share the same rule.
TEST_CASE("numbers: values split by the tool refuse a sign, a blank and garbage") {
  const Command exhaustive{"brdf-exhaustive", BRDF_TOOL_EXHAUSTIVE, {}, {}};
  for (const char* v : {"-1:2", " 1:2", "1:2x", "1:99999999999999999999", "1: 2", "0x1:2"})
    check_bad_number(exhaustive, "--n-range", v);
  for (const char* v : {"-1:0", " 1:0", "1:0x"}) check_bad_number(exhaustive, "--fault-prom", v);
  const Command methods{"brdf-methods", BRDF_TOOL_METHODS, {}, {}};
  for (const auto& [v, item] : std::vector<std::pair<std::string, std::string>>{
           {"1, 2", "' 2'"}, {" 1", "' 1'"}, {"1,2x", "'2x'"}, {"-1", "'-1'"},
           {"99999999999999999999", "'99999999999999999999'"}})
    check_bad_number(methods, "--n-list", v, {}, item);
  const Command figures{"brdf-figures", BRDF_TOOL_FIGURES, {}, {}};
  for (const char* v : {" 1:0", "1:0x", "+1:0"})
    check_bad_number(figures, "--fault-prom", v, {"--out", "@OUT@", "--only", "fig2", "--no-png"});
  const Command render{"brdf-render", BRDF_TOOL_RENDER, {}, {}};
  for (const char* v : {" 64x64", "64x64x", "-64x64", "64x+64"})
    check_bad_number(render, "--size", v, {kTiny});
#ifdef BRDF_TOOL_COST
  // brdf-cost pnr's --seeds, a list as --n-list is.
  const Command pnr{"brdf-cost", BRDF_TOOL_COST, {"pnr"}, {}};
  for (const auto& [v, item] : std::vector<std::pair<std::string, std::string>>{
           {"1, 2", "' 2'"}, {" 1", "' 1'"}, {"1,2x", "'2x'"}, {"-1", "'-1'"}, {"+1", "'+1'"},
           {"99999999999999999999", "'99999999999999999999'"}})
    check_bad_number(pnr, "--seeds", v,
                     {"--config", "paper", "--device", "up5k", "--work", "@OUT@/w"}, item);
#endif
}

// Every --help ends with the exit statuses.
TEST_CASE("help: every tool gives its exit codes") {
  for (const Command& c : commands_with_numbers()) {
    Scratch s;
    std::vector<std::string> argv{c.path, "--help"};
    const Run run = run_in(s, argv);
    INFO(c.name << ": " << report(run));
    CHECK(run.r.exited(0));
    CHECK(run.r.out.find("\nExit: 0 ") != std::string::npos);
  }
}

// ------------------------------------------------- outputs before the work
// An output that cannot be written is refused before the work, in
// milliseconds: each run below takes many times timeout_s if the tool
// works first (it is then killed at the timeout, and the check fails).
// @FIFO@ is a named pipe that nobody writes: a tool that opens it as its
// input before it checks its output waits there until it is killed.
void refused_before_work(const Tool& t, const std::vector<std::string>& args,
                         double timeout_s = 15) {
  Scratch s;
  const std::string fifo = s.dir + "/input.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  ChildSpec spec;
  const Run run = [&] {
    Run r;
    r.before = brdf::fuzz::snapshot(s.dir);
    spec.argv = expand(t, args, s);
    for (std::string& a : spec.argv)
      if (a == "@FIFO@") a = fifo;
    spec.cwd = s.dir;
    spec.timeout_s = timeout_s;
    r.r = brdf::fuzz::run_child(spec);
    r.after = brdf::fuzz::snapshot(s.dir);
    r.changed = brdf::fuzz::changes(r.before, r.after);
    return r;
  }();
  CHECK(!run.r.timed_out);
  check_refused(t, run, "/proc");
}

TEST_CASE("before the work: render") {
  // About 6 s of work on one thread (the largest image, no culling), 5 of
  // them before the images are written.
  const std::vector<std::string> work = {kDefaultScene, "--size", "2800x2800", "--threads", "1",
                                         "--engine", "all", "--no-cull"};
  for (const auto& outputs : std::vector<std::vector<std::string>>{
           {"-o", "/proc/x.png"}, {"-o", "@OUT@/x.png", "--heatmap", "/proc/h.png"}}) {
    std::vector<std::string> args = work;
    args.insert(args.end(), outputs.begin(), outputs.end());
    refused_before_work(kRender, args, 2);
  }
}
TEST_CASE("before the work: vectors") {
  refused_before_work(kVectorsGen, {"gen", "--random", "100000000", "--out", "/proc/stim.txt"});
  refused_before_work(kVectorsRun, {"run", "--stim", "@FIFO@", "--out", "/proc/o.txt"}, 5);
  refused_before_work(kVectorsRun, {"run", "--stim", "@FIFO@", "--out", "@OUT@/o.txt", "--trace",
                                    "/proc/w.fst"},
                      5);
}
TEST_CASE("before the work: lockstep vectors") {
  refused_before_work(kLockstep, {"--stream", "--cycles", "1000000000", "--seed", "1",
                                  "--vectors-out", "/proc/v"});
}
#ifdef BRDF_TOOL_COST
TEST_CASE("before the work: cost") {
  const Tool cost{"brdf-cost", BRDF_TOOL_COST, {}, {}, {}, {}, {}};
  refused_before_work(cost, {"software", "--out", "/proc/sw.json"});
}
#endif
#ifdef BRDF_TOOL_COST_RTL_PAPER
TEST_CASE("before the work: cost RTL") {
  const Tool rtl{"brdf-cost-rtl-paper", BRDF_TOOL_COST_RTL_PAPER, {}, {}, {}, {}, {}};
  refused_before_work(rtl, {"--bench-seconds", "60", "--out", "/proc/rtl.json"});
}
#endif

// The checks bite: a run that leaves a temporary, one that exits 2 with two
// lines, and one that changes a file are each caught.
TEST_CASE("robust: the checks catch a broken tool") {
  Scratch s;
  Run run = run_in(s, {"/bin/sh", "-c", "echo 'sh: bad' >&2; echo x > out/.a.tmp1; exit 2"});
  CHECK(run.r.exited(2));
  CHECK(run.temps == std::vector<std::string>{"out/.a.tmp1"});
  CHECK(run.changed == std::vector<std::string>{"new out/.a.tmp1"});
  run = run_in(s, {"/bin/sh", "-c", "printf 'sh: a\\nsh: b\\n' >&2; exit 2"});
  CHECK(count_lines(run.r.err) == 2);
  ChildSpec spec;
  spec.interrupt_signal = SIGINT;
  spec.interrupt_after_s = 0.2;
  run = run_in(s, {"/bin/sh", "-c", "echo y > out/.b.tmp2; sleep 20"}, spec);
  CHECK(run.r.interrupted);
  CHECK(run.r.signal == SIGINT);
  CHECK(run.temps == std::vector<std::string>{"out/.b.tmp2"});
  spec = {};
  spec.file_size_limit = 1;
  run = run_in(s, {"/bin/sh", "-c", "echo 0123456789 > out/big || exit 7"}, spec);
  CHECK(run.r.exited(7));
  CHECK(brdf::fuzz::read_file(s.out + "/big").size() <= 1);
}

// The cleanup every tool relies on (brdf/temp_files.h), in a child process:
// a registered name is unlinked on the signal, an unregistered one is not,
// the child still dies of the signal, and a signal it ignores stays ignored.
namespace {

// The wait status of a forked child that runs body, then exits 0 unless
// body has ended it.
template <typename Body>
int child_status(Body body) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    body();
    _exit(0);
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

}  // namespace

TEST_CASE("robust: registered temporaries go on a signal, others stay") {
  Scratch s;
  const std::string kept = s.out + "/kept.tmp", gone = s.out + "/gone.tmp";
  auto make = [](const std::string& path) { brdf::fuzz::write_file(path, "x"); };
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << sig);
    make(kept);
    make(gone);
    const int status = child_status([&] {
      brdf::temp_files::add(gone);
      brdf::temp_files::add(kept);
      brdf::temp_files::remove(kept);
      raise(sig);
    });
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(fs::exists(kept));
    CHECK_FALSE(fs::exists(gone));
  }
  make(gone);
  const int status = child_status([&] {
    signal(SIGHUP, SIG_IGN);  // as under nohup
    brdf::temp_files::add(gone);
    raise(SIGHUP);
    _exit(7);
  });
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 7);
  CHECK(fs::exists(gone));
}
