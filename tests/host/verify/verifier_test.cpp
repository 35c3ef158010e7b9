#include <doctest/doctest.h>

#include "host/trace/parse.h"
#include "host/verify/verifier.h"
#include "tests/host/report/complete.h"

using namespace couplet;
using nlohmann::json;
using verify::ViolationKind;

namespace {

// Regions: 0 p, 1 d (door), 2 n, 3 o (switch), 4 o2 (switch), 5 x, 6 y (helpers' parking spots).
scenario::Scenario door_scenario() {
  scenario::Scenario s;
  s.name = "door";
  const char* ids[] = {"p", "d", "n", "o", "o2", "x", "y"};
  for (int i = 0; i < 7; ++i) {
    scenario::Region r;
    r.id = ids[i];
    r.pos = {static_cast<double>(i), 0.0};
    s.workspace.index[r.id] = static_cast<scenario::RegionId>(i);
    s.workspace.regions.push_back(r);
  }
  s.workspace.regions[1].labels = {"d"};
  s.workspace.regions[3].labels = {"o"};
  s.workspace.regions[4].labels = {"o2"};
  s.workspace.edges = {
      {0, 1, 1.0, false}, {1, 2, 1.0, false}, {3, 5, 1.0, false}, {4, 6, 1.0, false}};
  scenario::Group c{"collectors", {0, 1, 2}, "[](!d U (o && o2))", 1.0, 3, {}, {{"c1", 0}},
                    "",           "",        std::nullopt};
  scenario::Group h1{"belt_t", {3, 5}, "[]<> o", 1.0, 1, {}, {{"b1", 5}}, "", "", std::nullopt};
  scenario::Group h2{"belt_m", {4, 6}, "[]<> o2", 1.0, 1, {}, {{"m1", 6}}, "", "", std::nullopt};
  s.groups = {c, h1, h2};
  return s;
}

// q0 accepting; q0 -(!d)-> q0, q0 -(o & o2)-> q0. Props: d=0, o=1, o2=2.
automata::Buchi door_nba() {
  automata::Buchi b;
  b.props = {"d", "o", "o2"};
  b.initial = 0;
  b.accepting = {true};
  b.edges = {{{0, {Cube{0, 1}, Cube{0b110, 0}}}}};
  return b;
}

automata::Buchi always_true(const std::string& p) {
  automata::Buchi b;
  b.props = {p};
  b.accepting = {true};
  b.edges = {{{0, {Cube{}}}}};
  return b;
}

json ev(double t, const std::string& agent, const std::string& event, const std::string& region,
        int q = 0) {
  return {{"t", t}, {"agent", agent}, {"event", event}, {"region", region}, {"q", q}};
}

// The lines completed with neutral values for what a test does not name, read as typed events.
verify::Report verify_lines(const scenario::Scenario& s, const std::vector<automata::Buchi>& nbas,
                            const std::vector<json>& lines) {
  return verify::verify_trace(s, nbas, testing::complete(s, lines));
}

std::vector<json> crossing(double helper_o2_leaves) {
  return {ev(0, "c1", "boot", "p"),
          ev(0, "b1", "boot", "x"),
          ev(0, "m1", "boot", "y"),
          ev(1, "b1", "arrive", "o"),
          ev(1, "m1", "arrive", "o2"),
          ev(2, "c1", "arrive", "d"),
          ev(4, "c1", "arrive", "n"),
          ev(5, "b1", "arrive", "x"),
          ev(helper_o2_leaves, "m1", "arrive", "y")};
}

}  // namespace

TEST_CASE("a door crossing covered by both switches for the whole stay verifies") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  auto events = crossing(5.0);
  std::sort(events.begin(), events.end(), [](const json& a, const json& b) {
    return a["t"].get<double>() < b["t"].get<double>();
  });
  const auto r = verify_lines(s, nbas, events);
  CHECK(r.ok);
  CHECK(r.violations.empty());
  CHECK(r.agents[0].transitions == 2);
  CHECK(r.agents[0].accepting_visits == 3);
}

TEST_CASE(
    "a switch released while the requester is still in the door is a violation at that time") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  auto events = crossing(3.0);
  std::stable_sort(events.begin(), events.end(), [](const json& a, const json& b) {
    return a["t"].get<double>() < b["t"].get<double>();
  });
  const auto r = verify_lines(s, nbas, events);
  REQUIRE_FALSE(r.ok);
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].agent == "c1");
  CHECK(r.violations[0].kind == ViolationKind::kGuard);
  CHECK(r.violations[0].t == doctest::Approx(3.0));
  CHECK(r.violations[0].held.find("o2") == std::string::npos);
}

TEST_CASE("a move along a non-edge or outside the partial workspace is a violation") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  std::vector<json> events = {ev(0, "c1", "boot", "p"), ev(0, "b1", "boot", "x"),
                              ev(0, "m1", "boot", "y"), ev(1, "c1", "arrive", "n")};
  const auto r = verify_lines(s, nbas, events);
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].kind == ViolationKind::kEdge);
}

TEST_CASE("a crashed helper no longer holds its switch: the violation is the crash's") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  auto events = crossing(5.0);
  events.push_back({{"t", 3.0}, {"agent", "b1"}, {"event", "crash"}, {"kind", "crash"}});
  std::stable_sort(events.begin(), events.end(), [](const json& a, const json& b) {
    return a["t"].get<double>() < b["t"].get<double>();
  });
  const auto r = verify_lines(s, nbas, events);
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].t == doctest::Approx(3.0));
  CHECK(r.violations[0].by_failure);
  CHECK(r.violations[0].cause == "crash of b1 at 3 s");
  CHECK(r.ok);  // no protocol violation
  CHECK(r.protocol_violations == 0);
  CHECK(r.failure_violations == 1);
}

TEST_CASE("an automaton state the model does not have is an unknown_state of the trace") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  std::vector<json> events = {ev(0, "c1", "boot", "p"), ev(0, "b1", "boot", "x"),
                              ev(0, "m1", "boot", "y"), ev(1, "c1", "arrive", "d", 5)};
  const auto r = verify_lines(s, nbas, events);
  REQUIRE(r.violations.size() == 1);
  const auto& v = r.violations[0];
  CHECK(v.kind == ViolationKind::kUnknownState);
  CHECK(v.t == doctest::Approx(1.0));
  CHECK(v.to == "d:q5");
  CHECK(v.required == "a state of collectors's automaton");
  CHECK(v.held == "q5");
  CHECK(v.cause == "trace");
  CHECK_FALSE(r.ok);
  CHECK(r.agents[0].transitions == 0);  // the step into q5 is not checked as a transition
}

TEST_CASE("a stay the verifier cannot place or a switch it cannot follow is a trace violation") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  std::vector<json> events = {ev(0, "c1", "boot", "p"), ev(0, "b1", "boot", "x"),
                              ev(0, "m1", "boot", "y")};
  SUBCASE("a region not in the workspace") {
    events.push_back(ev(1, "c1", "arrive", "nowhere"));
    const auto r = verify_lines(s, nbas, events);
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].kind == ViolationKind::kTrace);
    CHECK(r.violations[0].required == "region and q");
    CHECK(r.violations[0].held == "missing or unknown");
    CHECK(r.violations[0].cause == "trace");
    CHECK_FALSE(r.ok);
  }
  SUBCASE("an arrival without its automaton state") {
    json arrive = ev(1, "c1", "arrive", "d");
    arrive.erase("q");
    events.push_back(arrive);
    const auto r = verify_lines(s, nbas, events);
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].kind == ViolationKind::kTrace);
    CHECK(r.violations[0].required == "region and q");
  }
  SUBCASE("a model switch into no group of the scenario") {
    events.push_back({{"t", 1.0}, {"agent", "c1"}, {"event", "model"}, {"model", "nobody"}});
    const auto r = verify_lines(s, nbas, events);
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].kind == ViolationKind::kTrace);
    CHECK(r.violations[0].required == "a model naming a group");
    CHECK(r.violations[0].held == "line 4");
  }
  SUBCASE("an inherit that names no task and no failure") {
    events.push_back({{"t", 1.0}, {"agent", "b1"}, {"event", "inherit"}});
    const auto r = verify_lines(s, nbas, events);
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].kind == ViolationKind::kTrace);
    CHECK(r.violations[0].agent == "b1");
    CHECK(r.violations[0].held == "line 4 names none");
  }
}

TEST_CASE("a JSON line that is no event of the format is an error naming its line") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  std::vector<json> lines = testing::complete_json(s, {ev(0, "c1", "boot", "p")});
  lines.push_back({{"agent", "c1"}, {"event", "arrive"}, {"region", "d"}, {"q", 0}});
  try {
    (void)verify::verify_trace(s, nbas, lines);
    FAIL("a line without its time verified");
  } catch (const trace::TraceError& e) {
    CHECK(e.line == 2);
  }
}

TEST_CASE("refused messages are reported by sender beside the violations, and fail nothing") {
  const auto s = door_scenario();
  const std::vector<automata::Buchi> nbas = {door_nba(), always_true("o"), always_true("o2")};
  auto events = crossing(5.0);
  std::stable_sort(events.begin(), events.end(), [](const json& a, const json& b) {
    return a["t"].get<double>() < b["t"].get<double>();
  });
  const auto honest = verify_lines(s, nbas, events);
  CHECK(honest.forged.empty());
  CHECK(verify::to_text(honest).find("forged") == std::string::npos);
  CHECK_FALSE(verify::to_json(honest).contains("forged"));
  // m1 twice sent c1 a Reply in b1's name; b1 once a Bid below any cost.
  auto forged = [](double t, const std::string& from, const std::string& reason) {
    json j = ev(t, "c1", "forged", "p");
    j.erase("q");
    j["from"] = from;
    j["claimed"] = "b1";
    j["message"] = "reply";
    j["reason"] = reason;
    return j;
  };
  events.insert(events.begin() + 3, forged(0.5, "m1", "sender"));
  events.insert(events.begin() + 4, forged(0.5, "m1", "sender"));
  events.insert(events.begin() + 5, forged(0.5, "b1", "cost"));
  const auto r = verify_lines(s, nbas, events);
  CHECK(r.ok);
  CHECK(r.violations.empty());
  CHECK(r.forged == std::map<std::string, std::size_t>{{"b1", 1}, {"m1", 2}});
  const std::string text = verify::to_text(r);
  const auto line = text.find("forged messages refused: 3 (from b1 1, m1 2)\n");
  REQUIRE(line != std::string::npos);
  CHECK(line == text.find('\n') + 1);  // right after the verdict, where violations are listed
  const auto j = verify::to_json(r);
  CHECK(j["forged"] == json{{"b1", 1}, {"m1", 2}});
  CHECK(verify::from_json(j).forged == r.forged);
}
