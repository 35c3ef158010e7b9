// The union model allocates nothing once its storage exists: every global allocation function
// is replaced by a counting one, and whole rounds (union builds of the depot's belt groups with
// the collectors, an inheritance plan from every belt agent's start and a return plan) run
// between two readings of the counter. Its own folder, so the hook does not touch other suites.
#include <doctest/doctest.h>

#include "tests/support/counting_new.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "shared/model/union_model.h"
#include "shared/planner/storage.h"
#include "tests/shared/union/support.h"

using couplet::testing::g_allocations;

using namespace couplet;
using model::Part;

namespace {
// Static storage, as in the firmware.
model::UnionStore<> g_store;
planner::PlannerStorage<model::kMaxUnionStates> g_storage;
planner::PlanBuffer<> g_plan;
planner::PlanBuffer<> g_back;
}  // namespace

TEST_CASE("the hook counts allocations") {
  const long before = g_allocations.load();
  std::vector<int>* v = new std::vector<int>(10);
  delete v;
  CHECK(g_allocations.load() - before >= 2);
}

TEST_CASE("no heap allocation after setup: union builds, inheritance and return plans") {
  // Setup (allowed to allocate): the depot's images.
  const testing::Built& b = testing::depot();
  const std::size_t collectors = b.group("collectors");
  const std::size_t groups[] = {b.group("belt_t"), b.group("belt_m")};
  const planner::PlannerWorkspace ws = g_storage.workspace();

  int builds = 0, inheritances = 0, returns = 0, failures = 0;
  double bids = 0.0;
  const long before = g_allocations.load();
  for (int round = 0; round < 3; ++round)
    for (const std::size_t own : groups) {
      if (g_store.build(b.images[own], b.images[collectors]) != Status::kOk) {
        ++failures;
        continue;
      }
      ++builds;
      const model::UnionModel u = g_store.model();
      for (std::uint32_t k = 0; k < b.images[own].start_count(); ++k) {
        const auto r = model::plan_inheritance(
            u, u.union_state(Part::kOwn, b.images[own].start_state(k)), 10.0, ws, g_plan);
        if (!r.ok()) {
          ++failures;
          continue;
        }
        ++inheritances;
        bids += r->cost;
        const auto back = model::plan_return(u, r->accepting, 10.0, ws, g_back);
        if (back.ok())
          ++returns;
        else
          ++failures;
      }
    }
  const long allocations = g_allocations.load() - before;
  CHECK(allocations == 0);
  CHECK(failures == 0);
  // The rounds did real work.
  CHECK(builds == 6);
  CHECK(inheritances == 30);
  CHECK(returns == 30);
  CHECK(bids > 0.0);
}
