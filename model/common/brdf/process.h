#pragma once
// A program run as a child process (posix_spawnp), for the tools that run
// others: the cost sweep's yosys and nextpnr, the waveforms' fst2vcd and
// vcd2fst. Each caller says what the child's descriptors are.
#include <spawn.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace brdf::process {

// The child's descriptors, set up in the order of the calls, and its start.
class Spawn {
 public:
  Spawn() { posix_spawn_file_actions_init(&actions_); }
  ~Spawn() { posix_spawn_file_actions_destroy(&actions_); }
  Spawn(const Spawn&) = delete;
  Spawn& operator=(const Spawn&) = delete;

  // fd opened on path, with open(2)'s flags and mode.
  void open(int fd, const char* path, int flags, mode_t mode = 0) {
    posix_spawn_file_actions_addopen(&actions_, fd, path, flags, mode);
  }
  // to a copy of from.
  void dup2(int from, int to) { posix_spawn_file_actions_adddup2(&actions_, from, to); }

  // Starts argv[0], looked up in PATH, with argv and this process's
  // environment: 0 with pid set, or the error number.
  int start(const std::vector<std::string>& argv, pid_t& pid) const;

 private:
  posix_spawn_file_actions_t actions_;
};

// Waits for the child pid to end, through interrupted waits: 0 with status
// set as by waitpid, or the error number.
int wait_for(pid_t pid, int& status);

}  // namespace brdf::process
