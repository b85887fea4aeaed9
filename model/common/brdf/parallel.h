#pragma once
// Work items spread over threads: the per-n sweeps, the exhaustive checks'
// shares of the codes, the render's bands of rows.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <optional>
#include <thread>
#include <type_traits>
#include <vector>

namespace brdf {

// The indices 0 .. count-1 handed out one at a time to the threads of one
// parallel_workers call.
class WorkQueue {
 public:
  explicit WorkQueue(size_t count) : count_(count) {}
  // The next index not yet taken; nullopt when none is left or stop() was called.
  std::optional<size_t> next() {
    if (stopped_) return std::nullopt;
    const size_t i = next_.fetch_add(1);
    if (i >= count_) return std::nullopt;
    return i;
  }
  void stop() { stopped_ = true; }

 private:
  const size_t count_;
  std::atomic<size_t> next_{0};
  std::atomic<bool> stopped_{false};
};

// Runs worker(queue) on min(threads, count) threads (at least one) sharing
// one queue of the indices 0 .. count-1: for workers that set up their own
// state (a model each) before taking items.
template <typename Worker>
void parallel_workers(size_t count, unsigned threads, Worker worker) {
  WorkQueue queue(count);
  const size_t n = std::max<size_t>(1, std::min<size_t>(threads, count));
  std::vector<std::thread> pool;
  for (size_t t = 0; t < n; ++t) pool.emplace_back([&] { worker(queue); });
  for (std::thread& t : pool) t.join();
}

// Runs body(i) for every i in 0 .. count-1 on `threads` threads, each taking
// the next i not yet taken (the items' costs vary). A body that returns bool
// stops the run with false: the items not yet taken are skipped.
template <typename Body>
void parallel_for(size_t count, unsigned threads, Body body) {
  parallel_workers(count, threads, [&](WorkQueue& queue) {
    while (const std::optional<size_t> i = queue.next()) {
      if constexpr (std::is_same_v<std::invoke_result_t<Body&, size_t>, bool>) {
        if (!body(*i)) queue.stop();
      } else {
        body(*i);
      }
    }
  });
}

// Runs body(item) for every item of items, as above.
template <typename T, typename Body>
void parallel_for(const std::vector<T>& items, unsigned threads, Body body) {
  parallel_for(items.size(), threads, [&](size_t i) { return body(items[i]); });
}

}  // namespace brdf
