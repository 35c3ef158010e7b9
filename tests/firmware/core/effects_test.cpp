// Errors that travel: the effects sink keeps the first failing Status with its site and records
// it as a fault trace event that always reaches the host, even from a full trace buffer.
#include "firmware/core/effects.h"

#include <doctest/doctest.h>

#include <array>

using namespace couplet;
using namespace couplet::firmware;

namespace {

struct Bound {
  std::array<std::uint32_t, 3> state_region{0, 0, 1};
  std::array<RegionId, 2> region_global{4, 9};
  ModelView model;
  Motion motion;
  Liveness liveness;
  Effects fx;
  Bound() {
    model.state_region = state_region;
    model.region_global = region_global;
    REQUIRE(motion.stand_at(2) == Status::kOk);
    motion.reset();
    liveness.reset(0.5);
    fx.bind(3, motion, model, liveness);
    fx.begin_step(12.5);
  }
};

}  // namespace

TEST_CASE("the first error is kept with its site and traced once") {
  Bound b;
  CHECK_FALSE(b.fx.fault());
  b.fx.fail(Status::kOk, FaultSite::kServed);
  CHECK_FALSE(b.fx.fault());
  b.fx.fail(Status::kCapacityExceeded, FaultSite::kServed);
  b.fx.fail(Status::kNotFound, FaultSite::kBridge);
  REQUIRE(b.fx.fault());
  CHECK(b.fx.fault()->status == Status::kCapacityExceeded);
  CHECK(b.fx.fault()->site == FaultSite::kServed);
  CHECK(b.fx.fault()->time_ms == 12500);
  CHECK(b.fx.errors() == 2);
  REQUIRE(b.fx.traces().size() == 1);
  const wire::Trace& t = b.fx.traces()[0];
  CHECK(t.event == wire::TraceEvent::kFault);
  CHECK(t.agent == 3);
  CHECK(t.region == 9);
  CHECK(t.product_state == 2);
  CHECK(t.other == static_cast<std::uint16_t>(FaultSite::kServed));
  CHECK(t.value == static_cast<std::int32_t>(Status::kCapacityExceeded));
  CHECK(wire::validate(wire::Message(t)) == Status::kOk);
  // It stays the fault of later steps, which do not trace it again.
  b.fx.begin_step(13.0);
  b.fx.fail(Status::kInternal, FaultSite::kOutbox);
  CHECK(b.fx.traces().empty());
  CHECK(b.fx.fault()->status == Status::kCapacityExceeded);
}

TEST_CASE("a full trace buffer gives its last slot to the fault") {
  Bound b;
  for (std::size_t i = 0; i < kMaxTraces; ++i) b.fx.trace_wait_end();
  CHECK_FALSE(b.fx.fault());
  b.fx.trace_accept();  // one too many
  REQUIRE(b.fx.fault());
  CHECK(b.fx.fault()->site == FaultSite::kTraces);
  REQUIRE(b.fx.traces().size() == kMaxTraces);
  CHECK(b.fx.traces().back().event == wire::TraceEvent::kFault);
  CHECK(b.fx.traces()[kMaxTraces - 2].event == wire::TraceEvent::kWaitEnd);
}

TEST_CASE("a full outbox is a fault of the outbox; a crashed peer gets nothing") {
  Bound b;
  b.liveness.peer(1).crashed = true;
  b.fx.send(1, wire::Heartbeat{});
  CHECK(b.fx.outbox().empty());
  for (std::size_t i = 0; i <= kMaxOutbox; ++i) b.fx.send(2, wire::Heartbeat{});
  CHECK(b.fx.outbox().size() == kMaxOutbox);
  REQUIRE(b.fx.fault());
  CHECK(b.fx.fault()->site == FaultSite::kOutbox);
}

TEST_CASE("a Reply is counted and traced once; its repeat is counted only") {
  Bound b;
  b.fx.send_reply(5, 17, 2, Effects::Repeat::kNo);
  b.fx.send_reply(5, 17, 2, Effects::Repeat::kYes);
  CHECK(b.fx.outbox().size() == 2);
  CHECK(b.fx.stats().sent_reply == 2);
  REQUIRE(b.fx.traces().size() == 1);
  CHECK(b.fx.traces()[0].event == wire::TraceEvent::kReplySent);
  CHECK(b.fx.traces()[0].other == 5);
  CHECK(b.fx.traces()[0].request_id == 17u);
  CHECK(b.fx.traces()[0].props == 4u);
}

TEST_CASE("what a full outbox or a full step's traces refuse is counted as lost") {
  Bound b;
  for (std::size_t i = 0; i < kMaxOutbox + 3; ++i) b.fx.send(2, wire::Heartbeat{});
  CHECK(b.fx.lost_messages() == 3);
  for (std::size_t i = 0; i < kMaxTraces + 2; ++i) b.fx.trace_wait_end();
  // The outbox's fault holds one slot: three of them do not fit.
  CHECK(b.fx.lost_traces() == 3);
  b.fx.begin_step(13.0);  // the counts are since boot, not per step
  b.fx.trace_accept();
  CHECK(b.fx.lost_traces() == 3);
  CHECK(b.fx.lost_messages() == 3);
}
