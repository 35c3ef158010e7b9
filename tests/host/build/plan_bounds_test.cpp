// The host planner's bounded lasso search gives the exhaustive search's plan (docs/design.md §3.7)
// for every agent of every shipped config, the large warehouse included, state for state, and
// sizes its storage to the model: the large warehouse plans although no agent could hold it.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "host/build/pipeline.h"
#include "host/build/plan.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "shared/core/capacity.h"

using namespace couplet;

namespace {

std::vector<std::filesystem::path> shipped_configs() {
  const std::filesystem::path dir = std::filesystem::path(COUPLET_SOURCE_DIR) / "configs";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json" && entry.path().filename() != "schema.json")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("bounded lasso equals the exhaustive one for every agent of every shipped config") {
  const auto files = shipped_configs();
  REQUIRE(files.size() >= 7);
  bool saw_large = false;
  std::uint64_t searches = 0;
  std::uint64_t exhaustive_searches = 0;
  std::size_t agents = 0;
  for (const auto& file : files) {
    CAPTURE(file.filename().string());
    const scenario::Scenario s = scenario::load_scenario(file.string());
    const build::BuildResult models = build::build_models(s, /*images=*/false);
    build::HostPlanner planner;
    for (std::size_t g = 0; g < s.groups.size(); ++g) {
      planner.load(models.groups[g].product);
      for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
        CAPTURE(s.groups[g].agents[a].id);
        const std::uint32_t start = models.groups[g].product.starts[a];
        const build::AgentPlan fast = planner.plan(start, s.run.suffix_weight);
        const build::AgentPlan slow = planner.plan(start, s.run.suffix_weight, true);
        REQUIRE(fast.found == slow.found);
        CHECK(fast.verdict == slow.verdict);
        CHECK(fast.prefix_cost == slow.prefix_cost);
        CHECK(fast.suffix_cost == slow.suffix_cost);
        CHECK(fast.gamma == slow.gamma);
        CHECK(fast.states == slow.states);
        CHECK(fast.req == slow.req);
        CHECK(fast.cycle_searches <= slow.cycle_searches);
        searches += fast.cycle_searches;
        exhaustive_searches += slow.cycle_searches;
        ++agents;
      }
    }
    if (file.filename() == "warehouse-large.json") {
      saw_large = true;
      std::size_t regions = 0;
      for (const auto& gb : models.groups) regions = std::max(regions, gb.fts.region_count());
      CHECK(regions > kMaxRegions);  // beyond the firmware, planned on the host
    }
  }
  MESSAGE(agents << " agents: " << searches << " cycle searches against " << exhaustive_searches
                 << " exhaustive");
  CHECK(saw_large);
  CHECK(searches < exhaustive_searches);
}

TEST_CASE("the firmware's capacities refuse the large warehouse's images, not its plans") {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse-large.json");
  CHECK_THROWS_AS((void)build::build_models(s), UserError);
  const build::BuildResult models = build::build_models(s, /*images=*/false);
  const std::vector<build::AgentPlan> plans = build::plan_agents(s, models);
  REQUIRE(plans.size() == s.agent_count());
  for (const auto& p : plans) {
    CAPTURE(p.agent);
    CHECK(p.found);
    // The collectors cross the door, which needs the switches the checkers hold.
    if (s.groups[p.group].name == "collectors") CHECK(p.couple_edges >= 1);
  }
}
