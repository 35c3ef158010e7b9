// Failures in a whole team (Sec. VI, DESIGN.md Semantics 10) on the in-process lockstep bus: a
// break and a crash of a collector, helpers failing while locked, several failures at once and
// an inheritor failing, each with the agents' own view of who runs which task.
#include <doctest/doctest.h>

#include <map>
#include <set>

#include "host/scenario/loader.h"
#include "tests/support/sim.h"

using namespace couplet;

namespace {

struct Depot {
  scenario::Scenario s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json");
  build::BuildResult m = build::build_models(s);
};

const Depot& depot() {
  static const Depot d;
  return d;
}

std::vector<nlohmann::json> of(const testing::Sim& sim, const std::string& event) {
  std::vector<nlohmann::json> out;
  for (const auto& e : sim.events())
    if (e["event"] == event) out.push_back(e);
  return out;
}

void dump(const testing::Sim& sim) {
  static const std::set<std::string> kinds = {"break",   "repair", "crash",  "warning",
                                              "inherit", "model",  "return", "unlock"};
  for (const auto& e : sim.events())
    if (kinds.count(e["event"].get<std::string>())) MESSAGE(e.dump());
}

}  // namespace

TEST_CASE("explore: a collector breaks and is repaired") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  const std::size_t c2 = sim.index("c2");
  sim.before_tick = [&](std::uint32_t t) {
    if (t == 400) sim.crash(c2);
    if (t == 1600) sim.restart(c2);
  };
  sim.run(2400);
  dump(sim);
  for (std::size_t i = 0; i < sim.size(); ++i)
    MESSAGE(sim.id(i) << " task " << sim.agent(i).task() << " visits "
                      << sim.agent(i).stats().accepting_visits << " errors "
                      << sim.agent(i).status_errors());
}
