// libFuzzer harness for the scenario loader (load_scenario_from_string): JSON text in, a checked
// scenario out. Every problem is documented as a UserError; anything else thrown (a JSON library
// exception, std::out_of_range, ...) escapes and libFuzzer reports it. Grid maps resolve against
// configs/ (the harness runs from the source tree), so seeds can name configs/maps/*.map. An
// accepted scenario must hold what the loader promises: every reference resolved to an index in
// range, positions and parameters within the loader's bounds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "host/scenario/loader.h"
#include "host/scenario/scenario.h"
#include "host/util/error.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::scenario;
using couplet::fuzz::require;

namespace {

bool bounded(double v, double bound) {
  return std::isfinite(v) && std::fabs(v) <= bound;
}

void check(const Scenario& s) {
  const Workspace& ws = s.workspace;
  const std::size_t n = ws.regions.size();
  require(n > 0 && ws.index.size() == n);
  for (std::size_t r = 0; r < n; ++r) {
    require(bounded(ws.regions[r].pos.x(), kMaxCoordinate));
    require(bounded(ws.regions[r].pos.y(), kMaxCoordinate));
    require(ws.find(ws.regions[r].id) == static_cast<RegionId>(r));
  }
  for (const Edge& e : ws.edges) {
    require(e.from < n && e.to < n);
    require(std::isfinite(e.weight) && e.weight >= 0.0 && e.weight <= kMaxWeight);
  }
  require(!s.groups.empty() && s.groups.size() <= kMaxScenarioGroups);
  for (const Group& g : s.groups) {
    for (std::size_t i = 0; i < g.regions.size(); ++i) {
      require(g.regions[i] < n);
      require(i == 0 || g.regions[i - 1] < g.regions[i]);
    }
    require(g.speed >= kMinSpeed && g.speed <= kMaxSpeed);
    for (const Agent& a : g.agents) require(a.start < n);
  }
  require(bounded(s.run.horizon, kMaxTime) && bounded(s.run.ultimate_time, kMaxTime));
  require(bounded(s.run.tick, kMaxTime) && s.run.tick > 0.0);
  for (const Failure& f : s.failures) {
    require(bounded(f.at, kMaxTime));
    if (f.repair_at) require(bounded(*f.repair_at, kMaxTime) && *f.repair_at > f.at);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(load_scenario_from_string(text, "fuzz.json", "configs"));
  } catch (const UserError&) {
  }
  return 0;
}
