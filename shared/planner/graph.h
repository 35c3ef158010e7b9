// The planner's graph: a weighted digraph in CSR form over spans, so the algorithms work on any
// storage. StaticGraph<V, E> owns fixed-capacity arrays (static storage in the firmware; one
// heap block at setup on the host) and fills them from an edge list without allocating.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/status.h"

namespace couplet::planner {

using StateId = std::uint32_t;
inline constexpr std::uint8_t kNoRequirement = 0xFF;  // edge is not a couple-edge

// Read-only CSR view: the out-edges of v are [offsets[v], offsets[v+1]).
struct GraphView {
  std::uint32_t state_count = 0;
  std::span<const std::uint32_t> offsets;  // state_count + 1 entries
  std::span<const StateId> targets;
  std::span<const float> weights;             // ≥ 0
  std::span<const std::uint8_t> requirement;  // requirement-table index, or kNoRequirement

  [[nodiscard]] std::uint32_t edge_count() const {
    return state_count == 0 ? 0 : offsets[state_count];
  }
  [[nodiscard]] std::uint32_t begin(StateId v) const { return offsets[v]; }
  [[nodiscard]] std::uint32_t end(StateId v) const { return offsets[v + 1]; }
};

// One edge while building.
struct EdgeInput {
  StateId from = 0;
  StateId to = 0;
  float weight = 0.0f;
  std::uint8_t requirement = kNoRequirement;
};

// Fixed-capacity CSR storage. build() sorts nothing and allocates nothing: it counts out-degrees,
// prefix-sums them and scatters the edges, keeping their input order per source.
template <std::size_t kV, std::size_t kE>
class StaticGraph {
 public:
  [[nodiscard]] static constexpr std::size_t state_capacity() { return kV; }
  [[nodiscard]] static constexpr std::size_t edge_capacity() { return kE; }

  [[nodiscard]] Status build(std::uint32_t state_count, std::span<const EdgeInput> edges) {
    if (state_count > kV) return Status::kCapacityExceeded;
    if (edges.size() > kE) return Status::kCapacityExceeded;
    for (const EdgeInput& e : edges)
      if (e.from >= state_count || e.to >= state_count || !(e.weight >= 0.0f))
        return Status::kInvalidArgument;
    state_count_ = state_count;
    for (std::uint32_t v = 0; v <= state_count; ++v) offsets_[v] = 0;
    for (const EdgeInput& e : edges) ++offsets_[e.from + 1];
    for (std::uint32_t v = 0; v < state_count; ++v) offsets_[v + 1] += offsets_[v];
    for (std::uint32_t v = 0; v < state_count; ++v) cursor_[v] = offsets_[v];
    for (const EdgeInput& e : edges) {
      const std::uint32_t i = cursor_[e.from]++;
      targets_[i] = e.to;
      weights_[i] = e.weight;
      requirement_[i] = e.requirement;
    }
    return Status::kOk;
  }

  [[nodiscard]] GraphView view() const {
    const std::uint32_t n = state_count_;
    const std::uint32_t m = offsets_[n];
    return {n, std::span<const std::uint32_t>(offsets_, n + 1),
            std::span<const StateId>(targets_, m), std::span<const float>(weights_, m),
            std::span<const std::uint8_t>(requirement_, m)};
  }

 private:
  std::uint32_t state_count_ = 0;
  std::uint32_t offsets_[kV + 1] = {};
  std::uint32_t cursor_[kV] = {};
  StateId targets_[kE] = {};
  float weights_[kE] = {};
  std::uint8_t requirement_[kE] = {};
};

}  // namespace couplet::planner
