// main() for a fuzz target in a build without libFuzzer (any compiler): runs
// LLVMFuzzerTestOneInput on every file given, directories by their files in
// name order, so that ctest replays the corpus and the regressions. A target
// reports a broken check by aborting, as under libFuzzer.
//
// --open FILES...: open findings (tb/fuzz/open/): each input runs in a child
// process and must still fail; one that passes has been fixed, and the
// replay fails so that its file moves to regressions/.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

void run_one(const std::string& bytes) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

// True when the input still breaks a check (the child dies or exits non-zero).
bool still_fails(const std::string& bytes) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    run_one(bytes);
    std::fflush(nullptr);
    _exit(0);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return false;
  return !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  bool open = false;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path p = argv[i];
    if (std::strcmp(argv[i], "--open") == 0) {
      open = true;
    } else if (fs::is_directory(p)) {
      std::vector<fs::path> in_dir;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.')
          in_dir.push_back(e.path());
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: %s: no such file or directory\n", argv[i]);
      return 2;
    }
  }
  size_t fixed = 0;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::printf("replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
    std::fflush(stdout);
    if (!open) {
      run_one(bytes);
    } else if (!still_fails(bytes)) {
      std::printf("replay: %s passes now: move it to regressions/ and its note in "
                  "docs/robustness.md to the fixed findings\n",
                  f.c_str());
      ++fixed;
    }
  }
  if (open) {
    std::printf("replay: %zu open findings, %zu of them fixed\n", files.size(), fixed);
    return fixed == 0 ? 0 : 1;
  }
  std::printf("replay: %zu inputs, no check failed\n", files.size());
  return 0;
}
