// Compressed sparse rows from a list of (row, item) pairs, by counting sort: the layout of the
// graphs, the union model's states by region and the model image's tables.
#pragma once

#include <cstddef>

namespace couplet {

// Fills offsets[0..rows] so that row r holds the slots [offsets[r], offsets[r + 1]) and hands
// every item its slot, keeping the input order within a row. `for_each(f)` calls
// f(row, item...) for every item, the same items in the same order each time (it runs twice);
// `emit(slot, item...)` stores one. Counts into offsets[row + 1], prefix-sums, scatters through
// offsets[row]++ (which leaves offsets shifted by one) and shifts back: no cursor array, no
// allocation. O(rows + items).
template <class Offset, class ForEach, class Emit>
constexpr void scatter_csr(std::size_t rows, Offset* offsets, const ForEach& for_each,
                           const Emit& emit) {
  for (std::size_t r = 0; r <= rows; ++r) offsets[r] = 0;
  for_each([&](auto row, const auto&...) { ++offsets[row + 1]; });
  for (std::size_t r = 0; r < rows; ++r) offsets[r + 1] += offsets[r];
  for_each([&](auto row, const auto&... item) { emit(offsets[row]++, item...); });
  for (std::size_t r = rows; r > 0; --r) offsets[r] = offsets[r - 1];
  offsets[0] = 0;
}

}  // namespace couplet
