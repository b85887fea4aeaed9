#include "cli_run.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "brdf/prom_image.h"
#include "brdf/stopwatch.h"

extern char** environ;

namespace brdf::fuzz {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The child's environment: ours with spec.env applied. Built before fork(),
// since only async-signal-safe calls may follow it in a threaded parent.
std::vector<std::string> child_environment(const ChildSpec& spec) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    const size_t eq = kv.find('=');
    if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const auto& [k, v] : spec.env) {
    if (v.empty())
      env.erase(k);
    else
      env[k] = v;
  }
  std::vector<std::string> out;
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

bool file_appeared(const std::string& dir, const std::string& marker) {
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::end(it); it.increment(ec))
    if (it->path().filename().string().find(marker) != std::string::npos) return true;
  return false;
}

// In the forked child: its limits, its pipes, then the program. Only
// async-signal-safe calls, as the parent may have threads.
[[noreturn]] void exec_child(const ChildSpec& spec, char* const argv[], char* const envp[],
                             const int out_pipe[2], const int err_pipe[2]) {
  // Its own process group, so that a timeout also stops what it started.
  setpgid(0, 0);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s : {SIGINT, SIGTERM, SIGPIPE}) ::signal(s, SIG_DFL);
  const int null_fd = open("/dev/null", O_RDONLY);
  dup2(null_fd, 0);
  dup2(out_pipe[1], 1);
  dup2(err_pipe[1], 2);
  rlimit core{0, 0};
  setrlimit(RLIMIT_CORE, &core);
  if (spec.file_size_limit) {
    ::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
    rlimit fsize{spec.file_size_limit, spec.file_size_limit};
    setrlimit(RLIMIT_FSIZE, &fsize);
  }
  if (spec.address_space_limit) {
    rlimit as{spec.address_space_limit, spec.address_space_limit};
    setrlimit(RLIMIT_AS, &as);
  }
  if (!spec.cwd.empty() && chdir(spec.cwd.c_str()) != 0) _exit(126);
  execve(argv[0], argv, envp);
  const char* why = std::strerror(errno);
  if (write(2, "exec failed: ", 13) < 0 || write(2, why, std::strlen(why)) < 0) _exit(127);
  _exit(127);
}

void kill_all(pid_t pid) {
  kill(-pid, SIGKILL);
  kill(pid, SIGKILL);
}

// Whether the interrupt's marker is there: in the output, or as a file in
// the watched directory (always, without a marker).
bool marker_seen(const ChildSpec& spec, const ChildResult& r) {
  if (spec.interrupt_marker.empty()) return true;
  if (spec.interrupt_watch_dir.empty())
    return (r.out + r.err).find(spec.interrupt_marker) != std::string::npos;
  return file_appeared(spec.interrupt_watch_dir, spec.interrupt_marker);
}

// Collects both pipes until they close, interrupting or killing on time.
void collect_output(const ChildSpec& spec, pid_t pid, Clock::time_point t0, int out_fd, int err_fd,
                    ChildResult& r) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  double marker_at = -1;  // when the interrupt marker appeared
  while (open_fds > 0) {
    const double now = brdf::seconds_since(t0);
    if (now > spec.timeout_s) {
      r.timed_out = true;
      kill_all(pid);
      break;
    }
    if (spec.interrupt_signal && !r.interrupted) {
      if (marker_at < 0 && marker_seen(spec, r)) marker_at = now;
      if (marker_at >= 0 && now - marker_at >= spec.interrupt_after_s) {
        kill(spec.interrupt_group ? -pid : pid, spec.interrupt_signal);
        r.interrupted = true;
      }
    }
    const int ready = poll(fds, 2, 5);
    if (ready < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[1 << 15];
      const ssize_t got = read(fds[i].fd, buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      } else if (sinks[i]->size() < spec.output_limit) {  // bounded, whatever it prints
        sinks[i]->append(buf, static_cast<size_t>(got));
      }
    }
  }
  for (pollfd& p : fds)
    if (p.fd >= 0) close(p.fd);
}

// Waits for the child (killing it on time) and records how it ended.
void reap_child(const ChildSpec& spec, pid_t pid, Clock::time_point t0, ChildResult& r) {
  int status = 0;
  while (true) {
    const pid_t w = waitpid(pid, &status, r.timed_out ? 0 : WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
    if (!r.timed_out && brdf::seconds_since(t0) > spec.timeout_s) {
      r.timed_out = true;
      kill_all(pid);
    } else if (w == 0) {
      usleep(1000);
    }
  }
  if (r.timed_out) kill(-pid, SIGKILL);  // anything left of the group
  r.seconds = brdf::seconds_since(t0);
  if (!r.timed_out) {
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  }
}

}  // namespace

std::string ChildResult::describe() const {
  if (!started) return "not started: " + err;
  if (timed_out) return "timed out after " + std::to_string(static_cast<int>(seconds)) + " s";
  if (signal != 0) return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit " + std::to_string(exit_code);
}

ChildResult run_child(const ChildSpec& spec) {
  ChildResult r;
  if (spec.argv.empty()) throw std::invalid_argument("run_child: empty argv");
  std::vector<std::string> env = child_environment(spec);
  std::vector<char*> envp, argv;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = spec.argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int out_pipe[2], err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  if (pipe2(err_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) exec_child(spec, argv.data(), envp.data(), out_pipe, err_pipe);
  setpgid(pid, pid);  // as the child does: whichever runs first
  r.started = true;
  close(out_pipe[1]);
  close(err_pipe[1]);
  collect_output(spec, pid, t0, out_pipe[0], err_pipe[0], r);
  reap_child(spec, pid, t0, r);
  return r;
}

Snapshot snapshot(const std::string& dir) {
  Snapshot s;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), dir, ec).string();
    if (it->is_directory(ec)) {
      s[rel] = "dir";
    } else if (it->is_regular_file(ec)) {
      const std::string bytes = read_file(it->path().string());
      s[rel] = std::to_string(bytes.size()) + " " + sha256_hex(bytes);
    } else {
      s[rel] = "other";
    }
  }
  return s;
}

std::vector<std::string> changes(const Snapshot& before, const Snapshot& after) {
  std::vector<std::string> out;
  for (const auto& [path, what] : after) {
    const auto it = before.find(path);
    if (it == before.end())
      out.push_back("new " + path);
    else if (it->second != what)
      out.push_back("changed " + path);
  }
  for (const auto& [path, what] : before)
    if (!after.count(path)) out.push_back("removed " + path);
  return out;
}

std::vector<std::string> temporaries(const Snapshot& before, const Snapshot& after) {
  std::vector<std::string> out;
  for (const auto& [path, what] : after)
    if (!before.count(path) && fs::path(path).filename().string().find(".tmp") != std::string::npos)
      out.push_back(path);
  return out;
}

std::string make_temp_dir(const std::string& prefix, const std::string& parent) {
  const char* env = std::getenv("TMPDIR");
  const std::string base = !parent.empty() ? parent : env && *env ? env : "/tmp";
  std::error_code ec;
  fs::create_directories(base, ec);
  std::string templ = base + "/" + prefix + "XXXXXX";
  if (!mkdtemp(templ.data()))
    throw std::runtime_error("mkdtemp " + templ + ": " + std::strerror(errno));
  return templ;
}

void remove_tree(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void copy_into(const std::vector<std::string>& files, const std::string& dir) {
  for (const std::string& f : files)
    fs::copy_file(f, fs::path(dir) / fs::path(f).filename(), fs::copy_options::overwrite_existing);
}

size_t count_lines(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += c == '\n';
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

}  // namespace brdf::fuzz
