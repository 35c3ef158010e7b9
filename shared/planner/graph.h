// The planner's graph: a weighted digraph in CSR form over spans, so the algorithms work on any
// storage. StaticGraph<V, E> owns fixed-capacity arrays (static storage in the firmware; one
// heap block at setup on the host) and fills them from an edge list without allocating;
// ReverseGraph<V, E> holds the transposed CSR for searches towards a target.
//
// Memory: StaticGraph and ReverseGraph each take 4 bytes per state (+4) and 9 bytes per edge
// (target 4, weight 4, requirement 1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "shared/core/csr.h"
#include "shared/core/status.h"

namespace couplet::planner {

using StateId = std::uint32_t;
inline constexpr std::uint8_t kNoRequirement = 0xFF;  // edge is not a couple-edge
inline constexpr StateId kNoState = 0xFFFFFFFFu;      // only inside arrays (no predecessor)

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

// Checks what the algorithms rely on: offsets non-decreasing from 0 and within the arrays,
// targets in range, weights finite and ≥ 0. kCorrupt otherwise. O(V + E).
[[nodiscard]] Status validate_graph(const GraphView& g);

// The edge u → v a path through u, v takes: least weight, then an ordinary edge before a
// couple-edge, then the lower edge index. Empty when there is none. O(out-degree of u).
[[nodiscard]] std::optional<std::uint32_t> edge_between(const GraphView& g, StateId u, StateId v);

// An ordinary (not coupled) self-loop at v: the agent can wait in v without anyone's help.
[[nodiscard]] bool has_waiting_loop(const GraphView& g, StateId v);

namespace detail {
// The arrays of a fixed-capacity CSR graph and its view; StaticGraph and ReverseGraph fill them.
template <std::size_t kV, std::size_t kE>
class CsrArrays {
 public:
  [[nodiscard]] static constexpr std::size_t state_capacity() { return kV; }
  [[nodiscard]] static constexpr std::size_t edge_capacity() { return kE; }

  [[nodiscard]] GraphView view() const {
    const std::uint32_t n = state_count_;
    const std::uint32_t m = offsets_[n];
    return {n, std::span<const std::uint32_t>(offsets_, n + 1),
            std::span<const StateId>(targets_, m), std::span<const float>(weights_, m),
            std::span<const std::uint8_t>(requirement_, m)};
  }

 protected:
  // Counting-sorts the edges for_each(f) lists as f(from, to, weight, requirement) by source,
  // keeping their order per source. The caller has checked that they fit.
  template <class ForEach>
  void scatter(std::uint32_t state_count, const ForEach& for_each) {
    state_count_ = state_count;
    scatter_csr(state_count, offsets_, for_each,
                [&](std::uint32_t i, StateId to, float w, std::uint8_t r) {
                  targets_[i] = to;
                  weights_[i] = w;
                  requirement_[i] = r;
                });
  }

  std::uint32_t state_count_ = 0;
  std::uint32_t offsets_[kV + 1] = {};
  StateId targets_[kE] = {};
  float weights_[kE] = {};
  std::uint8_t requirement_[kE] = {};
};
}  // namespace detail

// Fixed-capacity CSR storage. build() sorts nothing and allocates nothing: it counts out-degrees,
// prefix-sums them and scatters the edges, keeping their input order per source.
template <std::size_t kV, std::size_t kE>
class StaticGraph : public detail::CsrArrays<kV, kE> {
 public:
  [[nodiscard]] static constexpr std::size_t bytes() { return sizeof(StaticGraph); }

  // kCapacityExceeded when the states or edges do not fit; kInvalidArgument for an endpoint out
  // of range or a weight that is negative, infinite or NaN. On error the graph keeps its contents.
  [[nodiscard]] Status build(std::uint32_t state_count, std::span<const EdgeInput> edges) {
    if (state_count > kV) return Status::kCapacityExceeded;
    if (edges.size() > kE) return Status::kCapacityExceeded;
    for (const EdgeInput& e : edges)
      if (e.from >= state_count || e.to >= state_count || !(e.weight >= 0.0f) ||
          !(e.weight <= kMaxWeight))
        return Status::kInvalidArgument;
    this->scatter(state_count, [&](const auto& f) {
      for (const EdgeInput& e : edges) f(e.from, e.to, e.weight, e.requirement);
    });
    return Status::kOk;
  }

  // Copies a graph that is already in CSR form (a model image's product), edge by edge through
  // the accessors, without a scratch edge list: offset(v) for v in [0, n], target(e), weight(e),
  // requirement(e). Same errors as build(), plus kCorrupt for offsets that are not monotone or
  // do not end at m. On error the graph is empty.
  template <class Offset, class Target, class Weight, class Requirement>
  [[nodiscard]] Status assign_csr(std::uint32_t n, std::uint32_t m, const Offset& offset,
                                  const Target& target, const Weight& weight,
                                  const Requirement& requirement) {
    if (n > kV || m > kE) return Status::kCapacityExceeded;
    this->state_count_ = 0;
    this->offsets_[0] = 0;
    if (offset(0) != 0 || offset(n) != m) return Status::kCorrupt;
    for (std::uint32_t v = 0; v < n; ++v) {
      const std::uint32_t a = offset(v), b = offset(v + 1);
      if (b < a || b > m) return Status::kCorrupt;
      this->offsets_[v] = a;
    }
    this->offsets_[n] = m;
    for (std::uint32_t e = 0; e < m; ++e) {
      const StateId t = target(e);
      const float w = weight(e);
      if (t >= n || !(w >= 0.0f) || !(w <= kMaxWeight)) return Status::kInvalidArgument;
      this->targets_[e] = t;
      this->weights_[e] = w;
      this->requirement_[e] = requirement(e);
    }
    this->state_count_ = n;
    return Status::kOk;
  }

 private:
  static constexpr float kMaxWeight = 3.0e38f;
};

// The transpose of a graph: the out-edges of v here are the in-edges of v there, with the same
// weight and requirement, listed by ascending source (then the source's edge order). A search on
// view() from t gives every state's cost *to* t. build() allocates nothing.
template <std::size_t kV, std::size_t kE>
class ReverseGraph : public detail::CsrArrays<kV, kE> {
 public:
  [[nodiscard]] static constexpr std::size_t bytes() { return sizeof(ReverseGraph); }

  // kCapacityExceeded when g does not fit. g must be valid (validate_graph).
  [[nodiscard]] Status build(const GraphView& g) {
    if (g.state_count > kV || g.edge_count() > kE) return Status::kCapacityExceeded;
    this->scatter(g.state_count, [&](const auto& f) {
      for (StateId u = 0; u < g.state_count; ++u)
        for (std::uint32_t i = g.begin(u); i < g.end(u); ++i)
          f(g.targets[i], u, g.weights[i], g.requirement[i]);
    });
    return Status::kOk;
  }
};

}  // namespace couplet::planner
