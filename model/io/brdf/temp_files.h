// Temporary files removed when the process is interrupted.
//
// Every tool writes an output under a temporary name and renames it when
// complete, so that no half-written file carries the real name. Ctrl-C
// (SIGINT), SIGTERM or SIGHUP would still leave the temporary behind: each
// temporary is therefore registered here while it exists, and a signal
// handler unlinks the registered names, then lets the signal end the process
// as it would have (the exit status still says "killed by SIGINT").
//
// The handler is async-signal-safe: names are copied into a fixed table of
// static buffers, and it calls only unlink, sigaction and raise.
#pragma once

#include <string>
#include <utility>

namespace brdf::temp_files {

// At most this many names at once, each shorter than kMaxPath bytes; a name
// beyond either is not tracked (add() returns false) and only an interrupt
// would leave it.
constexpr int kMaxFiles = 64;
constexpr int kMaxPath = 4096;

// Registers `path` (the file need not exist yet) and, on the first call,
// installs the handlers. Thread-safe.
bool add(const std::string& path);

// Stops tracking `path`: call it after the file is renamed or removed, not
// before (an interrupt in between would leave it).
void remove(const std::string& path);

// Installs the handlers of SIGINT, SIGTERM and SIGHUP once; a signal the
// process ignores (nohup) stays ignored. add() calls it.
void install_handlers();

// Tracks a name for the guard's lifetime, for functions with several ways
// out; the file itself is not touched.
class Tracked {
 public:
  explicit Tracked(std::string path) : path_(std::move(path)) { add(path_); }
  ~Tracked() { remove(path_); }
  Tracked(const Tracked&) = delete;
  Tracked& operator=(const Tracked&) = delete;

 private:
  std::string path_;
};

}  // namespace brdf::temp_files
