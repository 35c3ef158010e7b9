#include <doctest/doctest.h>

#include <algorithm>
#include <limits>

#include "host/automata/translate.h"
#include "host/scenario/loader.h"
#include "host/verify/verifier.h"
#include "tests/support/sim.h"

using namespace couplet;

namespace {

verify::Report run_mission(const std::string& config, std::uint32_t ticks,
                           testing::Sim** keep = nullptr) {
  static std::vector<std::unique_ptr<scenario::Scenario>> scenarios;
  static std::vector<std::unique_ptr<build::BuildResult>> models;
  static std::vector<std::unique_ptr<testing::Sim>> sims;
  scenarios.push_back(std::make_unique<scenario::Scenario>(
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/" + config)));
  models.push_back(std::make_unique<build::BuildResult>(build::build_models(*scenarios.back())));
  sims.push_back(std::make_unique<testing::Sim>(*scenarios.back(), *models.back()));
  sims.back()->run(ticks);
  if (keep) *keep = sims.back().get();
  std::vector<automata::Buchi> nbas;
  for (const auto& g : models.back()->groups) nbas.push_back(g.nba);
  return verify::verify_trace(*scenarios.back(), nbas, sims.back()->events());
}

}  // namespace

TEST_CASE("the depot mission in one process: collectors deliver through the door, 0 violations") {
  testing::Sim* sim = nullptr;
  const auto r = run_mission("warehouse.json", 2400, &sim);
  for (const auto& v : r.violations)
    MESSAGE(v.t << " " << v.agent << " " << v.kind << " " << v.from << "->" << v.to << " needs "
                << v.required << " held " << v.held);
  CHECK(r.ok);
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    INFO(r.agents[i].id);
    CHECK(r.agents[i].accepting_visits >= 3);
    CHECK(sim->agent(i).status_errors() == 0);
    CHECK(sim->agent(i).stats().forged == 0);  // the sender checks refuse nothing honest
  }
  std::size_t answered = 0, sent = 0;
  for (const auto& a : r.agents) {
    answered += a.requests_answered;
    sent += a.requests_sent;
  }
  CHECK(sent > 0);
  MESSAGE("requests sent " << sent << ", answered " << answered << ", messages "
                           << sim->messages());
  for (const auto& a : r.agents)
    MESSAGE(a.id << ": accepting visits " << a.accepting_visits << ", waiting " << a.waiting_time
                 << " s, locked " << a.locked_time << " s");
  // Requests still open when the run ended are the only unanswered ones.
  std::size_t open = 0;
  for (const auto& a : r.agents) open += a.requests_open;
  CHECK(sent - answered <= open + 4);
}

TEST_CASE(
    "an impostor holding c2's link cannot act for anyone else: the depot keeps 0 violations") {
  const auto sc =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json");
  const auto models = build::build_models(sc);
  testing::Sim sim(sc, models);
  const auto agent = [&](const char* id) { return static_cast<std::uint16_t>(sim.index(id)); };
  const auto prop = [&](const char* name) {
    const auto it = std::find(models.global_props.begin(), models.global_props.end(), name);
    REQUIRE(it != models.global_props.end());
    return static_cast<std::uint8_t>(it - models.global_props.begin());
  };
  const std::uint16_t c1 = agent("c1"), c2 = agent("c2"), bt1 = agent("bt1"), bt2 = agent("bt2"),
                      bm1 = agent("bm1");
  const std::uint8_t o = prop("o"), o2 = prop("o2");
  // Every tick, c2's link carries what would let c1 into the door without o ∧ o2, release its
  // helpers early, fail a switch and win every election: Replies in both switches' names (and
  // its own) for every request id c1 may have used, Confirms in c1's name, crash Warnings for
  // bt1 and INT32_MIN bids.
  wire::Confirm early;
  early.requester = c1;
  early.propositions = (PropSet{1} << o) | (PropSet{1} << o2);
  REQUIRE(early.helpers.push_back(bt1) == Status::kOk);
  REQUIRE(early.helpers.push_back(bm1) == Status::kOk);
  sim.before_tick = [&](std::uint32_t t) {
    for (std::uint32_t id = 1; id <= 64; ++id) {
      sim.inject(c1, {c2, t - 1, wire::Reply{bt1, c1, id, o}});
      sim.inject(c1, {c2, t - 1, wire::Reply{bm1, c1, id, o2}});
      sim.inject(c1, {c2, t - 1, wire::Reply{c2, c1, id, o}});
      early.request_id = id;
      sim.inject(bt1, {c2, t - 1, early});
      sim.inject(bm1, {c2, t - 1, early});
      sim.inject(
          bt2, {c2, t - 1, wire::Bid{id, c1, o, std::numeric_limits<std::int32_t>::min(), c2, 0}});
      sim.inject(
          bt2, {c2, t - 1, wire::Bid{id, c1, o, std::numeric_limits<std::int32_t>::min(), bt1, 0}});
    }
    wire::Warning w;
    w.failure_id = (t << 8) | bt1;
    w.failed_agent = bt1;
    w.kind = wire::FailureKind::kCrash;
    w.task = bt1;
    w.group = static_cast<std::uint8_t>(sim.agent(bt1).model_group());
    for (std::uint16_t to = 0; to < sim.size(); ++to) {
      if (to == c2) continue;
      w.reporter = c2;  // not of bt1's group
      sim.inject(to, {c2, t - 1, w});
      w.reporter = bt2;  // of its group, but not c2
      sim.inject(to, {c2, t - 1, w});
    }
  };
  sim.run(2400);
  std::vector<automata::Buchi> nbas;
  for (const auto& g : models.groups) nbas.push_back(g.nba);
  const auto r = verify::verify_trace(sc, nbas, sim.events());
  for (const auto& v : r.violations)
    MESSAGE(v.t << " " << v.agent << " " << v.kind << " " << v.from << "->" << v.to);
  CHECK(r.ok);
  CHECK(r.violations.empty());
  CHECK(r.failures.empty());
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    INFO(r.agents[i].id);
    CHECK(r.agents[i].accepting_visits >= 3);
    CHECK(sim.agent(i).status_errors() == 0);
    CHECK_FALSE(sim.agent(i).knows_failed(bt1));
    if (i != c2) CHECK(sim.agent(i).stats().forged > 0);
  }
  CHECK(sim.agent(c2).stats().forged == 0);
  // Refused and traced: the verifier names c2 as the sender of every forged line.
  REQUIRE(r.forged.size() == 1);
  CHECK(r.forged.begin()->first == "c2");
  CHECK(r.forged.begin()->second >= 2400);
}

TEST_CASE("the small door scenario runs with 0 violations") {
  const auto r = run_mission("door-small.json", 1200);
  for (const auto& v : r.violations)
    MESSAGE(v.t << " " << v.agent << " " << v.kind << " " << v.from << "->" << v.to << " needs "
                << v.required << " held " << v.held);
  CHECK(r.ok);
  CHECK(r.agents[0].accepting_visits >= 2);
}
