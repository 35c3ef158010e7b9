// Paths and plans in fixed storage. A Path is a state sequence where each state carries the
// weight and requirement (`req`, Sec. IV-B) of the edge that leaves it along the path; a Plan is
// a lasso: prefix ⊕ suffix with split index γ, its last state leading back to states[γ].
// Path and Plan are size-erased (they reference storage); PathBuffer<N> / PlanBuffer<N> own it.
//
// Memory: 9 bytes per path state (state 4, weight 4, req 1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/capacity.h"
#include "shared/core/status.h"
#include "shared/planner/graph.h"

namespace couplet::planner {

class Path {
 public:
  Path(const Path&) = delete;
  Path& operator=(const Path&) = delete;

  [[nodiscard]] std::size_t capacity() const { return states_.size(); }
  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] StateId state(std::uint32_t i) const { return states_[i]; }
  // Requirement of the edge leaving state i along the path (kNoRequirement: ordinary edge).
  [[nodiscard]] std::uint8_t requirement(std::uint32_t i) const { return req_[i]; }
  // Weight of the edge leaving state i along the path (0 for a path's last state).
  [[nodiscard]] float weight(std::uint32_t i) const { return weights_[i]; }
  [[nodiscard]] std::span<const StateId> states() const { return {states_.data(), size_}; }
  [[nodiscard]] std::span<const std::uint8_t> requirements() const { return {req_.data(), size_}; }
  [[nodiscard]] std::span<const float> weights() const { return {weights_.data(), size_}; }
  // Sum of the edge weights, in path order.
  [[nodiscard]] double cost() const;

  void clear() { size_ = 0; }
  // Appends a state whose leaving edge is not known yet (annotate() fills it in).
  [[nodiscard]] Status push_back(StateId s);
  // kCapacityExceeded when n > capacity(); new states are unset.
  [[nodiscard]] Status resize(std::uint32_t n);
  void set_state(std::uint32_t i, StateId s) { states_[i] = s; }
  // Fills weight and requirement of every state from the edge to the next one (edge_between);
  // the last state gets weight 0, no requirement. kNotFound when two consecutive states are not
  // joined by an edge, kOutOfRange for a state ≥ g.state_count.
  [[nodiscard]] Status annotate(const GraphView& g);
  // Copies explicit contents (all three spans the same length). kInvalidArgument otherwise.
  [[nodiscard]] Status assign(std::span<const StateId> states, std::span<const std::uint8_t> req,
                              std::span<const float> weights);
  [[nodiscard]] Status copy_from(const Path& other);

 protected:
  Path(std::span<StateId> states, std::span<std::uint8_t> req, std::span<float> weights)
      : states_(states), req_(req), weights_(weights) {}
  ~Path() = default;
  void set_leaving(std::uint32_t i, float w, std::uint8_t r) {
    weights_[i] = w;
    req_[i] = r;
  }

 private:
  std::span<StateId> states_;
  std::span<std::uint8_t> req_;
  std::span<float> weights_;
  std::uint32_t size_ = 0;
};

// A lasso plan (docs/design.md §3.7): states [0, γ) are the prefix, [γ, size) the suffix; the
// suffix starts at the accepting state and its last state's edge returns to states[γ], so the
// suffix is a cycle of size − γ ≥ 1 edges.
class Plan : public Path {
 public:
  [[nodiscard]] std::uint32_t gamma() const { return gamma_; }
  [[nodiscard]] std::uint32_t prefix_length() const { return gamma_; }
  [[nodiscard]] std::uint32_t suffix_length() const { return size() - gamma_; }
  [[nodiscard]] double prefix_cost() const { return prefix_cost_; }
  [[nodiscard]] double suffix_cost() const { return suffix_cost_; }
  // cost(prefix) + α·cost(suffix), the lasso objective.
  [[nodiscard]] double total_cost(double alpha) const {
    return prefix_cost_ + alpha * suffix_cost_;
  }
  // The index after i along the plan: i + 1, or γ after the last state.
  [[nodiscard]] std::uint32_t next(std::uint32_t i) const {
    return i + 1 < size() ? i + 1 : gamma_;
  }
  // States that are the source of a couple-edge along the plan.
  [[nodiscard]] std::uint32_t couple_edge_count() const;

  // Annotates like Path::annotate, closing the last state onto states[gamma], and sets the
  // costs. kInvalidArgument for an empty plan or gamma ≥ size().
  [[nodiscard]] Status annotate_lasso(const GraphView& g, std::uint32_t gamma);
  // Explicit contents (hand-made plans, a plan read from elsewhere).
  [[nodiscard]] Status assign(std::span<const StateId> states, std::span<const std::uint8_t> req,
                              std::span<const float> weights, std::uint32_t gamma);
  [[nodiscard]] Status copy_from(const Plan& other);
  void clear() {
    Path::clear();
    gamma_ = 0;
    prefix_cost_ = suffix_cost_ = 0.0;
  }

 protected:
  using Path::Path;
  ~Plan() = default;

 private:
  void update_costs();
  std::uint32_t gamma_ = 0;
  double prefix_cost_ = 0.0;
  double suffix_cost_ = 0.0;
};

namespace detail {
template <std::size_t kN>
struct PathArrays {
  StateId state_storage[kN];
  std::uint8_t req_storage[kN];
  float weight_storage[kN];
};
}  // namespace detail

// The storage a Path refers to lives in a base constructed before it (base-from-member).
template <std::size_t kN = kMaxPlanLength>
class PathBuffer : private detail::PathArrays<kN>, public Path {
 public:
  static_assert(kN > 0, "a path needs a positive capacity");
  PathBuffer() : Path(this->state_storage, this->req_storage, this->weight_storage) {}
  PathBuffer(const PathBuffer& o) : PathBuffer() { (void)copy_from(o); }
  PathBuffer& operator=(const PathBuffer& o) {
    (void)copy_from(o);  // same capacity: cannot fail
    return *this;
  }
};

template <std::size_t kN = kMaxPlanLength>
class PlanBuffer : private detail::PathArrays<kN>, public Plan {
 public:
  static_assert(kN > 0, "a plan needs a positive capacity");
  PlanBuffer() : Plan(this->state_storage, this->req_storage, this->weight_storage) {}
  PlanBuffer(const PlanBuffer& o) : PlanBuffer() { (void)copy_from(o); }
  PlanBuffer& operator=(const PlanBuffer& o) {
    (void)copy_from(o);
    return *this;
  }
};

}  // namespace couplet::planner
