// The trace converter on hand-made wire::Trace sequences: the failure events of
// docs/failures.md, the per-agent model switch (`model` events; `boot` resets it), unlock
// reasons and the inheriting mode.
#include <doctest/doctest.h>

#include <limits>

#include "host/run/trace_json.h"

using namespace couplet;
using namespace couplet::run;
using E = wire::TraceEvent;

namespace {

// Regions a..f. Group 0 "collectors" knows a (0) and b (1); group 1 "belt" knows c (2), d (3)
// and b (1). Product states: collectors 0 = <a, q0>, 1 = <b, q1>; belt 0 = <c, q0>,
// 1 = <d, q2>, 2 = <b, q1>.
struct Fixture {
  scenario::Scenario scenario;
  image::ModelData collectors;
  image::ModelData belt;

  Fixture() {
    const char* ids[] = {"a", "b", "c", "d", "e", "f"};
    for (int i = 0; i < 6; ++i) {
      scenario::Region r;
      r.id = ids[i];
      scenario.workspace.index[r.id] = static_cast<scenario::RegionId>(i);
      scenario.workspace.regions.push_back(r);
    }
    collectors.group = "collectors";
    collectors.regions = {{"a", 0}, {"b", 1}};
    collectors.states = {{0, 0}, {1, 1}};
    belt.group = "belt";
    belt.group_index = 1;
    belt.regions = {{"c", 2}, {"d", 3}, {"b", 1}};
    belt.states = {{0, 0}, {1, 2}, {2, 1}};
  }

  TraceContext context() const {
    TraceContext c;
    c.scenario = &scenario;
    c.agents = {{"c1", "collectors", &collectors},
                {"c2", "collectors", &collectors},
                {"bt1", "belt", &belt}};
    c.groups = {{"collectors", &collectors}, {"belt", &belt}};
    c.tick_seconds = 0.5;
    return c;
  }
};

wire::Trace wire_trace(std::uint16_t agent, E event, std::uint32_t state = 0,
                       std::int32_t value = 0) {
  wire::Trace t;
  t.agent = agent;
  t.event = event;
  t.product_state = state;
  t.value = value;
  return t;
}

wire::Trace with(wire::Trace t, std::optional<std::uint16_t> other,
                 std::optional<std::uint32_t> request = std::nullopt, PropSet props = 0) {
  t.other = other;
  t.request_id = request;
  t.props = props;
  return t;
}

std::string convert(TraceConverter& c, std::uint32_t tick, const wire::Trace& t) {
  const auto j = c.convert(tick, t);
  REQUIRE(j.has_value());
  return j->dump();
}

constexpr std::uint32_t kFailure = (40u << 8) | 1u;  // c2 failed, warned at tick 40

}  // namespace

TEST_CASE("an inheritor's states are read in the inherited model from its model event on") {
  const Fixture f;
  TraceConverter c(f.context());
  CHECK(convert(c, 0, wire_trace(2, E::kBoot, 0)) ==
        R"({"tick":0,"t":0.0,"agent":"bt1","event":"boot","region":"c","state":0,"q":0,)"
        R"("mode":"normal","model":"belt","restart":false})");
  CHECK(convert(c, 40, with(wire_trace(2, E::kWarningReceived, 0, 1), 1, kFailure)) ==
        R"({"tick":40,"t":20.0,"agent":"bt1","event":"warning","region":"c","state":0,)"
        R"("failed":"c2","failure":10241,"kind":"crash","sent":false})");
  CHECK(convert(c, 40, with(wire_trace(2, E::kInheritBid, 0, 2500), 1, kFailure)) ==
        R"({"tick":40,"t":20.0,"agent":"bt1","event":"inherit_bid","region":"c","state":0,)"
        R"("failed":"c2","failure":10241,"cost":2.5})");
  CHECK(convert(c, 40,
                with(wire_trace(2, E::kInheritBid, 0, std::numeric_limits<std::int32_t>::max()), 1,
                     kFailure))
            .find(R"("cost":null)") != std::string::npos);
  CHECK(convert(c, 41, with(wire_trace(2, E::kInherit, 0, 3000), 1, kFailure, 0)) ==
        R"({"tick":41,"t":20.5,"agent":"bt1","event":"inherit","region":"c","state":0,)"
        R"("failed":"c2","task":"c2","failure":10241,"cost":3.0,"model":"collectors"})");
  CHECK(convert(c, 41, wire_trace(2, E::kMode, 0, 4)) ==
        R"({"tick":41,"t":20.5,"agent":"bt1","event":"mode","region":"c","state":0,)"
        R"("mode":"inheriting","previous":"normal"})");
  // Before the switch, state 1 is belt's <d, q2>.
  CHECK(convert(c, 42, wire_trace(2, E::kArrive, 1)).find(R"("region":"d","state":1,"q":2)") !=
        std::string::npos);
  // The bridge: from here, state 1 is collectors' <b, q1>.
  CHECK(convert(c, 45, with(wire_trace(2, E::kModel, 1), 1, std::nullopt, 0)) ==
        R"({"tick":45,"t":22.5,"agent":"bt1","event":"model","region":"b","state":1,"q":1,)"
        R"("model":"collectors","task":"c2"})");
  CHECK(convert(c, 45, wire_trace(2, E::kArrive, 1, 1)) ==
        R"({"tick":45,"t":22.5,"agent":"bt1","event":"arrive","region":"b","state":1,"q":1,)"
        R"("accepting":true})");
  CHECK(convert(c, 46, wire_trace(2, E::kArrive, 0)).find(R"("region":"a","state":0,"q":0)") !=
        std::string::npos);
  // A depart names its destination by the global region, right across a bridge as well.
  auto depart = with(wire_trace(2, E::kDepart, 0), 3, 2);
  depart.region = 0;
  CHECK(convert(c, 47, depart).find(R"("region":"a","to":"d","state":0,"next":2)") !=
        std::string::npos);
  // Only this agent switched: c1 still reads collectors, and belt's agents are unaffected.
  CHECK(convert(c, 47, wire_trace(0, E::kArrive, 1)).find(R"("region":"b")") != std::string::npos);

  // The return: the inheritor announces it and bridges back to its own model.
  CHECK(convert(c, 80, with(wire_trace(2, E::kReturn, 0, 1), 1, kFailure)) ==
        R"({"tick":80,"t":40.0,"agent":"bt1","event":"return","region":"a","state":0,)"
        R"("failure":10241,"role":"inheritor","repaired":"c2","model":"belt"})");
  CHECK(convert(c, 84, with(wire_trace(2, E::kModel, 2), 2, std::nullopt, 1)) ==
        R"({"tick":84,"t":42.0,"agent":"bt1","event":"model","region":"b","state":2,"q":1,)"
        R"("model":"belt","task":"bt1"})");
  CHECK(convert(c, 85, wire_trace(2, E::kArrive, 1)).find(R"("region":"d","state":1,"q":2)") !=
        std::string::npos);
}

TEST_CASE("a crash, the host's crash line and a restart boot reset the agent's model") {
  const Fixture f;
  TraceConverter c(f.context());
  (void)convert(c, 0, wire_trace(1, E::kBoot, 0));
  // c2 had switched to belt's model (say it was inheriting) when it crashed.
  (void)convert(c, 10, with(wire_trace(1, E::kModel, 1), 2, std::nullopt, 1));
  CHECK(convert(c, 11, wire_trace(1, E::kArrive, 1)).find(R"("region":"d")") != std::string::npos);
  CHECK(c.crash_event(20, 1, 3, 10000).dump() ==
        R"({"tick":20,"t":10.0,"agent":"c2","event":"crash","kind":"crash","failure":null,)"
        R"("region":"d"})");
  CHECK(convert(c, 60, wire_trace(1, E::kBoot, 1, 1)) ==
        R"({"tick":60,"t":30.0,"agent":"c2","event":"boot","region":"b","state":1,"q":1,)"
        R"("mode":"normal","model":"collectors","restart":true})");
  CHECK(convert(c, 60, with(wire_trace(1, E::kRepair, 1, 1), std::nullopt, 0)) ==
        R"({"tick":60,"t":30.0,"agent":"c2","event":"repair","region":"b","state":1,)"
        R"("kind":"crash","failure":null})");
  CHECK(convert(c, 60, with(wire_trace(1, E::kReturn, 1, 0), 1, 0)) ==
        R"({"tick":60,"t":30.0,"agent":"c2","event":"return","region":"b","state":1,)"
        R"("failure":null,"role":"repaired","repaired":"c2","model":"collectors"})");
  // Its state 0 is collectors' <a, q0> again.
  CHECK(convert(c, 61, wire_trace(1, E::kArrive, 0)).find(R"("region":"a","state":0,"q":0)") !=
        std::string::npos);
}

TEST_CASE("break, repair, warnings sent, unlock reasons and modes") {
  const Fixture f;
  TraceConverter c(f.context());
  (void)convert(c, 0, wire_trace(0, E::kBoot, 1));
  const std::uint32_t id = (12u << 8) | 0u;
  CHECK(convert(c, 12, with(wire_trace(0, E::kBreak, 1), std::nullopt, id)) ==
        R"({"tick":12,"t":6.0,"agent":"c1","event":"break","region":"b","state":1,)"
        R"("kind":"break","failure":3072})");
  CHECK(convert(c, 12, wire_trace(0, E::kMode, 1, 3))
            .find(R"("mode":"broken","previous":"normal")") != std::string::npos);
  CHECK(convert(c, 12, with(wire_trace(0, E::kWarningSent, 1, 0), 0, id)) ==
        R"({"tick":12,"t":6.0,"agent":"c1","event":"warning","region":"b","state":1,)"
        R"("failed":"c1","failure":3072,"kind":"break","sent":true})");
  CHECK(convert(c, 30, with(wire_trace(0, E::kRepair, 1, 0), std::nullopt, id)) ==
        R"({"tick":30,"t":15.0,"agent":"c1","event":"repair","region":"b","state":1,)"
        R"("kind":"break","failure":3072})");
  CHECK(convert(c, 30, wire_trace(0, E::kMode, 1, 0))
            .find(R"("mode":"normal","previous":"broken")") != std::string::npos);

  CHECK(convert(c, 31, with(wire_trace(2, E::kUnlock, 0, 1), 1)) ==
        R"({"tick":31,"t":15.5,"agent":"bt1","event":"unlock","region":"c","state":0,)"
        R"("reason":"requester_failed","requester":"c2"})");
  CHECK(convert(c, 32, wire_trace(2, E::kUnlock, 0, 0)) ==
        R"({"tick":32,"t":16.0,"agent":"bt1","event":"unlock","region":"c","state":0,)"
        R"("reason":"confirmed"})");
  CHECK(convert(c, 33, wire_trace(2, E::kUnlockTimeout, 0)).find(R"("reason":"timeout")") !=
        std::string::npos);
  // The host's crash line makes `crashed` the previous mode of whatever comes next.
  (void)c.crash_event(40, 2, 2, 20000);
  CHECK(convert(c, 40, wire_trace(2, E::kMode, 0, 0)).find(R"("previous":"crashed")") !=
        std::string::npos);
  (void)convert(c, 50, wire_trace(2, E::kBoot, 0, 1));
  CHECK(convert(c, 51, wire_trace(2, E::kMode, 0, 4)).find(R"("previous":"normal")") !=
        std::string::npos);
}

TEST_CASE("an agent core's fault becomes a fault line naming its site and status") {
  const Fixture f;
  TraceConverter c(f.context());
  (void)convert(c, 0, wire_trace(1, E::kBoot, 1));
  const auto fault = [](std::uint16_t site, Status status) {
    return with(wire_trace(1, E::kFault, 1, static_cast<std::int32_t>(status)), site);
  };
  CHECK(convert(c, 812, fault(2, Status::kCapacityExceeded)) ==
        R"({"tick":812,"t":406.0,"agent":"c2","event":"fault","region":"b","state":1,)"
        R"("site":"traces","status":"capacity exceeded"})");
  CHECK(convert(c, 813, fault(6, Status::kNotFound))
            .find(R"("site":"resume","status":"not found")") != std::string::npos);
  // A code outside the enums has no spelling: no line rather than a wrong one.
  CHECK_FALSE(c.convert(814, fault(200, Status::kNotFound)).has_value());
  CHECK_FALSE(c.convert(814, with(wire_trace(1, E::kFault, 1, 99), 2)).has_value());
  CHECK_FALSE(c.convert(814, wire_trace(1, E::kFault, 1, 3)).has_value());
}

TEST_CASE("a refused peer message becomes a forged line; its count joins the stats' drops") {
  const Fixture f;
  TraceConverter c(f.context());
  (void)convert(c, 0, wire_trace(2, E::kBoot, 0));
  // bt1 refused a Reply from c1 that named c2 as the helper (reason 0: sender).
  const auto forged = [](std::int32_t type, PropSet reason) {
    return with(wire_trace(2, E::kForged, 0, type), 1, 0, reason);
  };
  CHECK(convert(c, 30, forged(static_cast<std::int32_t>(wire::MessageType::kReply), 0)) ==
        R"({"tick":30,"t":15.0,"agent":"bt1","event":"forged","region":"c","state":0,)"
        R"("from":"c1","claimed":"c2","message":"reply","reason":"sender"})");
  CHECK(convert(c, 31, forged(static_cast<std::int32_t>(wire::MessageType::kBid), 1))
            .find(R"("message":"bid","reason":"cost")") != std::string::npos);
  // A type or a reason outside the codes: no line rather than a wrong one.
  CHECK_FALSE(c.convert(32, forged(200, 0)).has_value());
  CHECK_FALSE(
      c.convert(32, forged(static_cast<std::int32_t>(wire::MessageType::kBid), 5)).has_value());
  wire::Trace count = with(wire_trace(2, E::kStats, 0, 7), std::nullopt,
                           static_cast<std::uint32_t>(wire::StatsKind::kForged));
  CHECK_FALSE(c.convert(2400, count).has_value());
  CHECK(c.stats_event(2).dump().find(R"("dropped":{"forged":7})") != std::string::npos);
}
