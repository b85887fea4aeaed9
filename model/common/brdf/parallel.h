#pragma once
// The per-n work of the sweeps (brdf-methods, brdf-cost) spread over threads.
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace brdf::sweep {

// Runs body(n) for every n of ns on `threads` threads, each taking the next
// n not yet taken (the cost of an n varies with it).
template <typename Body>
void parallel_for(const std::vector<int>& ns, unsigned threads, Body body) {
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < threads; ++i)
    pool.emplace_back([&] {
      for (size_t k; (k = next.fetch_add(1)) < ns.size();) body(ns[k]);
    });
  for (std::thread& t : pool) t.join();
}

}  // namespace brdf::sweep
