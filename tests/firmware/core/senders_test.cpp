// Senders bound to links: one AgentCore of the door deployment (tests/support/door.h) fed
// hand-built Incoming lists. A message of every peer type that names another agent than its
// sender, or claims what the protocol never lets its sender claim, is refused: no effect,
// counted, traced as kForged; the honest message of the same shape still works.
#include <doctest/doctest.h>

#include <limits>
#include <vector>

#include "firmware/core/agent.h"
#include "tests/firmware/core/door_agent.h"

using namespace couplet;
using namespace couplet::firmware;

namespace {

// Six agents: 0, 4, 5 collectors (group 0), 1 and 3 belt_t (group 1, provide o), 2 belt_m
// (group 2, provides o2).
constexpr std::uint16_t kCollector = 0, kSendHelper = 1, kOtherBelt = 2, kSendRival = 3, kPeer = 4;
constexpr std::uint16_t kTeam = 6;
using testing::kBelt;
using testing::kCollectors;
using testing::kOther;
using testing::kSwitch;   // global proposition o
using testing::kSwitch2;  // o2

// One agent of that team, steps that must succeed.
struct Agent : testing::DoorAgent {
  explicit Agent(std::uint16_t self)
      : DoorAgent(self, {kCollectors, kBelt, kOther, kBelt, kCollectors, kCollectors}) {}
  void step(std::uint32_t tick, const std::vector<Incoming>& inbox) {
    REQUIRE(core->step(tick, inbox) == Status::kOk);
  }
};

wire::Warning crash_of(std::uint16_t failed, std::uint16_t reporter) {
  wire::Warning w;
  w.failure_id = (10u << 8) | failed;
  w.failed_agent = failed;
  w.reporter = reporter;
  w.kind = wire::FailureKind::kCrash;
  w.task = failed;
  return w;
}

wire::Confirm confirm_of(std::uint16_t requester, std::uint16_t helper) {
  wire::Confirm c;
  c.requester = requester;
  c.request_id = 1;
  c.propositions = PropSet{1} << kSwitch;
  REQUIRE(c.helpers.push_back(helper) == Status::kOk);
  return c;
}

struct ForgedRow {
  const char* what;
  Incoming in;
  ForgedReason reason;
  std::uint16_t claimed;
};

// Refused, counted once, traced once with the sender, the agent named, the type and the rule.
void check_refused(Agent& a, const ForgedRow& row) {
  INFO(row.what);
  const std::uint32_t received = a.core->stats().received;
  a.step(1, {row.in});
  CHECK(a.core->stats().forged == 1);
  CHECK(a.core->stats().received == received);  // not even heard
  const auto forged = a.traced(wire::TraceEvent::kForged);
  REQUIRE(forged.size() == 1);
  CHECK(forged[0].other == row.claimed);
  CHECK(forged[0].request_id == row.in.sender);
  CHECK(forged[0].props == static_cast<PropSet>(row.reason));
  CHECK(forged[0].value == static_cast<std::int32_t>(type_of(row.in.message)));
}

constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();

}  // namespace

TEST_CASE("the helper refuses every peer message whose agent fields or claims its sender breaks") {
  using R = ForgedReason;
  wire::Bid serving_bid{1, kCollector, kSwitch, 5, kSendRival, wire::kBidAlreadyServing};
  wire::Warning break_of_other = crash_of(kPeer, kCollector);
  break_of_other.kind = wire::FailureKind::kBreak;
  wire::Heartbeat foreign_task;
  foreign_task.task = kCollector;  // belt_t may inherit nothing in this team
  wire::Confirm to_rival = confirm_of(kCollector, kSendRival);
  const std::vector<ForgedRow> rows = {
      {"a Request naming another requester",
       {kCollector, 0, testing::switch_request(kPeer, 1)},
       R::kSender,
       kPeer},
      {"a Bid naming another bidder",
       {kCollector, 0, wire::Bid{1, kPeer, kSwitch, 10, kSendRival, 0}},
       R::kSender,
       kSendRival},
      {"a Bid of cost INT32_MIN",
       {kSendRival, 0, wire::Bid{1, kCollector, kSwitch, kMin, kSendRival, 0}},
       R::kCost,
       kSendRival},
      {"an 'already serving' Bid that costs something",
       {kSendRival, 0, serving_bid},
       R::kCost,
       kSendRival},
      {"a Bid from a group that does not provide the proposition",
       {kPeer, 0, wire::Bid{1, kCollector, kSwitch, 10, kPeer, 0}},
       R::kRole,
       kPeer},
      {"a Bid for its own request",
       {kSendRival, 0, wire::Bid{1, kSendRival, kSwitch, 10, kSendRival, 0}},
       R::kRole,
       kSendRival},
      {"a Reply naming another helper",
       {kSendRival, 0, wire::Reply{kOtherBelt, kSendHelper, 1, kSwitch2}},
       R::kSender,
       kOtherBelt},
      {"a Confirm naming another requester",
       {kCollector, 0, confirm_of(kPeer, kSendHelper)},
       R::kSender,
       kPeer},
      {"a Confirm for other helpers", {kCollector, 0, to_rival}, R::kRequest, kSendHelper},
      {"a Heartbeat from another group", {kCollector, 0, wire::Heartbeat{}}, R::kRole, kCollector},
      {"a Heartbeat for a task its group may not run",
       {kSendRival, 0, foreign_task},
       R::kRole,
       kCollector},
      {"a Warning naming another reporter",
       {kPeer, 0, crash_of(kCollector, kSendRival)},
       R::kSender,
       kSendRival},
      {"a crash Warning from outside the failed agent's group",
       {kSendRival, 0, crash_of(kPeer, kSendRival)},
       R::kReporter,
       kPeer},
      {"a break Warning about another agent", {kCollector, 0, break_of_other}, R::kReporter, kPeer},
      {"an Inherit naming another inheritor",
       {kSendRival, 0, wire::Inherit{7, kPeer, 100}},
       R::kSender,
       kPeer},
      {"an Inherit of cost INT32_MIN",
       {kSendRival, 0, wire::Inherit{7, kSendRival, kMin}},
       R::kCost,
       kSendRival},
      {"a Return naming another agent",
       {kSendRival, 0, wire::Return{7, kPeer, 0}},
       R::kSender,
       kPeer},
      {"a message from itself",
       {kSendHelper, 0, wire::Return{0, kSendHelper, 0}},
       R::kSender,
       kSendHelper},
      {"a message from outside the deployment",
       {kTeam, 0, wire::Return{0, kTeam, 0}},
       R::kSender,
       kTeam},
  };
  for (const ForgedRow& row : rows) {
    Agent helper(kSendHelper);
    check_refused(helper, row);
  }
}

TEST_CASE("the honest messages of the same shapes are not refused") {
  Agent helper(kSendHelper);
  wire::Heartbeat own;
  own.task = kSendRival;
  helper.step(1, {{kCollector, 0, testing::switch_request(kCollector, 1)},
                  {kSendRival, 0, wire::Bid{1, kCollector, kSwitch, 0, kSendRival, 0}},
                  {kSendRival, 0, own},
                  {kCollector, 0, crash_of(kPeer, kCollector)},
                  {kSendRival, 0, wire::Inherit{7, kSendRival, 100}},
                  {kSendRival, 0, wire::Return{7, kSendRival, 0}}});
  CHECK(helper.core->stats().forged == 0);
  CHECK(helper.traced(wire::TraceEvent::kForged).empty());
  CHECK(helper.core->knows_failed(kPeer));  // the crash Warning from its group was taken
  // The rival's bid of 0 beat the helper's own: it is not elected.
  CHECK(!helper.core->serves(kCollector));
}

TEST_CASE("a bid of INT32_MIN wins nothing: the honest helper is elected after the timeout") {
  Agent helper(kSendHelper);
  helper.step(1, {{kCollector, 0, testing::switch_request(kCollector, 1)}});
  const wire::Bid* mine = helper.sent_to<wire::Bid>(kSendRival);
  REQUIRE(mine != nullptr);
  REQUIRE(mine->cost != kDecline);
  helper.step(2, {{kSendRival, 1, wire::Bid{1, kCollector, kSwitch, kMin, kSendRival, 0}}});
  CHECK(helper.core->stats().forged == 1);
  bool elected = helper.core->serves(kCollector);
  for (std::uint32_t t = 3; t < 3 + ElectionTable::kTimeoutTicks && !elected; ++t) {
    helper.step(t, {});
    elected = helper.core->serves(kCollector);
  }
  CHECK(elected);
}

TEST_CASE("a forged crash Warning fails nobody, a forged Confirm releases no helper") {
  Agent helper(kSendHelper);
  // A collector cannot report a belt member crashed: only the rival (its group) could.
  helper.step(1, {{kCollector, 0, crash_of(kSendRival, kCollector)}});
  CHECK(!helper.core->knows_failed(kSendRival));
  CHECK(helper.traced(wire::TraceEvent::kWarningReceived).empty());
  // Elected for collector 0 (the rival declines); a Confirm from collector 4 in 0's name does
  // not release it, 0's own does.
  helper.step(2, {{kCollector, 1, testing::switch_request(kCollector, 1)}});
  helper.step(3, {{kSendRival, 2, wire::Bid{1, kCollector, kSwitch, kDecline, kSendRival, 0}}});
  REQUIRE(helper.core->serves(kCollector));
  helper.step(4, {{kPeer, 3, confirm_of(kCollector, kSendHelper)}});
  CHECK(helper.core->serves(kCollector));
  CHECK(helper.core->stats().forged == 2);
  helper.step(5, {{kCollector, 4, confirm_of(kCollector, kSendHelper)}});
  CHECK(!helper.core->serves(kCollector));
  CHECK(helper.traced(wire::TraceEvent::kConfirmReceived).size() == 1);
}

TEST_CASE("the requester takes Replies only from a provider, for a request it made") {
  Agent collector(kCollector);
  // Its first step asks for the door's switches.
  collector.step(1, {});
  const wire::Request* asked = collector.sent_to<wire::Request>(kSendHelper);
  REQUIRE(asked != nullptr);
  const std::uint32_t id = asked->request_id;
  using R = ForgedReason;
  const std::vector<ForgedRow> rows = {
      {"a Reply in another helper's name",
       {kSendRival, 1, wire::Reply{kSendHelper, kCollector, id, kSwitch}},
       R::kSender,
       kSendHelper},
      {"a Reply from a group that does not provide the proposition",
       {kOtherBelt, 1, wire::Reply{kOtherBelt, kCollector, id, kSwitch}},
       R::kRole,
       kOtherBelt},
      {"a Reply for a request never made",
       {kSendHelper, 1, wire::Reply{kSendHelper, kCollector, id + 1, kSwitch}},
       R::kRequest,
       kCollector},
      {"a Reply for another requester",
       {kSendHelper, 1, wire::Reply{kSendHelper, kPeer, id, kSwitch}},
       R::kRequest,
       kPeer},
  };
  std::uint32_t tick = 2;
  std::uint32_t forged = 0;
  for (const ForgedRow& row : rows) {
    INFO(row.what);
    collector.step(tick++, {row.in});
    CHECK(collector.core->stats().forged == ++forged);
    const auto t = collector.traced(wire::TraceEvent::kForged);
    REQUIRE(t.size() == 1);
    CHECK(t[0].other == row.claimed);
    CHECK(t[0].props == static_cast<PropSet>(row.reason));
    CHECK(collector.traced(wire::TraceEvent::kReplyReceived).empty());
  }
  // The helper's own Reply counts.
  collector.step(tick,
                 {{kSendHelper, tick - 1, wire::Reply{kSendHelper, kCollector, id, kSwitch}}});
  CHECK(collector.core->stats().forged == forged);
  const auto replied = collector.traced(wire::TraceEvent::kReplyReceived);
  REQUIRE(replied.size() == 1);
  CHECK(replied[0].other == kSendHelper);
}

TEST_CASE("a flood of refused messages is counted whole but traced only up to the step's limit") {
  Agent helper(kSendHelper);
  std::vector<Incoming> flood(kMaxTraces + 10, {kCollector, 0, testing::switch_request(kPeer, 1)});
  helper.step(1, flood);
  CHECK(helper.core->stats().forged == flood.size());
  CHECK(helper.traced(wire::TraceEvent::kForged).size() == kMaxForgedTraces);
  CHECK(!helper.core->fault());
}
