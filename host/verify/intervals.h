// Interval arithmetic over seconds of a run: waits, locks and failures as sorted, disjoint
// half-open intervals, compared with a little slack (times are multiples of the tick written as
// decimals).
#pragma once

#include <utility>
#include <vector>

namespace couplet::verify {

inline constexpr double kEps = 1e-9;

// Sorted, disjoint half-open intervals [from, to).
using Intervals = std::vector<std::pair<double, double>>;

// Sorts v and joins the intervals that overlap or touch; empty ones are dropped.
[[nodiscard]] Intervals merged(Intervals v);
// Both arguments sorted and disjoint.
[[nodiscard]] Intervals intersect(const Intervals& x, const Intervals& y);
[[nodiscard]] Intervals subtract(const Intervals& x, const Intervals& y);
// t lies inside some interval, by more than the slack.
[[nodiscard]] bool contains(const Intervals& v, double t);

}  // namespace couplet::verify
