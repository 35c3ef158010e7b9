// The inheritance election's table (Sec. VI): the lowest bid among live candidates wins (ties:
// the lower id), and a full table forgets a closed election before a decided one.
#include <doctest/doctest.h>

#include "firmware/core/failover.h"

using namespace couplet;
using namespace couplet::firmware;

namespace {

FailoverElection election(std::uint32_t id, std::initializer_list<std::uint16_t> candidates) {
  FailoverElection f;
  f.failure_id = id;
  for (std::uint16_t c : candidates) f.candidates.set(c);
  return f;
}

}  // namespace

TEST_CASE("the lowest inheritance bid of a live candidate wins; ties go to the lower id") {
  FailoverElection f = election(1, {1, 2, 3, 4});
  f.record({1, 3, 500});
  f.record({1, 2, 700});
  f.record({1, 4, 500});
  f.record({1, 1, 100});
  f.record({1, 9, 0});   // not a candidate
  f.record({1, 3, 10});  // a second bid from 3
  const auto all_live = [](std::uint16_t) { return true; };
  const auto one_down = [](std::uint16_t x) { return x != 1; };
  CHECK(f.pick(5, all_live));
  CHECK(f.best == 1);
  CHECK(f.pick(5, one_down));
  CHECK(f.best == 3);  // 3 and 4 both bid 500
  CHECK(f.best_cost == 500);
}

TEST_CASE("declines elect nobody") {
  FailoverElection f = election(1, {1, 2});
  f.record({1, 1, kDecline});
  f.record({1, 2, kDecline});
  CHECK_FALSE(f.pick(3, [](std::uint16_t) { return true; }));
}

TEST_CASE("the table sorts by failure and makes room by forgetting closed elections first") {
  FailoverTable t;
  const auto never = [](auto) { return false; };
  const auto always = [](auto) { return true; };
  for (std::uint32_t i = 0; i < kMaxFailovers; ++i)
    REQUIRE(t.add(election(100 - i, {}), never, never) == Status::kOk);
  t.sort();
  CHECK(t.begin()->failure_id == 100 - (kMaxFailovers - 1));
  CHECK(t.add(election(500, {}), always, never) == Status::kCapacityExceeded);
  (t.begin() + 3)->decided = true;
  (t.begin() + 7)->closed = true;
  const std::uint32_t closed = (t.begin() + 7)->failure_id;
  REQUIRE(t.add(election(500, {}), always, never) == Status::kOk);
  for (const FailoverElection& f : t) CHECK(f.failure_id != closed);
  // Next, a decided one whose task is held and that no winner is waiting to start.
  const std::uint32_t decided = (t.begin() + 3)->failure_id;
  CHECK(t.add(election(501, {}), always, always) == Status::kCapacityExceeded);
  REQUIRE(t.add(election(501, {}), always, never) == Status::kOk);
  for (const FailoverElection& f : t) CHECK(f.failure_id != decided);
  CHECK(t.find_open(501) != nullptr);
  t.back().closed = true;
  CHECK(t.find_open(501) == nullptr);
}

TEST_CASE("an Inherit bid that comes before its Warning counts in the election the Warning opens") {
  FailoverTable t;
  const auto never = [](auto) { return false; };
  CHECK_FALSE(t.known(7));
  REQUIRE(t.keep_early({7, 3, 100}) == Status::kOk);  // the cheapest bid, ahead of the Warning
  REQUIRE(t.keep_early({8, 2, 50}) == Status::kOk);   // another failure's
  REQUIRE(t.add(election(7, {2, 3}), never, never) == Status::kOk);
  CHECK(t.known(7));
  FailoverElection& f = t.back();
  t.take_early(f);
  f.record({7, 2, 300});
  CHECK(f.bids_from.test(3));
  REQUIRE(f.pick(4, [](std::uint16_t) { return true; }));
  CHECK(f.best == 3);
  CHECK(f.best_cost == 100);
  // The other failure's bid waits for its own election; this one's is gone.
  t.take_early(f);
  CHECK(f.costs[3] == 100);
  REQUIRE(t.add(election(8, {2, 3}), never, never) == Status::kOk);
  FailoverElection& g = t.back();
  t.take_early(g);
  CHECK(g.bids_from.test(2));
  CHECK_FALSE(g.bids_from.test(3));
}

TEST_CASE("early bids wait in fixed storage: one more than kMaxAgents is refused") {
  FailoverTable t;
  for (std::uint16_t i = 0; i < kMaxAgents; ++i)
    REQUIRE(t.keep_early({1, static_cast<std::uint16_t>(i), 0}) == Status::kOk);
  CHECK(t.keep_early({1, 0, 0}) == Status::kCapacityExceeded);
  t.clear();
  CHECK(t.keep_early({1, 0, 0}) == Status::kOk);
}
