#include "brdf/temp_files.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

namespace brdf::temp_files {
namespace {

// A slot's name is read by the handler only while `used` is set; add()
// writes the name first and sets `used` last.
struct Slot {
  std::atomic<int> used{0};
  char path[kMaxPath];
};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

Slot g_slots[kMaxFiles];
std::mutex g_mutex;  // between threads; the handler takes no lock
std::once_flag g_installed;

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void on_signal(int sig) {
  const int saved = errno;
  for (Slot& s : g_slots)
    if (s.used.load(std::memory_order_acquire)) ::unlink(s.path);
  // The default action, so that the process ends as the signal says; the
  // signal stays blocked until the handler returns, and is delivered then.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);
  errno = saved;
}

}  // namespace

void install_handlers() {
  std::call_once(g_installed, [] {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int sig : kSignals) sigaddset(&sa.sa_mask, sig);  // one cleanup at a time
    sa.sa_flags = SA_RESTART;
    for (int sig : kSignals) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
      sigaction(sig, &sa, nullptr);
    }
  });
}

bool add(const std::string& path) {
  install_handlers();
  if (path.empty() || path.size() >= static_cast<size_t>(kMaxPath)) return false;
  std::lock_guard<std::mutex> lock(g_mutex);
  for (Slot& s : g_slots) {
    if (s.used.load(std::memory_order_relaxed)) continue;
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.used.store(1, std::memory_order_release);
    return true;
  }
  return false;
}

void remove(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (Slot& s : g_slots) {
    if (s.used.load(std::memory_order_relaxed) && path == s.path) {
      s.used.store(0, std::memory_order_release);
      return;
    }
  }
}

}  // namespace brdf::temp_files
