// Firmware rule: no heap after boot, also while failures are handled — Warnings, union-model
// builds and searches for the bids, loading the inherited model, the walk over the bridges and
// the return (Sec. VI) all run in the agents' static storage.
#include <doctest/doctest.h>

#include "host/scenario/loader.h"
#include "tests/support/counting_new.h"
#include "tests/support/sim.h"

using namespace couplet;

TEST_CASE("a break, a crash, an inheritance, a restart and both returns allocate nothing") {
  const auto s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json");
  const auto m = build::build_models(s);
  testing::Sim sim(s, m);
  sim.allocation_probe = [] { return testing::g_allocations.load(); };
  const std::size_t c1 = sim.index("c1"), c3 = sim.index("c3");
  sim.before_tick = [&](std::uint32_t t) {
    if (t == 200) sim.break_agent(c1);
    if (t == 300) sim.crash(c3);
    if (t == 900) sim.repair_agent(c1);
    if (t == 1000) sim.restart(c3);
  };
  sim.run(1400);
  std::size_t inherits = 0, returns = 0;
  for (const auto& e : sim.events()) {
    inherits += e["event"] == "inherit" ? 1 : 0;
    returns += e["event"] == "return" && e["role"] == "inheritor" ? 1 : 0;
  }
  CHECK(inherits == 2);
  CHECK(returns == 2);
  CHECK(sim.step_allocations() == 0);
  CHECK(testing::g_allocations.load() > 0);  // the hook counts (the bus itself allocates)
}
