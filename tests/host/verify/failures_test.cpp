// Failure-aware verification (issue 6) on hand-written traces of the door team.
#include <doctest/doctest.h>

#include "tests/host/verify/trace_builder.h"

using namespace couplet;
using nlohmann::json;
using testing::posts;
using testing::TraceBuilder;
using verify::ViolationKind;

namespace {

TraceBuilder team() {
  return TraceBuilder(testing::door_team_json());
}

std::size_t count_kind(const verify::Report& r, ViolationKind kind) {
  return static_cast<std::size_t>(std::count_if(r.violations.begin(), r.violations.end(),
                                                [&](const auto& v) { return v.kind == kind; }));
}

const verify::AgentReport& agent(const verify::Report& r, const std::string& id) {
  for (const auto& a : r.agents)
    if (a.id == id) return a;
  FAIL("no agent " << id);
  return r.agents.front();
}

std::string dump(const verify::Report& r) {
  return verify::to_text(r);
}

}  // namespace

TEST_CASE("a correct inheritance verifies and counts the task's progress across runners") {
  auto b = team();
  testing::correct_inheritance(b);
  const auto r = b.verify();
  INFO(dump(r));
  CHECK(r.ok);
  CHECK(r.violations.empty());
  CHECK(r.bound == doctest::Approx(120.0));  // 2 · ultimate_time
  REQUIRE(r.failures.size() == 1);
  const auto& f = r.failures[0];
  CHECK(f.agent == "c1");
  CHECK(f.kind == "break");
  CHECK(f.t == doctest::Approx(20));
  CHECK(f.id == testing::kFailureC1);
  CHECK(f.cause == "break of c1 at 20 s");
  REQUIRE(f.warning_t);
  CHECK(*f.warning_t == doctest::Approx(20));
  CHECK(f.reporter == "c1");
  REQUIRE(f.inheritances.size() == 1);
  const auto& inh = f.inheritances[0];
  CHECK(inh.agent == "h1");
  CHECK(inh.cost == doctest::Approx(12.5));
  CHECK(inh.t == doctest::Approx(21));
  CHECK(inh.entered_t == doctest::Approx(24));
  CHECK(inh.return_t == doctest::Approx(51));
  CHECK(inh.back_t == doctest::Approx(52));
  CHECK(inh.visits == 1);
  CHECK(f.repair_t == doctest::Approx(50));
  CHECK(f.return_t == doctest::Approx(50));
  // c1's task: its boot state and b11 at 9 s before, h1's b11 at 35 s during, c1's at 62 s after.
  CHECK(f.before == 2);
  CHECK(f.during == 1);
  CHECK(f.after == 1);
  CHECK(f.violations == 0);
  const auto& task = r.tasks.at("c1");
  CHECK(task.visits == 4);
  CHECK(task.by.at("c1") == 3);
  CHECK(task.by.at("h1") == 1);
  CHECK(agent(r, "h1").model_switches == 2);
  CHECK(agent(r, "h1").inherited_visits == 1);
  CHECK(agent(r, "c1").accepting_visits == 3);
  CHECK(r.tasks.at("h1").by.count("c1") == 0);
}

TEST_CASE("the text report says what happened to each failure") {
  auto b = team();
  testing::correct_inheritance(b);
  const std::string text = verify::to_text(b.verify());
  INFO(text);
  CHECK(text.find("verification: OK (0 violations: 0 protocol, 0 attributed to failures") !=
        std::string::npos);
  CHECK(text.find("break of c1 at 20 s") != std::string::npos);
  CHECK(text.find("warning:   t=20 s, broadcast by c1") != std::string::npos);
  CHECK(text.find("inherited: by h1 (cost 12.5) at t=21 s; it entered c1's task at t=24 s") !=
        std::string::npos);
  CHECK(text.find("repaired:  t=50 s; c1 announced its return at t=50 s") != std::string::npos);
  CHECK(
      text.find("returned:  h1 handed the task back at t=51 s, in its own task again at t=52 s") !=
      std::string::npos);
  CHECK(text.find("deliveries of c1's task: 2 before, 1 during, 1 after the repair\n"
                  "    by h1 while it held the task: 1\n") != std::string::npos);
  CHECK(text.find("c1 (collectors): 4 = c1 3 + h1 1") != std::string::npos);
}

TEST_CASE("the JSON report carries failures and tasks and reads back") {
  auto b = team();
  testing::correct_inheritance(b);
  const auto j = verify::to_json(b.verify());
  CHECK(j["failures"][0]["inheritances"][0]["agent"] == "h1");
  CHECK(j["failures"][0]["deliveries"]["during"] == 1);
  CHECK(j["tasks"]["c1"]["by"]["h1"] == 1);
  CHECK(j["protocol_violations"] == 0);
  const auto back = verify::from_json(j);
  REQUIRE(back.failures.size() == 1);
  CHECK(back.failures[0].inheritances[0].entered_t == doctest::Approx(24));
  CHECK(back.failures[0].repair_t == doctest::Approx(50));
  CHECK(back.tasks.at("c1").visits == 4);
  CHECK(verify::to_json(back) == j);
}

TEST_CASE("a helper crash while the requester is in the door is attributed to the crash") {
  auto b = team();
  posts(b);
  b.add(2, "h3", "elected", {{"request", 1}, {"requester", "c1"}, {"prop", "o"}});
  b.walk(0, "c1", {"a11", "a12", "a02", "door", "b00"});  // in the door over [4, 5)
  b.add(4.5, "h3", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "sw_o"}});
  const auto r = b.verify();
  INFO(dump(r));
  REQUIRE(r.violations.size() == 1);
  const auto& v = r.violations[0];
  CHECK(v.kind == ViolationKind::kGuard);
  CHECK(v.agent == "c1");
  CHECK(v.t == doctest::Approx(4.5));
  CHECK(v.by_failure);
  CHECK(v.cause == "crash of h3 at 4.5 s");
  CHECK(r.ok);
  CHECK(r.protocol_violations == 0);
  CHECK(r.failure_violations == 1);
  REQUIRE(r.failures.size() == 1);
  CHECK(r.failures[0].violations == 1);
  CHECK(dump(r).find("verification: OK (1 violation: 0 protocol, 1 attributed to failures") !=
        std::string::npos);
}

TEST_CASE("the same guard failure with no failure is the protocol's") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11", "a12", "a02", "door", "b00"});
  b.arrive(4.5, "h3", "n3");  // walks off the switch while c1 is in the door
  const auto r = b.verify();
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].kind == ViolationKind::kGuard);
  CHECK(r.violations[0].t == doctest::Approx(4.5));
  CHECK(r.violations[0].cause == "protocol");
  CHECK_FALSE(r.violations[0].by_failure);
  CHECK_FALSE(r.ok);
  CHECK(r.protocol_violations == 1);
}

TEST_CASE("a requester that breaks in the door owns the violation of the helpers leaving") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11", "a12", "a02", "door"});  // in the door from 4 s
  b.add(4.5, "c1", "break", {{"kind", "break"}, {"failure", 9 << 8}});
  b.arrive(10, "h3", "n3");
  b.add(30, "c1", "repair", {{"kind", "break"}, {"failure", 9 << 8}});
  b.arrive(31, "c1", "b00");
  const auto r = b.verify();
  INFO(dump(r));
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].t == doctest::Approx(10));
  CHECK(r.violations[0].cause == "break of c1 at 4.5 s");
  CHECK(r.ok);
}

TEST_CASE(
    "global label: a crashed agent holds nothing until its restart, a broken one still does") {
  SUBCASE("broken helper on its switch") {
    auto b = team();
    posts(b);
    b.walk(0, "c1", {"a11", "a12", "a02", "door", "b00"});
    b.add(4.5, "h3", "break", {{"kind", "break"}, {"failure", 1}});
    const auto r = b.verify();
    INFO(dump(r));
    CHECK(r.violations.empty());
  }
  SUBCASE("crashed and restarted on its switch before the door") {
    auto b = team();
    posts(b);
    b.add(2, "h3", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "sw_o"}});
    b.boot(3, "h3", "sw_o", true);
    b.walk(0, "c1", {"a11", "a12", "a02", "door", "b00"});
    const auto r = b.verify();
    INFO(dump(r));
    CHECK(r.violations.empty());
    CHECK(agent(r, "h3").restarts == 1);
    REQUIRE(r.failures.size() == 1);
    CHECK(r.failures[0].repair_t == doctest::Approx(3));
  }
  SUBCASE("crashed during the stay, restarted before it ends: the gap is a violation") {
    auto b = team();
    posts(b);
    b.walk(0, "c1", {"a11", "a12", "a02", "door"});
    b.add(4.5, "h3", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "sw_o"}});
    b.boot(5, "h3", "sw_o", true);
    b.arrive(6, "c1", "b00");
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].t == doctest::Approx(4.5));
    CHECK(r.violations[0].by_failure);
  }
}

TEST_CASE("a bridge between regions that do not border is a violation") {
  auto b = team();
  posts(b);
  b.walk(0, "h1", {"n1"});
  b.bridge(2, "h1", "collectors", "c1", "a12");  // n1 and a12 do not border (n2 does)
  const auto r = b.verify();
  INFO(dump(r));
  REQUIRE(count_kind(r, ViolationKind::kBridge) == 1);
  CHECK(r.violations[0].agent == "h1");
  CHECK(r.violations[0].held == "not bordering");
  CHECK_FALSE(r.ok);
}

TEST_CASE(
    "a bridge must enter from the new model's initial state on the label of the region left") {
  auto b = team();
  posts(b);
  b.walk(0, "h1", {"n1", "n2"});
  SUBCASE("a well-formed bridge") {
    b.bridge(3, "h1", "collectors", "c1", "a12");
    CHECK(b.verify().violations.empty());
  }
  SUBCASE("q3 needs g on the region left; n2 has none") {
    b.add(3, "h1", "model", {{"model", "collectors"}, {"task", "c1"}, {"region", "a12"}, {"q", 3}});
    b.add(3, "h1", "arrive", {{"region", "a12"}, {"q", 3}});
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].kind == ViolationKind::kGuard);
    CHECK(r.violations[0].from.find("n2:q") == 0);
  }
  SUBCASE("a region outside the entered model's workspace") {
    b.bridge(3, "h1", "south_holders", "h2", "n3");
    const auto r = b.verify();
    REQUIRE(count_kind(r, ViolationKind::kBridge) == 1);
  }
}

TEST_CASE("a restart must boot where the agent last arrived") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11", "a12"});
  b.add(3, "c1", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "a12"}});
  SUBCASE("elsewhere: teleport") {
    b.boot(10, "c1", "a11", true);
    const auto r = b.verify();
    REQUIRE(count_kind(r, ViolationKind::kTeleport) == 1);
    CHECK(r.violations[0].agent == "c1");
    CHECK(r.violations[0].t == doctest::Approx(10));
    CHECK_FALSE(r.ok);
  }
  SUBCASE("in place, one automaton step from the initial state on the label there") {
    // Collectors q0 → q1 on a label without g and d (a12 has none).
    b.add(10, "c1", "boot", {{"region", "a12"}, {"q", 1}, {"restart", true}});
    CHECK(b.verify().violations.empty());
  }
  SUBCASE("in place, in a state the automaton cannot reach in one step there") {
    b.add(10, "c1", "boot", {{"region", "a12"}, {"q", 3}, {"restart", true}});
    const auto r = b.verify();
    REQUIRE(count_kind(r, ViolationKind::kStart) == 1);
    CHECK(r.violations[0].t == doctest::Approx(10));
  }
  SUBCASE("in place: a new segment in its own model") {
    b.boot(10, "c1", "a12", true);
    b.walk(10, "c1", {"a02"});
    const auto r = b.verify();
    INFO(dump(r));
    CHECK(r.violations.empty());
    CHECK(agent(r, "c1").restarts == 1);
    CHECK(r.failures[0].repair_t == doctest::Approx(10));
  }
}

TEST_CASE("a broken agent must not move until its repair") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11"});
  b.add(1.5, "c1", "break", {{"kind", "break"}, {"failure", 3 << 8}});
  SUBCASE("arrives elsewhere while broken") {
    b.arrive(2, "c1", "a12");
    const auto r = b.verify();
    REQUIRE(count_kind(r, ViolationKind::kMovedWhileBroken) == 1);
    CHECK(r.violations[0].t == doctest::Approx(2));
    CHECK_FALSE(r.ok);
  }
  SUBCASE("departs while broken") {
    b.add(2, "c1", "depart", {{"region", "a11"}, {"to", "a12"}});
    CHECK(count_kind(b.verify(), ViolationKind::kMovedWhileBroken) == 1);
  }
  SUBCASE("moves after the repair") {
    b.add(5, "c1", "repair", {{"kind", "break"}, {"failure", 3 << 8}});
    b.add(5, "c1", "depart", {{"region", "a11"}, {"to", "a12"}});
    b.arrive(6, "c1", "a12");
    const auto r = b.verify();
    INFO(dump(r));
    CHECK(r.violations.empty());
  }
}

TEST_CASE("waits_forever: a wait for replies longer than the bound") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11", "a12", "a02"});
  b.add(3, "c1", "wait", {{"region", "a02"}, {"reason", "replies"}});
  SUBCASE("open at the end after 197 s") {
    b.add(200, "h2", "stats");
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(count_kind(r, ViolationKind::kWaitsForever) == 1);
    CHECK(r.violations[0].agent == "c1");
    CHECK(r.violations[0].t == doctest::Approx(3));
    CHECK(r.violations[0].held.find("still waiting at the end") != std::string::npos);
    CHECK_FALSE(r.ok);
  }
  SUBCASE("97 s is within the default bound, not within --bound 50") {
    b.add(100, "h2", "stats");
    CHECK(count_kind(b.verify(), ViolationKind::kWaitsForever) == 0);
    verify::Options o;
    o.bound = 50.0;
    const auto r = b.verify(o);
    CHECK(count_kind(r, ViolationKind::kWaitsForever) == 1);
    CHECK(r.bound == doctest::Approx(50));
  }
  SUBCASE("a wait that ends within the bound") {
    b.add(60, "c1", "wait_end", {{"region", "a02"}});
    b.add(200, "h2", "stats");
    CHECK(count_kind(b.verify(), ViolationKind::kWaitsForever) == 0);
  }
  SUBCASE("long only because a serving helper crashed midway: the crash's") {
    b.add(3, "h3", "elected", {{"request", 1}, {"requester", "c1"}, {"prop", "o"}});
    b.add(100, "h3", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "sw_o"}});
    b.add(200, "h2", "stats");
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(count_kind(r, ViolationKind::kWaitsForever) == 1);
    CHECK(r.violations[0].by_failure);
    CHECK(r.violations[0].cause == "crash of h3 at 100 s");
    CHECK(r.ok);
  }
}

TEST_CASE("locked_forever: a helper locked for a failed requester beyond the bound") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11", "a12", "a02"});
  b.add(3, "h3", "elected", {{"request", 1}, {"requester", "c1"}, {"prop", "o"}});
  b.add(3, "h3", "mode", {{"mode", "locked"}, {"previous", "normal"}});
  SUBCASE("the requester crashes, the helper stays locked to the end") {
    b.add(5, "c1", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "a02"}});
    b.add(10, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"cost", 9.0}});
    b.add(200, "h2", "stats");
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(count_kind(r, ViolationKind::kLockedForever) == 1);
    CHECK(r.violations[0].agent == "h3");
    CHECK(r.violations[0].t == doctest::Approx(5));
    CHECK(r.violations[0].held.find("still locked at the end") != std::string::npos);
    CHECK_FALSE(r.ok);
    CHECK(r.protocol_violations == 1);  // the inherit keeps c1's task held
  }
  SUBCASE("the helper unlocks within the bound") {
    b.add(5, "c1", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "a02"}});
    b.add(10, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"cost", 9.0}});
    b.add(65, "h3", "unlock", {{"reason", "requester_failed"}});
    b.add(65, "h3", "mode", {{"mode", "normal"}, {"previous", "locked"}});
    b.add(200, "h2", "stats");
    const auto r = b.verify();
    INFO(dump(r));
    CHECK(r.violations.empty());
  }
  SUBCASE("locked as long as the requester lives is no violation") {
    b.add(200, "h2", "stats");
    CHECK(count_kind(b.verify(), ViolationKind::kLockedForever) == 0);
  }
}

TEST_CASE("task_unheld: a failed agent's task held by nobody beyond the bound") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11"});
  b.add(5, "c1", "break", {{"kind", "break"}, {"failure", 10 << 8}});
  SUBCASE("no inheritor and no repair") {
    b.add(200, "h2", "stats");
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(count_kind(r, ViolationKind::kTaskUnheld) == 1);
    CHECK(r.violations[0].agent == "c1");
    CHECK(r.violations[0].t == doctest::Approx(5));
    CHECK_FALSE(r.ok);
  }
  SUBCASE("repaired within the bound") {
    b.add(100, "c1", "repair", {{"kind", "break"}, {"failure", 10 << 8}});
    b.add(200, "h2", "stats");
    CHECK(count_kind(b.verify(), ViolationKind::kTaskUnheld) == 0);
  }
  SUBCASE("inherited within the bound") {
    b.add(50, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"failure", 10 << 8}});
    b.add(200, "h2", "stats");
    CHECK(count_kind(b.verify(), ViolationKind::kTaskUnheld) == 0);
  }
  SUBCASE("the inheritor crashes and nobody takes the task on") {
    b.add(50, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"failure", 10 << 8}});
    b.add(60, "h1", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "n0"}});
    b.add(200, "h2", "stats");
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(count_kind(r, ViolationKind::kTaskUnheld) == 1);
    CHECK(r.violations[0].t == doctest::Approx(60));
  }
}

TEST_CASE("a task nobody may inherit waits for its repair: a note, not a violation") {
  auto b = team();
  posts(b);
  b.add(5, "h2", "break", {{"kind", "break"}, {"failure", 10 << 8 | 3}});
  b.add(200, "h1", "stats");
  const auto r = b.verify();
  CHECK(count_kind(r, ViolationKind::kTaskUnheld) == 0);
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].find("h2's task held by nobody") != std::string::npos);
}

TEST_CASE("a scheduled failure missing from the trace is reported") {
  auto j = testing::door_team_json();
  j["failures"] = json::array({{{"agent", "c1"}, {"at", 4.2}, {"kind", "break"}}});
  TraceBuilder b(j);
  posts(b);
  b.walk(0, "c1", {"a11", "a12", "a02", "door", "b00", "b10"});
  SUBCASE("absent") {
    const auto r = b.verify();
    REQUIRE(count_kind(r, ViolationKind::kFailureMissing) == 1);
    CHECK(r.violations[0].t == doctest::Approx(4.5));  // the first tick at or after 4.2 s
  }
  SUBCASE("present at its tick") {
    b.add(4.5, "c1", "break", {{"kind", "break"}, {"failure", 1}});
    const auto r = b.verify();
    CHECK(count_kind(r, ViolationKind::kFailureMissing) == 0);
    // c1 then moved while broken (b00 at 5 s, b10 at 6 s): reported once.
    CHECK(count_kind(r, ViolationKind::kMovedWhileBroken) == 1);
  }
}

TEST_CASE(
    "an inheritor leaves from any automaton state of its region when it inherits or returns") {
  auto b = team();
  posts(b);
  b.walk(0, "h1", {"n1"});  // ⟨n1, q1⟩ of the north task
  // q1 → q2 needs pa, which n1 lacks; q2 → q2 needs nothing.
  SUBCASE("without an inherit the jump is a guard violation") {
    b.add(2, "h1", "arrive", {{"region", "n2"}, {"q", 2}});
    const auto r = b.verify();
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].kind == ViolationKind::kGuard);
  }
  SUBCASE("right after its inherit") {
    b.add(1.5, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"cost", 3.0}});
    b.add(2, "h1", "arrive", {{"region", "n2"}, {"q", 2}});
    b.add(3, "h1", "arrive", {{"region", "n3"}, {"q", 2}});
    CHECK(b.verify().violations.empty());
  }
  SUBCASE("right after its return, in the inherited model") {
    b.add(1.5, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"cost", 3.0}});
    b.walk(1.5, "h1", {"n2"});
    b.bridge(3, "h1", "collectors", "c1", "a12");  // ⟨a12, q1⟩: q1 → q3 needs g
    b.add(10, "h1", "return", {{"role", "inheritor"}, {"repaired", "c1"}});
    b.add(11, "h1", "arrive", {{"region", "a11"}, {"q", 3}});
    const auto r = b.verify();
    INFO(dump(r));
    CHECK(r.violations.empty());
    // Only the first step after it is free: q3 → q1 is no automaton edge.
    b.add(12, "h1", "arrive", {{"region", "a12"}, {"q", 1}});
    CHECK(count_kind(b.verify(), ViolationKind::kEdge) == 1);
  }
}

TEST_CASE("entering the door on the Reply of a helper that crashed just before is the crash's") {
  auto b = team();
  posts(b);
  b.walk(0, "c1", {"a11", "a12", "a02"});  // at a02 over [3, 4)
  b.add(3.5, "h3", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "sw_o"}});
  SUBCASE("h3 served c1") {
    b.add(1, "h3", "elected", {{"request", 1}, {"requester", "c1"}, {"prop", "o"}});
    b.walk(3, "c1", {"door", "b00"});
    const auto r = b.verify();
    INFO(dump(r));
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].t == doctest::Approx(4));
    CHECK(r.violations[0].cause == "crash of h3 at 3.5 s");
  }
  SUBCASE("h3 did not serve c1: c1 entered without its Reply") {
    b.walk(3, "c1", {"door", "b00"});
    const auto r = b.verify();
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].cause == "protocol");
  }
  SUBCASE("a crash longer than the bound ago is no excuse") {
    b.add(1, "h3", "elected", {{"request", 1}, {"requester", "c1"}, {"prop", "o"}});
    b.add(130, "c1", "arrive", {{"region", "door"}, {"q", 3}});
    b.add(131, "c1", "arrive", {{"region", "b00"}, {"q", 3}});
    const auto r = b.verify();
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].cause == "protocol");
  }
}

TEST_CASE("a helper whose break ended its lock is not locked_forever") {
  auto b = team();
  posts(b);
  b.add(3, "h3", "elected", {{"request", 1}, {"requester", "c1"}, {"prop", "o"}});
  b.add(3, "h3", "mode", {{"mode", "locked"}, {"previous", "normal"}});
  b.add(4, "h3", "break", {{"kind", "break"}, {"failure", 1}});
  b.add(4, "h3", "mode", {{"mode", "broken"}, {"previous", "locked"}});
  b.add(10, "h3", "repair", {{"kind", "break"}, {"failure", 1}});
  b.add(10, "h3", "mode", {{"mode", "normal"}, {"previous", "broken"}});
  b.add(20, "c1", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "a10"}});
  b.add(25, "h1", "inherit", {{"failed", "c1"}, {"task", "c1"}, {"cost", 9.0}});
  b.add(200, "h2", "stats");
  const auto r = b.verify();
  INFO(dump(r));
  CHECK(count_kind(r, ViolationKind::kLockedForever) == 0);
  CHECK(r.locked_at_end == 0);
}
