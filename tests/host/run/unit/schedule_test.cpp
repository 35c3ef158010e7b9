// Failure schedules without processes: the --fail / --repair flags, merging with the scenario's
// failures, validation against the run, the event ticks, and the seeded chaos schedule's
// determinism and bounds.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

#include "host/run/schedule.h"
#include "host/util/error.h"

using namespace couplet;
using namespace couplet::run;
using scenario::Failure;
using scenario::FailureKind;

namespace {

// Three groups of four agents (c1..c4, b1..b4, m1..m4): up to 3 agents down at once.
scenario::Scenario team(std::size_t per_group = 4) {
  scenario::Scenario s;
  s.name = "team";
  s.path = "team.json";
  const char* names[] = {"collectors", "belt_t", "belt_m"};
  const char* prefixes[] = {"c", "b", "m"};
  for (int g = 0; g < 3; ++g) {
    scenario::Group grp;
    grp.name = names[g];
    for (std::size_t i = 1; i <= per_group; ++i)
      grp.agents.push_back({std::string(prefixes[g]) + std::to_string(i), 0});
    s.groups.push_back(grp);
  }
  return s;
}

RunSpan span(std::uint32_t ticks, double tick = 0.5) {
  RunSpan r;
  r.ticks = ticks;
  r.tick = tick;
  return r;
}

ScheduleInput flags(std::vector<std::string> fails, std::vector<std::string> repairs = {}) {
  ScheduleInput in;
  for (const auto& f : fails) in.fails.push_back(parse_fail_flag(f));
  for (const auto& r : repairs) in.repairs.push_back(parse_repair_flag(r));
  return in;
}

std::string error_of(const scenario::Scenario& s, const ScheduleInput& in, const RunSpan& sp) {
  try {
    (void)merge_schedule(s, in, sp);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::uint32_t tick_of(double t, const RunSpan& sp) {
  return event_tick(t, sp.tick);
}

}  // namespace

TEST_CASE("--fail and --repair parse AGENT@SECONDS with an optional kind") {
  const FailFlag a = parse_fail_flag("c2@30");
  CHECK(a.agent == "c2");
  CHECK(a.at == 30.0);
  CHECK(a.kind == FailureKind::kBreak);
  const FailFlag b = parse_fail_flag("bt1@12.5:crash");
  CHECK(b.agent == "bt1");
  CHECK(b.at == 12.5);
  CHECK(b.kind == FailureKind::kCrash);
  CHECK(parse_fail_flag("c2@0:break").kind == FailureKind::kBreak);
  const RepairFlag r = parse_repair_flag("c2@60");
  CHECK(r.agent == "c2");
  CHECK(r.at == 60.0);

  for (const char* bad :
       {"c2", "@30", "c2@", "c2@x", "c2@-1", "c2@30s", "c2@ 30", "c2@inf", "c2@nan", "c2@1e999"})
    CHECK_THROWS_WITH_AS((void)parse_fail_flag(bad),
                         (std::string("--fail '") + bad +
                          "': expected AGENT@SECONDS[:break|crash], e.g. c2@120:crash")
                             .c_str(),
                         UserError);
  CHECK_THROWS_WITH_AS((void)parse_fail_flag("c2@30:explode"),
                       "--fail 'c2@30:explode': expected the kind break or crash after ':', got "
                       "'explode'",
                       UserError);
  CHECK_THROWS_WITH_AS((void)parse_repair_flag("c2@soon"),
                       "--repair 'c2@soon': expected AGENT@SECONDS, e.g. c2@300", UserError);
  CHECK_THROWS_AS((void)parse_repair_flag("c2"), UserError);
}

TEST_CASE("an event at T seconds happens before tick ceil(T / tick), at least tick 1") {
  CHECK(event_tick(30.0, 0.5) == 60);
  CHECK(event_tick(30.1, 0.5) == 61);
  CHECK(event_tick(0.0, 0.5) == 1);
  CHECK(event_tick(0.2, 0.5) == 1);
  CHECK(event_tick(0.3, 0.1) == 3);  // 0.3 / 0.1 = 2.9999999999999996
  CHECK(event_tick(0.7, 0.1) == 7);
  CHECK(event_tick(120.0, 0.25) == 480);
}

TEST_CASE("the scenario's failures, --fail and --repair merge into one sorted schedule") {
  auto s = team();
  s.failures.push_back({"b2", 50.0, FailureKind::kCrash, 80.0});
  s.failures.push_back({"m1", 10.0, FailureKind::kBreak, std::nullopt});
  const auto merged = merge_schedule(
      s, flags({"c2@30:break", "c2@100:crash"}, {"c2@60", "m1@20", "c2@150"}), span(400));
  REQUIRE(merged.size() == 4);
  CHECK(merged[0].agent == "m1");
  CHECK(merged[0].at == 10.0);
  CHECK(merged[0].repair_at == 20.0);  // a --repair completes a scenario failure too
  CHECK(merged[1].agent == "c2");
  CHECK(merged[1].at == 30.0);
  CHECK(merged[1].kind == FailureKind::kBreak);
  CHECK(merged[1].repair_at == 60.0);
  CHECK(merged[2].agent == "b2");
  CHECK(merged[2].repair_at == 80.0);
  CHECK(merged[3].agent == "c2");
  CHECK(merged[3].kind == FailureKind::kCrash);
  CHECK(merged[3].repair_at == 150.0);  // the latest failure before 150 s without a repair

  // Same time: by agent id, so the order does not depend on where a failure was given.
  const auto same = merge_schedule(team(), flags({"m3@5", "b1@5", "c4@5"}), span(100));
  CHECK(same[0].agent == "b1");
  CHECK(same[1].agent == "c4");
  CHECK(same[2].agent == "m3");

  const auto json = failures_json(merged);
  REQUIRE(json.size() == 4);
  CHECK(json[0].dump() == R"({"agent":"m1","at":10.0,"kind":"break","repair_at":20.0})");
  CHECK(json[3].dump() == R"({"agent":"c2","at":100.0,"kind":"crash","repair_at":150.0})");
  CHECK(failures_json({{"c1", 3.0, FailureKind::kCrash, std::nullopt}})[0].dump() ==
        R"({"agent":"c1","at":3.0,"kind":"crash"})");
}

TEST_CASE("bad schedules are refused with the flag or JSON path and what was expected") {
  const auto s = team();
  const auto sp = span(200);  // 100 s
  CHECK(error_of(s, flags({"zz@3"}), sp) == "--fail zz@3: unknown agent 'zz'");
  CHECK(error_of(s, flags({"c1@300"}), sp) ==
        "--fail c1@300: the failure at 300 s is after the end of the run (the run ends at 100 s, "
        "tick 200)");
  CHECK(error_of(s, flags({"c1@30"}, {"c1@130"}), sp) ==
        "--repair c1@130: the repair at 130 s is after the end of the run (the run ends at 100 s, "
        "tick 200)");
  CHECK(error_of(s, flags({"c1@30"}, {"c1@20"}), sp) ==
        "--repair c1@20: c1 has no failure before 20 s without a repair");
  CHECK(error_of(s, flags({}, {"c1@20"}), sp) ==
        "--repair c1@20: c1 has no failure before 20 s without a repair");
  CHECK(error_of(s, flags({"c1@30"}, {"c1@40", "c1@50"}), sp) ==
        "--repair c1@50: c1 has no failure before 50 s without a repair");
  CHECK(error_of(s, flags({"c1@30.1"}, {"c1@30.2"}), sp) ==
        "--repair c1@30.2: the repair at 30.2 s falls in the failure's tick 61; expected it at "
        "least one tick (0.5 s) later");
  CHECK(error_of(s, flags({"c1@30", "c1@40"}), sp) ==
        "--fail c1@40: the failure of c1 at 40 s overlaps its failure at 30 s (never repaired); "
        "expected each failure to start after the previous one's repair tick");
  CHECK(
      error_of(s, flags({"c1@30", "c1@40"}, {"c1@40"}), sp)
          .find("--fail c1@40: the failure of c1 at 40 s overlaps its failure at 30 s (repaired at "
                "40 s)") == 0);
  // One tick after the repair is fine, so is another agent at the same time.
  CHECK(merge_schedule(s, flags({"c1@30", "c1@40.5", "c2@30"}, {"c1@40"}), sp).size() == 3);
  CHECK(merge_schedule(s, flags({"c1@100"}), sp).size() == 1);  // the last tick

  auto bad = team();
  bad.failures.push_back({"c1", 10.0, FailureKind::kBreak, 500.0});
  CHECK(error_of(bad, {}, sp) ==
        "team.json: /failures/0/repair_at: the repair at 500 s is after the end of the run (the "
        "run ends at 100 s, tick 200)");
  bad.failures = {{"c1", 10.0, FailureKind::kBreak, 20.0},
                  {"nobody", 1.0, FailureKind::kBreak, {}}};
  CHECK(error_of(bad, {}, sp) == "team.json: /failures/1/agent: unknown agent 'nobody'");
  bad.failures = {{"c1", 10.0, FailureKind::kBreak, 20.0}};
  CHECK(error_of(bad, flags({"c1@15"}), sp) ==
        "--fail c1@15: the failure of c1 at 15 s overlaps its failure at 10 s (repaired at 20 s); "
        "expected each failure to start after the previous one's repair tick");
  CHECK_THROWS_WITH_AS(validate_schedule(bad, {{"c1", 150.0, FailureKind::kCrash, {}}}, sp),
                       "team.json: /failures/0/at: the failure at 150 s is after the end of the "
                       "run (the run ends at 100 s, tick 200)",
                       UserError);
}

TEST_CASE("uniform_below is exact on its own numbers and covers its range") {
  std::mt19937_64 a(42), b(42);
  std::vector<std::uint64_t> xs, ys;
  for (int i = 0; i < 1000; ++i) xs.push_back(uniform_below(a, 7));
  for (int i = 0; i < 1000; ++i) ys.push_back(uniform_below(b, 7));
  CHECK(xs == ys);
  std::map<std::uint64_t, int> seen;
  for (auto x : xs) ++seen[x];
  CHECK(seen.size() == 7);
  for (const auto& [v, n] : seen) {
    CHECK(v < 7);
    CHECK(n > 100);  // 1000 / 7 ≈ 143 each
  }
  // The engine itself is specified by the standard: its 10000th number is fixed.
  std::mt19937_64 e;
  e.discard(9999);
  CHECK(e() == 9981545732273789042ull);
  std::mt19937_64 one(1);
  CHECK(uniform_below(one, 1) == 0);
}

namespace {

// Checks every chaos bound on a merged schedule; returns the largest number down at once.
std::size_t check_bounds(const scenario::Scenario& s, const std::vector<Failure>& fs,
                         const RunSpan& sp) {
  std::map<std::string, std::size_t> group_of;
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (const auto& a : s.groups[g].agents) group_of[a.id] = g;
  std::size_t peak = 0;
  for (std::uint32_t k = 1; k <= sp.ticks; ++k) {
    std::set<std::string> down;
    std::set<std::size_t> groups;
    for (const Failure& f : fs) {
      const auto from = tick_of(f.at, sp);
      const auto to = f.repair_at ? tick_of(*f.repair_at, sp) : sp.ticks + 1;
      if (from <= k && k < to) {
        CHECK(down.insert(f.agent).second);              // never an agent twice at once
        CHECK(groups.insert(group_of[f.agent]).second);  // one per group
      }
    }
    CHECK(down.size() <= chaos_max_down(s));
    peak = std::max(peak, down.size());
  }
  return peak;
}

}  // namespace

TEST_CASE("chaos: the same seed gives the same schedule, whole ticks, repairs 20-120 s later") {
  const auto s = team();
  const auto sp = span(4800);  // 2400 s
  const auto a = chaos_schedule(s, 7, 30, sp);
  const auto b = chaos_schedule(s, 7, 30, sp);
  const auto c = chaos_schedule(s, 8, 30, sp);
  REQUIRE(a.size() == 30);
  CHECK(failures_json(a) == failures_json(b));
  CHECK(failures_json(a) != failures_json(c));
  std::size_t crashes = 0;
  std::set<std::string> agents;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Failure& f = a[i];
    INFO(failures_json({f}).dump());
    REQUIRE(f.repair_at.has_value());
    CHECK(f.at >= sp.tick);
    CHECK(f.at * 2 == static_cast<double>(static_cast<long>(f.at * 2)));  // on a tick
    const double down = *f.repair_at - f.at;
    CHECK(down >= kChaosMinDown);
    CHECK(down <= kChaosMaxDown);
    if (i > 0) CHECK(f.at >= a[i - 1].at);  // spread in order over the run
    crashes += f.kind == FailureKind::kCrash ? 1 : 0;
    agents.insert(f.agent);
  }
  CHECK(crashes > 0);
  CHECK(crashes < a.size());
  CHECK(agents.size() > 4);
  // Spread over the run, not bunched at its start.
  CHECK(a.front().at < 200.0);
  CHECK(a.back().at > 2000.0);
  CHECK(check_bounds(s, a, sp) >= 1);
}

TEST_CASE("chaos bounds hold for many seeds, also around a given schedule") {
  const auto s = team();
  const auto sp = span(2400);  // 1200 s
  std::size_t peak = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    ScheduleInput in = flags({"c1@100:crash", "b2@400"}, {"c1@200", "b2@700"});
    in.chaos = ChaosOptions{seed, 30};
    const auto merged = merge_schedule(s, in, sp);
    REQUIRE(merged.size() == 32);
    for (const Failure& f : merged) {
      CHECK(f.at <= sp.duration());
      REQUIRE(f.repair_at.has_value());
      CHECK(*f.repair_at <= sp.duration());
      CHECK(tick_of(*f.repair_at, sp) > tick_of(f.at, sp));
    }
    peak = std::max(peak, check_bounds(s, merged, sp));
  }
  CHECK(peak == chaos_max_down(s));  // the bound is reached, not just respected

  // A repair that would fall after the end happens at the end.
  std::size_t at_end = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    for (const Failure& f : chaos_schedule(s, seed, 5, span(400))) {  // 200 s
      CHECK(*f.repair_at <= 200.0);
      at_end += *f.repair_at == 200.0 ? 1 : 0;
    }
  CHECK(at_end > 0);
}

TEST_CASE("chaos refuses what the bounds cannot give") {
  const auto small = team(1);  // 3 agents: none may be down at once
  CHECK_THROWS_WITH_AS((void)chaos_schedule(small, 1, 3, span(1000)),
                       "--chaos 1: the scenario has 3 agents; at most agents/4 (rounded down) may "
                       "be down at once, so chaos needs at least 4 agents",
                       UserError);
  const auto s = team();
  CHECK_THROWS_WITH_AS((void)chaos_schedule(s, 1, 20, span(10)),
                       "--chaos 1: 20 failures do not fit in a run of 10 ticks (one per tick at "
                       "most)",
                       UserError);
  // 100 failures of at least 20 s, three at a time, cannot fit in 300 s.
  try {
    (void)chaos_schedule(s, 5, 100, span(600));
    FAIL("expected an error");
  } catch (const UserError& e) {
    const std::string m = e.what();
    CHECK(m.find("--chaos 5: only ") == 0);
    CHECK(m.find(" of 100 failures fit in the run under the bounds (3 agents down at once, one "
                 "per group); ask for fewer with --chaos-events or run longer") !=
          std::string::npos);
  }
  CHECK(default_chaos_events(span(2400)) == 20);
  CHECK(default_chaos_events(span(10)) == 1);
  CHECK(chaos_schedule(s, 1, 0, span(100)).empty());
}
