#include <doctest/doctest.h>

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

TEST_CASE("the small door scenario runs with 0 violations") {
  const auto r = run_mission("door-small.json", 1200);
  for (const auto& v : r.violations)
    MESSAGE(v.t << " " << v.agent << " " << v.kind << " " << v.from << "->" << v.to << " needs "
                << v.required << " held " << v.held);
  CHECK(r.ok);
  CHECK(r.agents[0].accepting_visits >= 2);
}
