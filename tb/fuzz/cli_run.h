// Runs a command-line tool as a child process and checks what it did to its
// directory: shared by the CLI fuzz targets and the CLI robustness tests
// (docs/robustness.md).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace brdf::fuzz {

struct ChildSpec {
  std::vector<std::string> argv;  // argv[0]: the path of the program
  std::string cwd;                // where it runs ("" = here)
  double timeout_s = 30;          // then the process group is killed (SIGKILL)
  // Environment variables set (or, with an empty value, removed) over ours.
  std::vector<std::pair<std::string, std::string>> env;
  // stdout and stderr are each kept up to this many bytes.
  size_t output_limit = size_t{16} << 20;
  // RLIMIT_FSIZE in bytes (0: none), with SIGXFSZ ignored: a write past it
  // fails with EFBIG, as on a full disk.
  uint64_t file_size_limit = 0;
  // RLIMIT_AS in bytes (0: none); not with AddressSanitizer, which reserves
  // terabytes of address space (ASAN_OPTIONS=hard_rss_limit_mb instead).
  uint64_t address_space_limit = 0;
  // Sends interrupt_signal (e.g. SIGINT) interrupt_after_s after stdout or
  // stderr first holds interrupt_marker (after the start if it is empty).
  // To the whole process group, as a terminal's Ctrl-C does (gnuplot or
  // fst2vcd started by the tool get it too); else to the tool alone.
  int interrupt_signal = 0;
  std::string interrupt_marker;
  double interrupt_after_s = 0;
  bool interrupt_group = true;
  // If not empty: the marker is a file whose name holds interrupt_marker
  // appearing in this directory, instead of output.
  std::string interrupt_watch_dir;
};

struct ChildResult {
  bool started = false;
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  bool timed_out = false;
  bool interrupted = false;  // interrupt_signal was sent
  std::string out, err;
  double seconds = 0;
  bool exited(int code) const { return exit_code == code && signal == 0 && !timed_out; }
  // "exit 2", "signal 6 (Aborted)", "timed out after 3 s".
  std::string describe() const;
};

ChildResult run_child(const ChildSpec& spec);

// Every entry below a directory: relative path -> "dir", or the size and
// SHA-256 of a regular file's bytes.
using Snapshot = std::map<std::string, std::string>;
Snapshot snapshot(const std::string& dir);
// What changed from before to after, one "new X" / "changed X" / "removed X"
// per path; empty when nothing did.
std::vector<std::string> changes(const Snapshot& before, const Snapshot& after);
// The new paths whose name marks a temporary: the tools write ".NAME.tmpPID",
// "NAME.tmp", "NAME.tmp.vcd" ... and rename when complete.
std::vector<std::string> temporaries(const Snapshot& before, const Snapshot& after);

// A fresh directory under parent (default $TMPDIR, else /tmp), its name
// starting with prefix.
std::string make_temp_dir(const std::string& prefix, const std::string& parent = "");
// Removes a tree; quiet about what is already gone.
void remove_tree(const std::string& path);
void write_file(const std::string& path, const std::string& bytes);
std::string read_file(const std::string& path);
// Copies regular files into dir, keeping their names.
void copy_into(const std::vector<std::string>& files, const std::string& dir);

// The lines of text (a last line without '\n' counts).
size_t count_lines(const std::string& text);

}  // namespace brdf::fuzz
