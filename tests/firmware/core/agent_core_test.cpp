// One AgentCore fed hand-built Incoming lists, without a team around it: a helper of the door
// deployment (tests/support/door.h) bids, wins, serves, keeps serving within its turn and lets
// others take the next request after T_u; and a step that overflows its trace buffer returns
// the real error with a fault event.
#include <doctest/doctest.h>

#include <vector>

#include "firmware/core/agent.h"
#include "tests/firmware/core/door_agent.h"

using namespace couplet;
using namespace couplet::firmware;

namespace {

constexpr std::uint16_t kHelper = 1;  // b1, of group belt_t (provides o)
constexpr std::uint16_t kRival = 3;   // another belt_t member
using testing::kBelt;
using testing::kCollectors;
using testing::kOther;
using testing::kSwitch;  // global proposition o

// A team of `n` agents: agent 1 is b1, agent 2 (when there) m1, agent 3 (when there) another
// belt_t member, the rest collectors.
std::vector<std::uint8_t> helper_team(std::uint16_t n, bool rival) {
  std::vector<std::uint8_t> groups(n, kCollectors);
  groups[kHelper] = kBelt;
  if (n > 2) groups[2] = kOther;
  if (rival && n > kRival) groups[kRival] = kBelt;
  return groups;
}

// b1's model (belt_t: the switch o and its parking spot x) booted on that team.
struct Helper : testing::DoorAgent {
  explicit Helper(std::uint16_t n, bool rival = true) : DoorAgent(kHelper, helper_team(n, rival)) {}
  // The Bid this agent sent in the last step to `to`.
  const wire::Bid* bid_to(std::uint16_t to) const { return sent_to<wire::Bid>(to); }
  bool replied_to(std::uint16_t to) const { return sent_to<wire::Reply>(to) != nullptr; }
};

Incoming request(std::uint16_t from, std::uint32_t tick, std::uint32_t id) {
  return {from, tick, testing::switch_request(from, id)};
}

Incoming rival_bid(std::uint16_t requester, std::uint32_t tick, std::uint32_t id,
                   std::int32_t cost) {
  return {kRival, tick, wire::Bid{id, requester, kSwitch, cost, kRival, 0}};
}

}  // namespace

TEST_CASE("a helper fed requests wins, serves, and after T_u lets another candidate take over") {
  Helper h(6);
  const double tick = h.s.run.tick;
  const double ultimate = h.s.run.ultimate_time;
  // Tick 1: collector 0 asks for o; b1 prices its detour and bids to the other candidate.
  REQUIRE(h.step(1, {request(0, 0, 1)}) == Status::kOk);
  const wire::Bid* first = h.bid_to(kRival);
  REQUIRE(first != nullptr);
  CHECK(first->cost != kDecline);
  CHECK((first->flags & wire::kBidAlreadyServing) == 0);
  CHECK(h.bid_to(0) == nullptr);  // the requester is no candidate
  // Tick 2: the rival's bid is worse: b1 is elected and sets out for the switch.
  REQUIRE(h.step(2, {rival_bid(0, 1, 1, first->cost + 1000)}) == Status::kOk);
  CHECK(h.core->serves(0));
  CHECK(h.core->mode() == AgentMode::kLocked);
  const double elected_at = 2 * tick;
  // It replies once it stands at the switch.
  bool replied = false;
  std::uint32_t t = 3;
  for (; t < 20 && !replied; ++t) {
    REQUIRE(h.step(t, {}) == Status::kOk);
    replied = h.replied_to(0);
  }
  REQUIRE(replied);
  // Within its turn, another collector's request is served from where it stands.
  REQUIRE(t * tick < elected_at + ultimate);
  REQUIRE(h.step(t, {request(4, t - 1, 1)}) == Status::kOk);
  const wire::Bid* serving = h.bid_to(kRival);
  REQUIRE(serving != nullptr);
  CHECK((serving->flags & wire::kBidAlreadyServing) != 0);
  CHECK(serving->cost == 0);
  REQUIRE(h.step(t + 1, {rival_bid(4, t, 1, 0)}) == Status::kOk);
  CHECK(h.core->serves(4));
  // After T_u of service a third requester gets a decline: the rival takes it.
  const auto late = static_cast<std::uint32_t>((elected_at + ultimate) / tick) + 1;
  REQUIRE(late > t + 1);
  for (std::uint32_t k = t + 2; k < late; ++k) REQUIRE(h.step(k, {}) == Status::kOk);
  REQUIRE(h.step(late, {request(5, late - 1, 1)}) == Status::kOk);
  const wire::Bid* declined = h.bid_to(kRival);
  REQUIRE(declined != nullptr);
  CHECK(declined->cost == kDecline);
  CHECK((declined->flags & wire::kBidAlreadyServing) == 0);
  CHECK(h.core->serves(0));  // it still keeps the ones it serves
  CHECK(h.core->serves(4));
}

TEST_CASE("a step that overflows its trace buffer returns that error and ends with a fault") {
  // 254 collectors ask in one tick; b1 is the only candidate, so it bids (a trace each), decides
  // every election itself within the step and is elected for as many as it may serve (a trace
  // each again).
  Helper h(static_cast<std::uint16_t>(kMaxAgents), false);
  std::vector<Incoming> inbox;
  for (std::uint16_t a = 0; a < kMaxAgents; ++a)
    if (a != kHelper && h.groups[a] == kCollectors) inbox.push_back(request(a, 0, 1));
  REQUIRE(inbox.size() + kMaxServed > kMaxTraces);
  const Status st = h.step(1, inbox);
  CHECK(st == Status::kCapacityExceeded);
  REQUIRE(h.core->fault());
  CHECK(h.core->fault()->site == FaultSite::kTraces);
  CHECK(h.core->fault()->time_ms == static_cast<std::uint32_t>(1000 * h.s.run.tick));
  REQUIRE(h.core->traces().size() == kMaxTraces);
  const wire::Trace& last = h.core->traces().back();
  CHECK(last.event == wire::TraceEvent::kFault);
  CHECK(last.other == static_cast<std::uint16_t>(FaultSite::kTraces));
  CHECK(last.value == static_cast<std::int32_t>(Status::kCapacityExceeded));
  // The error stays: later steps return it too, without a second fault event.
  CHECK(h.step(2, {}) == Status::kCapacityExceeded);
  for (const wire::Trace& tr : h.core->traces()) CHECK(tr.event != wire::TraceEvent::kFault);
}
