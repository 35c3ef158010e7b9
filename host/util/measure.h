// Small measuring helpers for the host's timings and benchmarks.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace couplet {

// Wall seconds since t0.
[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The middle sample (the upper of the two middle ones for an even count); 0 for none.
[[nodiscard]] inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace couplet
