// The verdict on the trace as a whole: a `run` line without an `end` line is a partial run, an
// end whose boot failed or that ran no tick is not verified, an empty trace is never OK, and
// `loss` and `dropped` lines make the run degraded, reported beside the violations.
#include <doctest/doctest.h>

#include "host/verify/verifier.h"
#include "tests/host/report/complete.h"
#include "tests/host/verify/trace_builder.h"

using namespace couplet;
using nlohmann::json;

namespace {

json run_line() {
  return {{"tick", 0},           {"t", 0.0},           {"agent", ""},
          {"event", "run"},      {"scenario", "door"}, {"digest", nullptr},
          {"clock", "lockstep"}, {"ticks", 120},       {"agents", 4}};
}

json end_line(long long ticks, bool booted) {
  return {{"tick", ticks},  {"t", static_cast<double>(ticks) * 0.5},
          {"agent", ""},    {"event", "end"},
          {"ticks", ticks}, {"booted", booted},
          {"ok", booted},   {"lost", json::object()}};
}

// The correct inheritance of trace_builder.h, complete, between the given lines.
std::vector<json> framed(testing::TraceBuilder& b, bool header, std::optional<json> end) {
  testing::correct_inheritance(b);
  std::vector<json> out;
  if (header) out.push_back(run_line());
  for (auto& e : testing::complete_json(b.scenario(), b.events())) out.push_back(e);
  if (end) out.push_back(*end);
  return out;
}

verify::Report check(testing::TraceBuilder& b, const std::vector<json>& events) {
  return verify::verify_trace(b.scenario(), b.nbas(), events);
}

}  // namespace

TEST_CASE("a whole run with its run and end lines verifies") {
  testing::TraceBuilder b(testing::door_team_json());
  const auto r = check(b, framed(b, true, end_line(120, true)));
  CHECK(r.ok);
  CHECK(r.verdict == "ok");
  CHECK(r.why.empty());
  CHECK_FALSE(r.degraded);
}

TEST_CASE("a run line without an end line is a partial run, not OK") {
  testing::TraceBuilder b(testing::door_team_json());
  const auto r = check(b, framed(b, true, std::nullopt));
  CHECK_FALSE(r.ok);
  CHECK(r.verdict == "partial");
  CHECK(r.protocol_violations == 0);
  CHECK(verify::to_text(r).find("verification: PARTIAL (the trace ends at t=") == 0);
  CHECK(verify::from_json(verify::to_json(r)).verdict == "partial");
}

TEST_CASE("a run that ran no tick or whose boot failed is not verified") {
  testing::TraceBuilder b(testing::door_team_json());
  auto r = check(b, {run_line(), end_line(0, false)});
  CHECK_FALSE(r.ok);
  CHECK(r.verdict == "not_verified");
  CHECK(r.why == "not every agent booted");
  r = check(b, {run_line(), end_line(0, true)});
  CHECK(r.verdict == "not_verified");
  CHECK(r.why == "the run ran no tick");
  // An empty trace (no lines at all) is not an OK run of 0 s.
  r = check(b, std::vector<json>{});
  CHECK_FALSE(r.ok);
  CHECK(r.why == "no agent booted in the trace");
  CHECK(verify::to_text(r).find("verification: NOT VERIFIED (no agent booted") == 0);
}

TEST_CASE("loss and dropped lines make a run degraded and are listed beside the violations") {
  testing::TraceBuilder b(testing::door_team_json());
  auto events = framed(b, true, end_line(120, true));
  const json loss = {{"tick", 10},      {"t", 5.0},         {"agent", "h1"},
                     {"event", "loss"}, {"what", "outbox"}, {"count", 3}};
  const json dropped = {{"tick", 12},         {"t", 6.0},     {"agent", "h1"},
                        {"event", "dropped"}, {"peer", "c1"}, {"reason", "tx_overflow"},
                        {"count", 2}};
  events.insert(events.end() - 1, loss);
  events.insert(events.end() - 1, loss);
  events.insert(events.end() - 1, dropped);
  const auto r = check(b, events);
  CHECK(r.verdict == "ok");
  CHECK(r.degraded);
  REQUIRE(r.losses.size() == 2);
  CHECK(r.losses[0].agent == "h1");
  CHECK(r.losses[0].what == "dropped tx_overflow");
  CHECK(r.losses[0].count == 2);
  CHECK(r.losses[1].what == "outbox");
  CHECK(r.losses[1].count == 6);
  const std::string text = verify::to_text(r);
  CHECK(text.find("losses (the run is degraded): h1 dropped tx_overflow 2, h1 outbox 6") !=
        std::string::npos);
  const auto back = verify::from_json(verify::to_json(r));
  CHECK(back.degraded);
  CHECK(back.losses.size() == 2);
}
