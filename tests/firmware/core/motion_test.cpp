// The walk along a hand-made lasso: edges take their time, the plan wraps to γ, and the agent
// does not cross (or enter) a couple-edge before its request is covered.
#include "firmware/core/motion.h"

#include <doctest/doctest.h>

#include <array>

using namespace couplet;
using namespace couplet::firmware;

namespace {

// Three states; the edge leaving state index 1 is a couple-edge (requirement 0); γ = 1.
void plan_three(Motion& m) {
  const std::array<planner::StateId, 3> states{10, 11, 12};
  const std::array<std::uint8_t, 3> req{planner::kNoRequirement, 0, planner::kNoRequirement};
  const std::array<float, 3> weights{1.0f, 2.0f, 3.0f};
  REQUIRE(m.plan().assign(states, req, weights, 1) == Status::kOk);
  m.reset();
}

}  // namespace

TEST_CASE("an edge takes its time and the plan wraps to gamma") {
  Motion m;
  plan_three(m);
  CHECK(m.current_state() == 10);
  m.depart(2.0);
  double budget = 1.5;
  CHECK_FALSE(m.travel(budget));
  CHECK(m.moving());
  budget = 1.0;
  CHECK(m.travel(budget));
  CHECK(budget == doctest::Approx(0.5));
  REQUIRE(m.advance() == Status::kOk);
  CHECK(m.current_state() == 11);
  REQUIRE(m.advance() == Status::kOk);
  CHECK(m.current_state() == 12);
  REQUIRE(m.advance() == Status::kOk);  // after the last state: back to γ
  CHECK(m.index() == 1);
  CHECK(m.current_state() == 11);
}

TEST_CASE("no departure into or across a couple-edge before the request is covered") {
  Motion m;
  plan_three(m);
  // Index 0: the next state carries the requirement (entering the coupled stay).
  CHECK_FALSE(m.may_leave(false, std::nullopt));
  CHECK_FALSE(m.may_leave(false, 0u));
  CHECK(m.may_leave(false, 1u));
  REQUIRE(m.advance() == Status::kOk);
  // Index 1: leaving it crosses the couple-edge.
  CHECK_FALSE(m.may_leave(false, std::nullopt));
  CHECK(m.may_leave(false, 1u));
  REQUIRE(m.advance() == Status::kOk);
  // Index 2: its next state (γ = 1) carries the requirement again.
  CHECK_FALSE(m.may_leave(false, std::nullopt));
}

TEST_CASE("a wait is traced once until it ends") {
  Motion m;
  plan_three(m);
  CHECK(m.begin_wait());
  CHECK_FALSE(m.begin_wait());
  CHECK(m.end_wait());
  CHECK_FALSE(m.end_wait());
}

TEST_CASE("a zero-cost suffix is a waiting cycle the agent never leaves") {
  Motion m;
  REQUIRE(m.stand_at(42) == Status::kOk);
  m.reset();
  CHECK(m.current_state() == 42);
  CHECK(m.in_waiting_cycle());
  plan_three(m);
  CHECK_FALSE(m.in_waiting_cycle());
}
