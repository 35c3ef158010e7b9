// The planner allocates nothing once its storage exists: every global allocation function is
// replaced by a counting one, and a full round (graph builds, searches, lasso, horizon, detour,
// inheritance search) runs between two readings of the counter. Its own folder, so the hook
// does not touch other suites.
#include <doctest/doctest.h>

#include "tests/support/counting_new.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "shared/planner/planner.h"
#include "tests/shared/planner/support.h"

using couplet::testing::g_allocations;

using namespace couplet;
using namespace couplet::planner;
using namespace couplet::planner::testing;

namespace {
constexpr std::size_t kV = 512;
constexpr std::size_t kE = 4096;
// Static storage, as in the firmware.
StaticGraph<kV, kE> g_graph;
ReverseGraph<kV, kE> g_reverse;
PlannerStorage<kV> g_storage;
PlanBuffer<kMaxPlanLength> g_plan;
PathBuffer<kMaxPlanLength> g_path;
}  // namespace

TEST_CASE("the hook counts allocations") {
  const long before = g_allocations.load();
  std::vector<int>* v = new std::vector<int>(10);
  delete v;
  CHECK(g_allocations.load() - before >= 2);
}

TEST_CASE("no heap allocation after setup: builds, searches, lasso, horizon, detour, inheritance") {
  // Setup (allowed to allocate): random products as edge lists and their accepting sets.
  std::mt19937 rng(42);
  std::vector<TestGraph> graphs;
  std::vector<std::vector<StateId>> accepting;
  std::vector<std::vector<std::uint32_t>> regions;
  for (int i = 0; i < 20; ++i) {
    const std::uint32_t n = 50 + static_cast<std::uint32_t>(i) * 20;
    TestGraph t = random_graph(rng, n, 4 * n, WeightKind::kReal, false);
    for (std::uint32_t v = 0; v < n; v += 3) t.edges.push_back({v, v, 0.0f});
    graphs.push_back(std::move(t));
    std::vector<StateId> acc;
    for (std::uint32_t v = 0; v < n; v += 7) acc.push_back(v);
    accepting.push_back(std::move(acc));
    std::vector<std::uint32_t> reg(n);
    for (std::uint32_t v = 0; v < n; ++v) reg[v] = v % 10;
    regions.push_back(std::move(reg));
  }
  const std::vector<std::uint32_t> providing = {3};
  const std::vector<Source> sources = {{1, 0.0}, {2, 0.5}, {3, 1.0}};
  const PlannerWorkspace ws = g_storage.workspace();

  int lassos = 0;
  int detours = 0;
  int pairs = 0;
  int horizons = 0;
  int failures = 0;
  const long before = g_allocations.load();
  for (std::size_t i = 0; i < graphs.size(); ++i) {
    if (g_graph.build(graphs[i].n, graphs[i].edges) != Status::kOk) ++failures;
    const GraphView g = g_graph.view();
    if (g_reverse.build(g) != Status::kOk) ++failures;
    if (validate_graph(g) != Status::kOk) ++failures;
    if (!dijkstra(g, 0, ws.first).ok()) ++failures;
    if (!dijkstra_to(g_reverse.view(), 0, ws.second).ok()) ++failures;
    LassoReport report;
    const LassoQuery q{0, accepting[i], 1.0};
    if (plan_lasso(g, q, ws, g_plan, report) == Status::kOk) {
      ++lassos;
      const Result<Horizon> h = plan_horizon(g_plan, HorizonQuery{0, 1.5, 10.0});
      if (h.ok()) ++horizons;
      const Result<double> rest = plan_walk_cost(g_plan, 0, g_plan.gamma());
      const Result<Detour> d = find_detour(
          g, g_reverse.view(),
          DetourQuery{g_plan.state(0), g_plan.state(g_plan.gamma()), regions[i], providing}, ws,
          g_path);
      if (d.ok() && rest.ok()) {
        ++detours;
        (void)balanced_cost(d->cost_to_via / 1.5, 3.0, 0.5, d->cost, *rest);
      }
    }
    if (!diagnose_lasso(g, q, ws).ok()) ++failures;
    if (shortest_between(g, sources, accepting[i], ws.first, g_path).ok()) ++pairs;
    PlanBuffer<16> copy;  // on the stack
    (void)copy.copy_from(g_plan);
  }
  const long allocations = g_allocations.load() - before;
  CHECK(allocations == 0);
  CHECK(failures == 0);
  // The round did real work.
  CHECK(lassos > 10);
  CHECK(horizons == lassos);
  CHECK(detours > 5);
  CHECK(pairs > 10);
}
