#include "host/verify/intervals.h"

#include <algorithm>

namespace couplet::verify {

Intervals merged(Intervals v) {
  std::sort(v.begin(), v.end());
  Intervals out;
  for (const auto& [a, b] : v) {
    if (b <= a) continue;
    if (!out.empty() && a <= out.back().second + kEps)
      out.back().second = std::max(out.back().second, b);
    else
      out.emplace_back(a, b);
  }
  return out;
}

Intervals intersect(const Intervals& x, const Intervals& y) {
  Intervals out;
  std::size_t i = 0, j = 0;
  while (i < x.size() && j < y.size()) {
    const double a = std::max(x[i].first, y[j].first);
    const double b = std::min(x[i].second, y[j].second);
    if (a < b) out.emplace_back(a, b);
    (x[i].second < y[j].second ? i : j)++;
  }
  return out;
}

Intervals subtract(const Intervals& x, const Intervals& y) {
  Intervals out;
  for (auto [a, b] : x) {
    for (const auto& [c, d] : y) {
      if (d <= a || c >= b) continue;
      if (c > a) out.emplace_back(a, c);
      a = std::max(a, d);
      if (a >= b) break;
    }
    if (a < b) out.emplace_back(a, b);
  }
  return out;
}

bool contains(const Intervals& v, double t) {
  for (const auto& [a, b] : v)
    if (a <= t + kEps && t < b - kEps) return true;
  return false;
}

}  // namespace couplet::verify
