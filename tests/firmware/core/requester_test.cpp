// The own request (Algorithm 2, docs/design.md §3.9): which Replies count, whom a Confirm names,
// and what a re-send asks for.
#include "firmware/core/requester.h"

#include <doctest/doctest.h>

#include <array>

using namespace couplet;
using namespace couplet::firmware;

namespace {

constexpr std::uint16_t kSelf = 0;
constexpr PropSet kChi = 0b0110;  // propositions 1 and 2

wire::Reply reply(std::uint16_t helper, std::uint32_t id, std::uint8_t prop) {
  return {helper, kSelf, id, prop};
}

// A model of three states at two regions, enough to address a Request.
struct TinyModel {
  std::array<std::uint32_t, 3> state_region{0, 0, 1};
  std::array<std::uint8_t, 3> state_q{0, 1, 2};
  std::array<RegionId, 2> region_global{4, 9};
  ModelView view() const {
    ModelView m;
    m.state_region = state_region;
    m.state_q = state_q;
    m.region_global = region_global;
    return m;
  }
};

}  // namespace

TEST_CASE("the first helper per proposition counts; a second one is released") {
  Requester r;
  r.open(3, kChi, 10.0, false, 0.0);
  const std::uint32_t id = r.outstanding().id;
  CHECK(r.on_reply(reply(4, id, 1)) == ReplyVerdict::kAccepted);
  CHECK(r.on_reply(reply(4, id, 1)) == ReplyVerdict::kDuplicate);
  CHECK(r.on_reply(reply(5, id, 1)) == ReplyVerdict::kRelease);
  CHECK(r.on_reply(reply(5, id, 3)) == ReplyVerdict::kIgnored);      // not asked for
  CHECK(r.on_reply(reply(6, id + 1, 1)) == ReplyVerdict::kRelease);  // not the current request
  CHECK_FALSE(r.covered_index());
  CHECK(r.on_reply(reply(6, id, 2)) == ReplyVerdict::kAccepted);
  CHECK(r.covered_index() == 3u);
}

TEST_CASE("a late helper inside the coupled region is confirmed with the crossing") {
  Requester r;
  r.open(3, kChi, 10.0, false, 0.0);
  const std::uint32_t id = r.outstanding().id;
  CHECK(r.on_reply(reply(4, id, 1)) == ReplyVerdict::kAccepted);
  CHECK(r.on_reply(reply(4, id, 2)) == ReplyVerdict::kAccepted);
  CHECK_FALSE(r.arrive(2));
  CHECK_FALSE(r.arrive(3));  // entered the coupled region
  CHECK(r.inside());
  CHECK(r.on_reply(reply(7, id, 1)) == ReplyVerdict::kLater);
  CHECK(r.arrive(4));  // left it
  Status st = Status::kOk;
  const wire::Confirm c = r.crossing_confirm(kSelf, 8, st);
  CHECK(st == Status::kOk);
  CHECK(c.request_id == id);
  CHECK(c.propositions == kChi);
  REQUIRE(c.helpers.size() == 2);  // helper 4 once for both propositions, and the late 7
  CHECK(c.helpers[0] == 4);
  CHECK(c.helpers[1] == 7);
}

TEST_CASE("a re-send asks only for what is missing, with T_e counted down") {
  const TinyModel tiny;
  const ModelView m = tiny.view();
  Requester r;
  r.open(3, kChi, 10.0, false, 100.0);
  const std::uint32_t id = r.outstanding().id;
  const wire::Request first = r.message(false, 100.0, kSelf, m, 2);
  CHECK(first.chi == kChi);
  CHECK(first.t_e_ms == 10000);
  CHECK(first.region == 9);
  CHECK(first.buchi_state == 2);
  CHECK(first.resend_count == 0);
  CHECK(r.on_reply(reply(4, id, 1)) == ReplyVerdict::kAccepted);
  CHECK_FALSE(r.resend_due(103.9, 4.0));
  CHECK(r.resend_due(104.0, 4.0));
  const wire::Request again = r.message(true, 104.0, kSelf, m, 2);
  CHECK(again.request_id == id);
  CHECK(again.chi == 0b0100);
  CHECK(again.t_e_ms == 6000);
  CHECK(again.resend_count == 1);
  CHECK_FALSE(r.resend_due(107.0, 4.0));  // the re-send starts the bound again
}

TEST_CASE("a failed helper's proposition is open again until the agent is inside") {
  Requester r;
  r.open(3, kChi, 10.0, false, 0.0);
  const std::uint32_t id = r.outstanding().id;
  CHECK(r.on_reply(reply(4, id, 1)) == ReplyVerdict::kAccepted);
  CHECK(r.forget_helper(4));
  CHECK(r.missing() == kChi);
  CHECK(r.on_reply(reply(5, id, 1)) == ReplyVerdict::kAccepted);
  CHECK_FALSE(r.arrive(3));
  CHECK_FALSE(r.forget_helper(5));  // inside: nothing to undo
  CHECK(r.missing() == 0b0100);
}

TEST_CASE("request ids keep counting; a restart starts a fresh range") {
  Requester r;
  r.open(0, kChi, 0.0, false, 0.0);
  const std::uint32_t a = r.outstanding().id;
  r.reset();
  r.open(0, kChi, 0.0, false, 0.0);
  CHECK(r.outstanding().id == a + 1);
  r.restart_ids(1601);
  r.open(0, kChi, 0.0, false, 0.0);
  CHECK(r.outstanding().id == 1601);
}
