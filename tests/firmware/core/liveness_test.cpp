// Crash detection within a group (docs/design.md §3.10): a member silent for kHeartbeatMisses
// heartbeat periods is lost, and the lowest-id live member still heard reports it.
#include "firmware/core/liveness.h"

#include <doctest/doctest.h>

#include <array>

using namespace couplet;
using namespace couplet::firmware;

namespace {

struct Team {
  std::array<std::uint8_t, 5> groups{0, 0, 0, 0, 1};  // agent 4 is in another group
  TeamView view(std::uint16_t self) const {
    TeamView t;
    t.self = self;
    t.agent_count = 5;
    t.agent_group = groups;
    t.tick = 0.5;
    return t;
  }
};

}  // namespace

TEST_CASE("a member silent for three heartbeat periods is lost; the lowest live one reports") {
  const Team team;
  Liveness l;
  l.reset(0.5);
  REQUIRE(l.period() == 2);  // one heartbeat per second at 0.5 s ticks
  for (std::uint16_t a = 0; a < 5; ++a) l.heard(a, 1);
  l.heard(1, 5);
  l.heard(2, 5);
  l.heard(3, 5);
  // Agent 0 was last heard at tick 1: silent past 1 + 3·2 from tick 8 on.
  CHECK(l.silent(team.view(2), 7).agents.none());
  const Silent s = l.silent(team.view(2), 8);
  CHECK(s.agents.count() == 1);
  CHECK(s.agents.test(0));
  CHECK(s.reporter == 1);  // not 0: the lost one does not report itself
  // Agent 4 is in another group: never counted here, however silent.
  CHECK_FALSE(l.silent(team.view(2), 100).agents.test(4));
}

TEST_CASE("a failed member is no longer watched") {
  const Team team;
  Liveness l;
  l.reset(0.5);
  l.peer(0).failed = true;
  CHECK_FALSE(l.silent(team.view(1), 100).agents.test(0));
  CHECK_FALSE(l.live_own(0));
  CHECK(l.live_own(1));
  l.peer(1).task = 0;  // agent 1 inherited agent 0's task
  CHECK_FALSE(l.live_own(1));
  CHECK(l.runner_of(0, 5) == 1);
  CHECK(l.runner_of(3, 5) == 3);
}

TEST_CASE("heartbeats go out once per period") {
  Liveness l;
  l.reset(0.5);
  CHECK(l.heartbeat_due(0));
  CHECK_FALSE(l.heartbeat_due(1));
  CHECK(l.heartbeat_due(2));
  CHECK_FALSE(l.heartbeat_due(3));
}

TEST_CASE("a lost link counts as silence from one more period on") {
  const Team team;
  Liveness l;
  l.reset(0.5);
  for (std::uint16_t a = 0; a < 4; ++a) l.heard(a, 20);
  l.link_lost(3, 20);
  CHECK(l.silent(team.view(0), 22).agents.none());
  CHECK(l.silent(team.view(0), 23).agents.test(3));
}
