// What a helper offers the next request (Sec. V-B): it keeps serving the proposition it serves
// while its turn lasts, and after T_u of continuous service lets another candidate take the
// next request.
#include "firmware/core/helping.h"

#include <doctest/doctest.h>

using namespace couplet;
using namespace couplet::firmware;

namespace {
constexpr double kUltimate = 4.0;  // T_u
constexpr std::uint8_t kHelpProp = 1;
}  // namespace

TEST_CASE("a helper's turn ends after T_u") {
  Helping h;
  REQUIRE(h.add(5, 1, kHelpProp) == Status::kOk);
  h.begin_run(kHelpProp, 10.0);
  // Another requester of the same proposition, within the turn: served from here.
  CHECK(h.offer(6, 3, kHelpProp, 13.9, kUltimate, false) == Offer::kServing);
  // At T_u the turn is over: another candidate takes the next request.
  CHECK(h.offer(6, 3, kHelpProp, 14.0, kUltimate, false) == Offer::kRefuse);
  // The requests it serves stay its own, however long.
  CHECK(h.offer(5, 1, kHelpProp, 30.0, kUltimate, false) == Offer::kServing);
  // Another proposition is never served from here.
  CHECK(h.offer(6, 3, kHelpProp + 1, 11.0, kUltimate, false) == Offer::kRefuse);
}

TEST_CASE("a helper just unlocked where it provided serves again only within its turn") {
  Helping h;
  REQUIRE(h.add(5, 1, kHelpProp) == Status::kOk);
  h.begin_run(kHelpProp, 10.0);
  CHECK(h.confirm(5, 1));
  CHECK(h.empty());
  CHECK(h.offer(6, 3, kHelpProp, 12.0, kUltimate, true) == Offer::kServing);
  CHECK(h.offer(6, 3, kHelpProp, 12.0, kUltimate, false) == Offer::kPrice);  // walked on
  CHECK(h.offer(6, 3, kHelpProp, 14.0, kUltimate, true) == Offer::kPrice);   // turn over
  CHECK(h.offer(6, 3, kHelpProp + 1, 12.0, kUltimate, true) == Offer::kPrice);
}

TEST_CASE("a confirm releases only its own request; a failed requester releases all of its") {
  Helping h;
  REQUIRE(h.add(5, 1, kHelpProp) == Status::kOk);
  REQUIRE(h.add(6, 2, kHelpProp) == Status::kOk);
  REQUIRE(h.add(5, 4, kHelpProp) == Status::kOk);
  CHECK_FALSE(h.confirm(6, 9));
  CHECK(h.confirm(6, 2));
  CHECK(h.size() == 2);
  CHECK_FALSE(h.serves(6));
  CHECK(h.drop_requester(5));
  CHECK(h.empty());
  CHECK_FALSE(h.drop_requester(5));
}

TEST_CASE("replies go once to every served request") {
  Helping h;
  REQUIRE(h.add(5, 1, kHelpProp) == Status::kOk);
  REQUIRE(h.add(6, 2, kHelpProp) == Status::kOk);
  int replies = 0;
  h.reply_all([&](const Served&) { ++replies; });
  h.reply_all([&](const Served&) { ++replies; });
  CHECK(replies == 2);
}

TEST_CASE("a helper serves at most kMaxServed requests") {
  Helping h;
  for (std::uint32_t i = 0; i < kMaxServed; ++i) REQUIRE(h.add(1, i, kHelpProp) == Status::kOk);
  CHECK(h.full());
  CHECK(h.add(2, 0, kHelpProp) == Status::kCapacityExceeded);
}
