// The election rules one candidate applies to the bids it receives (Sec. V-B), fed hand-built
// Incoming lists: an already-serving helper first, then the balanced cost, then the lower id; an
// election goes ahead after its timeout without the candidates that stayed silent.
#include "firmware/core/elections.h"

#include <doctest/doctest.h>

#include <vector>

using namespace couplet;
using namespace couplet::firmware;

namespace {

constexpr std::uint16_t kRequester = 0;
constexpr std::uint32_t kRequest = 7;
constexpr std::uint8_t kProp = 2;
constexpr double kTimeout = ElectionTable::kTimeoutTicks * 0.5;

Incoming bid(std::uint16_t from, std::int32_t cost, bool serving = false) {
  const wire::Bid b{kRequest, kRequester,
                    kProp,    cost,
                    from,     static_cast<std::uint8_t>(serving ? wire::kBidAlreadyServing : 0)};
  return {from, 1, b};
}

// The election for the request, opened at time 0 with `candidates`.
Election& open(ElectionTable& t, std::initializer_list<std::uint16_t> candidates) {
  Election* e = t.open(kRequester, kRequest, kProp);
  REQUIRE(e != nullptr);
  e->have_request = true;
  for (std::uint16_t c : candidates) e->candidates.set(c);
  return *e;
}

void feed(ElectionTable& t, const std::vector<Incoming>& inbox) {
  for (const Incoming& in : inbox)
    if (const auto* b = std::get_if<wire::Bid>(&in.message)) CHECK(t.on_bid(*b, true));
}

// The agents that see themselves win when `self` decides at `now`.
std::vector<std::uint16_t> winners(ElectionTable& t, double now, std::uint16_t self) {
  std::vector<std::uint16_t> won;
  t.decide(now, kTimeout, self, [&](Election& e) { won.push_back(e.winner); });
  return won;
}

}  // namespace

TEST_CASE("an already-serving helper beats every ordinary bid, whatever their order") {
  const std::vector<std::vector<Incoming>> orders = {
      {bid(1, 0), bid(2, 5), bid(3, 9000, true)},
      {bid(3, 9000, true), bid(1, 0), bid(2, 5)},
      {bid(2, 5), bid(3, 9000, true), bid(1, 0)},
  };
  for (const auto& inbox : orders) {
    ElectionTable t;
    Election& e = open(t, {1, 2, 3});
    feed(t, inbox);
    CHECK(winners(t, 0.5, 3) == std::vector<std::uint16_t>{3});
    CHECK(e.decided);
    CHECK(e.have_winner);
    CHECK(e.winner == 3);
  }
}

TEST_CASE("the lower balanced cost wins among ordinary bids") {
  ElectionTable t;
  Election& e = open(t, {1, 2, 3});
  feed(t, {bid(1, 40), bid(2, 12), bid(3, 30)});
  CHECK(winners(t, 0.5, 1).empty());  // agent 1 sees it lost
  CHECK(e.winner == 2);
}

TEST_CASE("ties go to the lower id") {
  SUBCASE("equal costs") {
    ElectionTable t;
    Election& e = open(t, {1, 2, 3});
    feed(t, {bid(3, 25), bid(2, 25), bid(1, 25)});
    CHECK(winners(t, 0.5, 1) == std::vector<std::uint16_t>{1});
    CHECK(e.winner == 1);
  }
  SUBCASE("two serving helpers") {
    ElectionTable t;
    Election& e = open(t, {4, 6});
    feed(t, {bid(6, 0, true), bid(4, 0, true)});
    CHECK(winners(t, 0.5, 6).empty());
    CHECK(e.winner == 4);
  }
}

TEST_CASE("an election goes ahead after its timeout without silent candidates") {
  ElectionTable t;
  Election& e = open(t, {1, 2, 3});
  feed(t, {bid(3, 50), bid(2, 80)});  // candidate 1 stays silent
  CHECK(winners(t, kTimeout - 0.5, 3).empty());
  CHECK_FALSE(e.decided);  // still waiting for agent 1
  CHECK(winners(t, kTimeout, 3) == std::vector<std::uint16_t>{3});
  CHECK(e.decided);
  CHECK(e.winner == 3);
  // A bid after the decision changes nothing.
  feed(t, {bid(1, 0)});
  CHECK(e.winner == 3);
}

TEST_CASE("an election with every bid in is decided at once") {
  ElectionTable t;
  Election& e = open(t, {1, 2});
  feed(t, {bid(1, 50), bid(2, 80)});
  CHECK(winners(t, 0.0, 1) == std::vector<std::uint16_t>{1});
  CHECK(e.decided);
}

TEST_CASE("when every candidate declines nobody is elected") {
  ElectionTable t;
  Election& e = open(t, {1, 2});
  feed(t, {bid(1, kDecline), bid(2, kDecline)});
  CHECK(winners(t, 0.0, 1).empty());
  CHECK(e.decided);
  CHECK_FALSE(e.have_winner);
}

TEST_CASE("a second bid from the same bidder is not counted") {
  ElectionTable t;
  Election& e = open(t, {1, 2});
  feed(t, {bid(1, 50), bid(1, 10), bid(2, 30)});
  CHECK(winners(t, 0.0, 2) == std::vector<std::uint16_t>{2});
  CHECK(e.winner == 2);
}

TEST_CASE("a bid before the request opens the election only for a candidate") {
  ElectionTable t;
  const auto b = std::get<wire::Bid>(bid(1, 10).message);
  CHECK_FALSE(t.on_bid(b, false));
  CHECK(t.size() == 0);
  CHECK(t.on_bid(b, true));
  REQUIRE(t.size() == 1);
  // Without the request it is not decided, however long it waits.
  CHECK(winners(t, 100.0, 1).empty());
  CHECK_FALSE(t[0].decided);
}

TEST_CASE("a full table makes room by forgetting the oldest decided election") {
  ElectionTable t;
  for (std::uint32_t i = 0; i < kMaxElections; ++i) {
    Election* e = t.open(kRequester, i, kProp);
    REQUIRE(e != nullptr);
    e->have_request = true;
  }
  CHECK(t.open(kRequester, 9999, kProp) == nullptr);  // all undecided: nothing may go
  t[5].decided = true;
  t[5].decided_at = 1.0;
  t[9].decided = true;
  t[9].decided_at = 0.5;
  REQUIRE(t.open(kRequester, 9999, kProp) != nullptr);
  CHECK(t.find(kRequester, 9, kProp) == nullptr);
  CHECK(t.find(kRequester, 5, kProp) != nullptr);
}
