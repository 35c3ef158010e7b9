#include "shared/planner/horizon.h"

#include <cmath>

namespace couplet::planner {

namespace {
// Edges a walk from l takes before it would repeat one: the rest of the prefix and one lap of
// the suffix.
std::uint32_t pass_length(const Plan& plan, std::uint32_t l) {
  return l < plan.gamma() ? plan.size() - l : plan.size() - plan.gamma();
}
}  // namespace

Result<Horizon> plan_horizon(const Plan& plan, const HorizonQuery& q) {
  if (plan.empty()) return Status::kInvalidArgument;
  if (!(q.speed > 0.0) || !std::isfinite(q.speed)) return Status::kInvalidArgument;
  if (!(q.horizon >= 0.0)) return Status::kInvalidArgument;
  if (q.current >= plan.size()) return Status::kOutOfRange;

  Horizon h;
  std::uint32_t k = q.current;
  if (plan.requirement(k) != kNoRequirement)
    h.request = RequestPoint{k, plan.requirement(k), k, 0.0};
  const std::uint32_t max_steps = pass_length(plan, q.current);
  // Algorithm 2, lines 2–11.
  while (h.time < q.horizon && h.steps < max_steps) {
    const double before = h.time;
    const std::uint32_t from = k;
    h.time += static_cast<double>(plan.weight(k)) / q.speed;
    k = plan.next(k);
    ++h.steps;
    if (!h.request && plan.requirement(k) != kNoRequirement)
      h.request = RequestPoint{k, plan.requirement(k), from, before};
  }
  h.end = k;
  h.reached_horizon = h.time >= q.horizon;
  return h;
}

Result<double> plan_walk_cost(const Plan& plan, std::uint32_t from, std::uint32_t to) {
  if (from >= plan.size() || to >= plan.size()) return Status::kOutOfRange;
  double cost = 0.0;
  std::uint32_t k = from;
  const std::uint32_t max_steps = pass_length(plan, from);
  for (std::uint32_t steps = 0; k != to; ++steps) {
    if (steps == max_steps) return Status::kNotFound;
    cost += static_cast<double>(plan.weight(k));
    k = plan.next(k);
  }
  return cost;
}

}  // namespace couplet::planner
