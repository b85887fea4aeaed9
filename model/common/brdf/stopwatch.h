#pragma once
// Wall-clock seconds since a point, for the tools' progress lines and the
// stage times of their reports.
#include <chrono>

namespace brdf {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace brdf
