#include "brdf/process.h"

#include <sys/wait.h>

#include <cerrno>

extern char** environ;

namespace brdf::process {

int Spawn::start(const std::vector<std::string>& argv, pid_t& pid) const {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  return posix_spawnp(&pid, args[0], &actions_, nullptr, args.data(), environ);
}

int wait_for(pid_t pid, int& status) {
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return errno;
  return 0;
}

}  // namespace brdf::process
