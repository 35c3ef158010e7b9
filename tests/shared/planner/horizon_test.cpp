#include <doctest/doctest.h>

#include <vector>

#include "shared/planner/horizon.h"

using namespace couplet;
using namespace couplet::planner;

namespace {

constexpr std::uint8_t N = kNoRequirement;

// Plan 10 11 | 12 13 14 (γ = 2); leaving weights 1 2 | 1 1 2 (14 → 12 closes the cycle);
// 13 is the source of a couple-edge with requirement 0.
PlanBuffer<16> door_plan() {
  PlanBuffer<16> p;
  const std::vector<StateId> states = {10, 11, 12, 13, 14};
  const std::vector<std::uint8_t> req = {N, N, N, 0, N};
  const std::vector<float> weights = {1, 2, 1, 1, 2};
  REQUIRE(p.assign(states, req, weights, 2) == Status::kOk);
  return p;
}

}  // namespace

TEST_CASE("hand-made plan: costs, next() wraps to γ") {
  const PlanBuffer<16> p = door_plan();
  CHECK(p.prefix_cost() == 3.0);
  CHECK(p.suffix_cost() == 4.0);
  CHECK(p.total_cost(0.5) == 5.0);
  CHECK(p.next(1) == 2);
  CHECK(p.next(4) == 2);
  CHECK(p.couple_edge_count() == 1);
}

TEST_CASE("horizon stops at the first index whose accumulated time reaches T_H") {
  const PlanBuffer<16> p = door_plan();
  const Result<Horizon> h = plan_horizon(p, HorizonQuery{0, 1.0, 2.5});
  REQUIRE(h.ok());
  CHECK(h->end == 2);
  CHECK(h->steps == 2);
  CHECK(h->time == 3.0);
  CHECK(h->reached_horizon);
  CHECK_FALSE(h->request.has_value());  // 13 lies beyond the horizon

  const Result<Horizon> exact = plan_horizon(p, HorizonQuery{0, 1.0, 3.0});
  REQUIRE(exact.ok());
  CHECK(exact->end == 2);  // time 3 ≥ T_H = 3: done
}

TEST_CASE("horizon finds the couple-edge's source and the state before it, where to wait") {
  const PlanBuffer<16> p = door_plan();
  const Result<Horizon> h = plan_horizon(p, HorizonQuery{0, 1.0, 3.5});
  REQUIRE(h.ok());
  CHECK(h->end == 3);
  REQUIRE(h->request.has_value());
  CHECK(h->request->index == 3);
  CHECK(h->request->requirement == 0);
  CHECK(h->request->wait_index == 2);
  CHECK(h->request->wait_time == 3.0);  // T_e: 10 → 11 → 12

  // Twice the speed, half the times: the same window needs half the horizon.
  const Result<Horizon> fast = plan_horizon(p, HorizonQuery{0, 2.0, 1.75});
  REQUIRE(fast.ok());
  REQUIRE(fast->request.has_value());
  CHECK(fast->request->wait_time == 1.5);
}

TEST_CASE("horizon wraps from the end of the suffix to γ") {
  const PlanBuffer<16> p = door_plan();
  const Result<Horizon> short_h = plan_horizon(p, HorizonQuery{4, 1.0, 1.5});
  REQUIRE(short_h.ok());
  CHECK(short_h->end == 2);  // 14 → 12 after the wrap
  CHECK_FALSE(short_h->request.has_value());

  const Result<Horizon> h = plan_horizon(p, HorizonQuery{4, 1.0, 2.5});
  REQUIRE(h.ok());
  CHECK(h->end == 3);
  CHECK(h->steps == 2);
  REQUIRE(h->request.has_value());
  CHECK(h->request->index == 3);
  CHECK(h->request->wait_index == 2);
  CHECK(h->request->wait_time == 2.0);
}

TEST_CASE("a req state at γ is waited for at the suffix's last state, not γ − 1") {
  PlanBuffer<8> p;
  const std::vector<StateId> states = {0, 1, 2, 3};
  const std::vector<std::uint8_t> req = {N, 5, N, N};
  const std::vector<float> weights = {1, 1, 1, 1};
  REQUIRE(p.assign(states, req, weights, 1) == Status::kOk);
  const Result<Horizon> h = plan_horizon(p, HorizonQuery{3, 1.0, 1.0});
  REQUIRE(h.ok());
  CHECK(h->end == 1);
  REQUIRE(h->request.has_value());
  CHECK(h->request->index == 1);
  CHECK(h->request->requirement == 5);
  CHECK(h->request->wait_index == 3);
  CHECK(h->request->wait_time == 0.0);
}

TEST_CASE("an agent standing on a req state must request before leaving it") {
  const PlanBuffer<16> p = door_plan();
  const Result<Horizon> h = plan_horizon(p, HorizonQuery{3, 1.0, 10.0});
  REQUIRE(h.ok());
  REQUIRE(h->request.has_value());
  CHECK(h->request->index == 3);
  CHECK(h->request->wait_index == 3);
  CHECK(h->request->wait_time == 0.0);
}

TEST_CASE("a horizon longer than the rest of the plan covers it once and says so") {
  const PlanBuffer<16> p = door_plan();
  const Result<Horizon> h = plan_horizon(p, HorizonQuery{0, 1.0, 100.0});
  REQUIRE(h.ok());
  CHECK_FALSE(h->reached_horizon);
  CHECK(h->steps == 5);  // 10 11 12 13 14 and back to 12
  CHECK(h->end == 2);
  CHECK(h->time == 7.0);
  REQUIRE(h->request.has_value());
  CHECK(h->request->index == 3);

  // From inside the suffix: one lap.
  const Result<Horizon> lap = plan_horizon(p, HorizonQuery{3, 1.0, 100.0});
  REQUIRE(lap.ok());
  CHECK(lap->steps == 3);
  CHECK(lap->end == 3);
  CHECK(lap->time == 4.0);

  // A zero-cost suffix cannot keep the walk going forever.
  PlanBuffer<4> idle;
  const std::vector<StateId> states = {7};
  const std::vector<std::uint8_t> req = {N};
  const std::vector<float> weights = {0};
  REQUIRE(idle.assign(states, req, weights, 0) == Status::kOk);
  const Result<Horizon> still = plan_horizon(idle, HorizonQuery{0, 1.0, 5.0});
  REQUIRE(still.ok());
  CHECK(still->steps == 1);
  CHECK(still->end == 0);
  CHECK_FALSE(still->reached_horizon);
}

TEST_CASE("horizon arguments outside their domain are errors") {
  const PlanBuffer<16> p = door_plan();
  CHECK(plan_horizon(p, HorizonQuery{5, 1.0, 1.0}).status() == Status::kOutOfRange);
  CHECK(plan_horizon(p, HorizonQuery{0, 0.0, 1.0}).status() == Status::kInvalidArgument);
  CHECK(plan_horizon(p, HorizonQuery{0, -1.0, 1.0}).status() == Status::kInvalidArgument);
  CHECK(plan_horizon(p, HorizonQuery{0, 1.0, -1.0}).status() == Status::kInvalidArgument);
  PlanBuffer<4> empty;
  CHECK(plan_horizon(empty, HorizonQuery{0, 1.0, 1.0}).status() == Status::kInvalidArgument);
  std::vector<StateId> s = {1};
  std::vector<std::uint8_t> r = {N};
  std::vector<float> w = {1};
  CHECK(empty.assign(s, r, w, 1) == Status::kInvalidArgument);  // γ past the end
}

TEST_CASE("plan_walk_cost sums the plan from one index to another, wrapping to γ") {
  const PlanBuffer<16> p = door_plan();
  CHECK(*plan_walk_cost(p, 0, 2) == 3.0);
  CHECK(*plan_walk_cost(p, 3, 2) == 3.0);  // 13 → 14 → 12
  CHECK(*plan_walk_cost(p, 2, 2) == 0.0);
  CHECK(*plan_walk_cost(p, 4, 3) == 3.0);
  CHECK(plan_walk_cost(p, 3, 0).status() == Status::kNotFound);  // the prefix is behind
  CHECK(plan_walk_cost(p, 0, 9).status() == Status::kOutOfRange);
}
