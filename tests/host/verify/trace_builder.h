// Test helper: hand-written traces (docs/trace-format.md, with the failure events) on the
// door-small scenario with a second north holder, so one holder can inherit the collector's task
// while the other keeps the north switch. Automaton states are chosen as a product run would:
// the lowest Büchi successor whose guard holds on the label of the region left plus the remote
// propositions the test says are held (the verifier then checks them on the real global label).
#pragma once

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "host/automata/translate.h"
#include "host/scenario/loader.h"
#include "host/verify/verifier.h"
#include "tests/host/report/complete.h"

namespace couplet::testing {

// configs/door-small.json plus h3 (north_holders, at n3); h2 starts next to its switch (s3).
inline nlohmann::json door_team_json() {
  std::ifstream in(std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (auto& g : j["groups"]) {
    if (g["name"] == "north_holders") g["agents"].push_back({{"id", "h3"}, {"start", "n3"}});
    if (g["name"] == "south_holders") g["agents"][0]["start"] = "s3";
  }
  return j;
}

class TraceBuilder {
 public:
  explicit TraceBuilder(const nlohmann::json& scenario_json)
      : s_(scenario::load_scenario_from_string(scenario_json.dump(), "door-team.json",
                                               std::string(COUPLET_SOURCE_DIR) + "/configs")) {
    for (const auto& g : s_.groups) nbas_.push_back(automata::translate(g.task));
    for (std::size_t g = 0; g < s_.groups.size(); ++g)
      for (const auto& a : s_.groups[g].agents) group_of_[a.id] = g;
  }

  [[nodiscard]] const scenario::Scenario& scenario() const { return s_; }
  [[nodiscard]] const std::vector<automata::Buchi>& nbas() const { return nbas_; }

  // Remote propositions the walker assumes true (what the helpers are meant to provide).
  std::set<std::string> assume = {"o", "o2"};

  nlohmann::json& add(double t, const std::string& agent, const std::string& event,
                      nlohmann::json extra = nlohmann::json::object()) {
    extra["t"] = t;
    extra["tick"] = static_cast<long long>(t / s_.run.tick + 0.5);
    extra["agent"] = agent;
    extra["event"] = event;
    events_.push_back(std::move(extra));
    return events_.back();
  }

  void boot(double t, const std::string& agent, const std::string& region, bool restart = false) {
    const std::size_t g = group_of_.at(agent);
    model_[agent] = g;
    q_[agent] = nbas_[g].initial;
    region_[agent] = region;
    add(t, agent, "boot",
        {{"region", region},
         {"q", q_[agent]},
         {"mode", "normal"},
         {"model", s_.groups[g].name},
         {"restart", restart}});
  }

  // Arrives at `region` along the current model's product: q moves on the region left.
  void arrive(double t, const std::string& agent, const std::string& region) {
    q_[agent] = successor(model_[agent], q_[agent], region_[agent]);
    emit_arrive(t, agent, region);
  }

  // One arrive per region, one second apart from t; returns the time of the last.
  double walk(double t, const std::string& agent, const std::vector<std::string>& regions) {
    for (const auto& r : regions) arrive(t += 1.0, agent, r);
    return t;
  }

  // A model switch (bridge) into group `group`'s model for `task`'s owner, arriving at `region`:
  // the new q is a successor of that model's initial state on the region left.
  void bridge(double t, const std::string& agent, const std::string& group, const std::string& task,
              const std::string& region) {
    std::size_t g = 0;
    while (s_.groups[g].name != group) ++g;
    model_[agent] = g;
    q_[agent] = successor(g, nbas_[g].initial, region_[agent]);
    add(t, agent, "model",
        {{"model", group}, {"task", task}, {"region", region}, {"q", q_[agent]}});
    emit_arrive(t, agent, region);
  }

  // Events sorted by time (stable: same-time events keep the order they were added in), each
  // completed with neutral values for the fields of the format a test does not name.
  [[nodiscard]] std::vector<nlohmann::json> events() const {
    auto out = events_;
    std::stable_sort(out.begin(), out.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
      return a["t"].get<double>() < b["t"].get<double>();
    });
    return complete_json(s_, std::move(out));
  }

  [[nodiscard]] verify::Report verify(const verify::Options& options = {}) const {
    return verify::verify_trace(s_, nbas_, events(), options);
  }

  [[nodiscard]] std::uint32_t q(const std::string& agent) const { return q_.at(agent); }

 private:
  void emit_arrive(double t, const std::string& agent, const std::string& region) {
    region_[agent] = region;
    const auto& nba = nbas_[model_[agent]];
    add(t, agent, "arrive",
        {{"region", region}, {"q", q_[agent]}, {"accepting", bool(nba.accepting[q_[agent]])}});
  }

  std::uint32_t successor(std::size_t g, std::uint32_t q, const std::string& left) const {
    const auto& nba = nbas_[g];
    const auto& labels = s_.workspace.regions[*s_.workspace.find(left)].labels;
    PropSet letter = 0;
    for (std::size_t b = 0; b < nba.props.size(); ++b)
      if (std::find(labels.begin(), labels.end(), nba.props[b]) != labels.end() ||
          assume.count(nba.props[b]))
        letter |= PropSet{1} << b;
    std::uint32_t best = 0xFFFFFFFFu;
    for (const auto& e : nba.edges[q])
      if (guard_holds(e.guard, letter)) best = std::min(best, e.target);
    if (best == 0xFFFFFFFFu) FAIL("no automaton move leaving " << left);
    return best;
  }

  scenario::Scenario s_;
  std::vector<automata::Buchi> nbas_;
  std::map<std::string, std::size_t> group_of_;
  std::map<std::string, std::size_t> model_;
  std::map<std::string, std::uint32_t> q_;
  std::map<std::string, std::string> region_;
  std::vector<nlohmann::json> events_;
};

}  // namespace couplet::testing

namespace couplet::testing {

inline constexpr long long kFailureC1 = (40LL << 8) | 0;  // warning at tick 40, agent index 0

// A correct inheritance on the door team: c1 delivers, breaks at a01 (t = 20 s); h1 inherits,
// bridges n2 → a12 into the collectors' model, delivers once; c1 is repaired (50 s) and announces
// its return, h1 bridges back a12 → n2 and c1 delivers again. h3 and h2 hold the switches.
// Everyone at their posts: the switch holders on o and o2 from t = 1 s.
inline void posts(TraceBuilder& b) {
  b.boot(0, "c1", "a10");
  b.boot(0, "h1", "n0");
  b.boot(0, "h3", "n3");
  b.boot(0, "h2", "s3");
  b.arrive(1, "h3", "sw_o");
  b.arrive(1, "h2", "sw_o2");
}

inline void correct_inheritance(TraceBuilder& b) {
  posts(b);
  b.walk(0, "c1",
         {"a11", "a12", "a02", "door", "b00", "b10", "b11", "b12", "b11", "b10", "b00", "door",
          "a02", "a01"});  // t = 1..14; accepting at b11 (9 s)
  b.add(20, "c1", "break", {{"kind", "break"}, {"failure", kFailureC1}});
  b.add(20, "c1", "warning",
        {{"failed", "c1"}, {"failure", kFailureC1}, {"kind", "break"}, {"sent", true}});
  for (const char* a : {"h1", "h3", "h2"})
    b.add(20, a, "warning",
          {{"failed", "c1"}, {"failure", kFailureC1}, {"kind", "break"}, {"sent", false}});
  b.add(21, "h1", "inherit",
        {{"failed", "c1"},
         {"task", "c1"},
         {"failure", kFailureC1},
         {"cost", 12.5},
         {"model", "collectors"}});
  b.walk(21, "h1", {"n1", "n2"});
  b.bridge(24, "h1", "collectors", "c1", "a12");
  b.walk(24, "h1",
         {"a11", "a10", "a11", "a12", "a02", "door", "b00", "b10", "b11", "b12", "b11", "b10",
          "b00", "door", "a02", "a12"});  // t = 25..40; accepting at b11 (35 s)
  b.add(50, "c1", "repair", {{"kind", "break"}, {"failure", kFailureC1}});
  b.add(
      50, "c1", "return",
      {{"failure", kFailureC1}, {"role", "repaired"}, {"repaired", "c1"}, {"model", "collectors"}});
  b.add(51, "h1", "return",
        {{"failure", kFailureC1},
         {"role", "inheritor"},
         {"repaired", "c1"},
         {"model", "north_holders"}});
  b.bridge(52, "h1", "north_holders", "h1", "n2");
  b.walk(52, "h1", {"n1"});
  b.walk(51, "c1",
         {"a00", "a10", "a11", "a12", "a02", "door", "b00", "b10", "b11", "b12",
          "b11"});  // t = 52..62; accepting at b11 (62 s)
}

}  // namespace couplet::testing
