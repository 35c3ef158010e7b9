// The speed-matching receding horizon (Algorithm 2): how far along its plan an agent gets within
// T_H, and the first state in that window whose leaving edge is a couple-edge, i.e. where it must
// ask for collaboration and, one state before, wait for the replies (docs/design.md §3.9).
#pragma once

#include <cstdint>
#include <optional>

#include "shared/core/status.h"
#include "shared/planner/path.h"

namespace couplet::planner {

struct HorizonQuery {
  std::uint32_t current = 0;  // l: the agent's index in the plan
  double speed = 1.0;         // m/s; travel time of an edge = weight / speed (docs/design.md §3.8)
  double horizon = 0.0;       // T_H in seconds
};

// The couple-edge the agent meets first (Request's π_c, q_c are plan.state(index)).
struct RequestPoint {
  std::uint32_t index = 0;       // c: the state carrying req
  std::uint8_t requirement = 0;  // its req (index into the requirement table)
  std::uint32_t wait_index = 0;  // where the agent waits: the state before c along the walk,
                                 // or c itself when the agent is already there (c = l)
  double wait_time = 0.0;        // T_e: travel time from l to wait_index
};

struct Horizon {
  std::uint32_t end = 0;         // t: the last index in the horizon
  std::uint32_t steps = 0;       // edges walked from l to t
  double time = 0.0;             // travel time from l to t
  bool reached_horizon = false;  // time ≥ T_H; false when the whole remaining plan (one pass,
                                 // back to where the walk would repeat) takes less than T_H
  std::optional<RequestPoint> request;  // the first state l … t with req, if any
};

// Walks from l, wrapping from the end of the suffix to γ (Algorithm 2, lines 5–6), until the
// accumulated time reaches T_H or the walk would revisit a state of this pass. The current state
// counts: an agent standing on a req state must not leave it without replies.
// kInvalidArgument for an empty plan, speed ≤ 0 or non-finite, T_H < 0 or NaN;
// kOutOfRange for l ≥ plan.size().
[[nodiscard]] Result<Horizon> plan_horizon(const Plan& plan, const HorizonQuery& query);

// Cost (sum of weights) of walking the plan from index `from` to index `to`, wrapping at the end
// like the horizon: R−'s cost for Eq. 1 when `to` is the next accepting index. 0 when from = to.
// kOutOfRange for an index ≥ size; kNotFound when `to` is not ahead of `from` (a prefix index
// behind a suffix one).
[[nodiscard]] Result<double> plan_walk_cost(const Plan& plan, std::uint32_t from, std::uint32_t to);

}  // namespace couplet::planner
