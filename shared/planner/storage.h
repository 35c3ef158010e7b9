// Working memory of the planner's searches: a SearchSpace is the spans one Dijkstra run writes
// (distances, predecessors, heap), SearchBuffer<kV> owns one, and PlannerStorage<kV> owns
// everything the lasso, detour and inheritance searches need. Allocate these once at setup
// (static storage in the firmware); the searches then allocate nothing.
//
// Memory: SearchBuffer 21 bytes per state (dist 8, prev 4, heap slot 4, heap position 4, flags 1);
// PlannerStorage 46 bytes per state (two search buffers + a 4-byte scratch array).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "shared/planner/graph.h"
#include "shared/planner/indexed_heap.h"

namespace couplet::planner {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The arrays of one search, indexed by state. After a search: dist[v] is the cost from the
// sources (kInfinity if not reached); prev[v] the state before v on the chosen path (kNoState at
// a source); v is final when settled(v). On a reverse view "from the sources" reads "to the
// targets" and prev[v] is the next state towards them.
struct SearchSpace {
  std::span<double> dist;
  std::span<StateId> prev;
  std::span<std::uint32_t> heap;      // heap slots
  std::span<std::uint32_t> position;  // heap position, or IndexedMinHeap's kUnseen / kPopped
  std::span<std::uint8_t> flags;      // per-search marks (targets)

  [[nodiscard]] std::size_t capacity() const {
    std::size_t c = dist.size();
    if (prev.size() < c) c = prev.size();
    if (heap.size() < c) c = heap.size();
    if (position.size() < c) c = position.size();
    if (flags.size() < c) c = flags.size();
    return c;
  }
  [[nodiscard]] bool settled(StateId v) const {
    return position[v] == IndexedMinHeap<double>::kPopped;
  }
  [[nodiscard]] bool reached(StateId v) const { return dist[v] < kInfinity; }
  [[nodiscard]] IndexedMinHeap<double> frontier() const { return {dist, heap, position}; }
};

template <std::size_t kV>
class SearchBuffer {
 public:
  static_assert(kV > 0 && kV < IndexedMinHeap<double>::kPopped, "state capacity out of range");
  [[nodiscard]] static constexpr std::size_t state_capacity() { return kV; }
  [[nodiscard]] SearchSpace space() { return {dist_, prev_, heap_, position_, flags_}; }

 private:
  double dist_[kV];
  StateId prev_[kV];
  std::uint32_t heap_[kV];
  std::uint32_t position_[kV];
  std::uint8_t flags_[kV];
};

// What the composite searches (lasso, detour, union-model inheritance) work in: two search spaces
// (e.g. forward from the start and the cycle search, or forward and reverse) and a scratch list.
struct PlannerWorkspace {
  SearchSpace first;
  SearchSpace second;
  std::span<std::uint32_t> scratch;

  [[nodiscard]] std::size_t capacity() const {
    std::size_t c = first.capacity();
    if (second.capacity() < c) c = second.capacity();
    if (scratch.size() < c) c = scratch.size();
    return c;
  }
};

template <std::size_t kV>
class PlannerStorage {
 public:
  [[nodiscard]] static constexpr std::size_t state_capacity() { return kV; }
  [[nodiscard]] static constexpr std::size_t bytes_per_state() {
    return 2 * (sizeof(double) + sizeof(StateId) + 2 * sizeof(std::uint32_t) + 1) +
           sizeof(std::uint32_t);
  }
  [[nodiscard]] PlannerWorkspace workspace() { return {first_.space(), second_.space(), scratch_}; }

 private:
  SearchBuffer<kV> first_;
  SearchBuffer<kV> second_;
  std::uint32_t scratch_[kV];
};

}  // namespace couplet::planner
