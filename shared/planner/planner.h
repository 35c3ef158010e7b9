// The static planner in one include: graph, storage, searches, lasso plans, horizon, detours.
// Entry point for benchmarks: plan_lasso() on a StaticGraph view with a PlannerStorage workspace.
#pragma once

#include "shared/core/capacity.h"
#include "shared/planner/detour.h"
#include "shared/planner/dijkstra.h"
#include "shared/planner/graph.h"
#include "shared/planner/horizon.h"
#include "shared/planner/indexed_heap.h"
#include "shared/planner/lasso.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"
