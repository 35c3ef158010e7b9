#include "shared/planner/lasso.h"

#include <algorithm>

#include "shared/planner/dijkstra.h"

namespace couplet::planner {

const char* to_string(LassoVerdict v) {
  switch (v) {
    case LassoVerdict::kFound:
      return "found";
    case LassoVerdict::kNoAcceptingReachable:
      return "no accepting state is reachable from the start";
    case LassoVerdict::kNoAcceptingCycle:
      return "accepting states are reachable but none lies on a cycle";
  }
  return "unknown";
}

namespace {

Status check_query(const GraphView& g, const LassoQuery& q, const PlannerWorkspace& ws) {
  if (!(q.alpha >= 0.0 && q.alpha < kInfinity)) return Status::kInvalidArgument;
  if (q.start >= g.state_count) return Status::kOutOfRange;
  for (const StateId a : q.accepting)
    if (a >= g.state_count) return Status::kOutOfRange;
  if (ws.capacity() < g.state_count) return Status::kCapacityExceeded;
  return Status::kOk;
}

// Writes start … a (without a) then a's cycle from `cycle_space`, and annotates.
Status write_plan(const GraphView& g, const SearchSpace& prefix_space,
                  const SearchSpace& cycle_space, StateId a, Plan& out) {
  out.clear();
  COUPLET_TRY(extract_path(prefix_space, a, out));
  const std::uint32_t gamma = out.size() - 1;
  COUPLET_TRY(out.resize(gamma));
  COUPLET_TRY(extract_cycle(cycle_space, a, out));
  return out.annotate_lasso(g, gamma);
}

}  // namespace

Status complete_lasso(const GraphView& g, const GraphView& cycles,
                      std::span<const StateId> accepting, double alpha, const PlannerWorkspace& ws,
                      Plan& out, LassoChoice& choice) {
  choice = LassoChoice{};
  const std::span<const double> prefix = ws.first.dist;
  std::uint32_t count = 0;
  for (const StateId a : accepting)
    if (ws.first.settled(a)) ws.scratch[count++] = a;
  const auto order = [&](StateId x, StateId y) {
    return prefix[x] < prefix[y] || (prefix[x] == prefix[y] && x < y);
  };
  std::uint32_t* const first = ws.scratch.data();
  std::sort(first, first + count, order);
  count = static_cast<std::uint32_t>(std::unique(first, first + count) - first);
  choice.reachable = count;
  if (count == 0) return Status::kNotFound;

  bool have = false;
  StateId best = kNoState;
  double best_total = kInfinity;
  StateId cycle_held = kNoState;  // whose cycle ws.second holds
  for (std::uint32_t k = 0; k < count; ++k) {
    const StateId a = ws.scratch[k];
    const double p = prefix[a];
    if (have && p >= best_total) break;  // total ≥ prefix: a and every later state lose
    double limit = kInfinity;
    if (have && alpha > 0.0) {
      // Cycles dearer than this cannot beat best_total; the slack keeps rounding from
      // discarding a winner (the exact comparison below decides).
      limit = (best_total - p) / alpha;
      limit += limit * 1e-9 + 1e-12;
    }
    ++choice.cycle_searches;
    const Result<double> cycle = shortest_cycle(cycles, a, limit, ws.second);
    cycle_held = kNoState;
    if (!cycle.ok()) {
      if (cycle.status() == Status::kNotFound) continue;
      return cycle.status();
    }
    const double total = p + alpha * *cycle;
    if (!have || total < best_total) {
      have = true;
      best = a;
      best_total = total;
      cycle_held = a;
    }
  }
  if (!have) return Status::kNotFound;
  if (cycle_held != best) {
    // Same pops up to `best` as the bounded search that found it, hence the same cycle.
    const Result<double> again = shortest_cycle(cycles, best, kInfinity, ws.second);
    if (!again.ok())
      return again.status() == Status::kNotFound ? Status::kInternal : again.status();
  }
  const Status written = write_plan(g, ws.first, ws.second, best, out);
  if (written != Status::kOk) {
    out.clear();
    return written == Status::kNotFound ? Status::kInternal : written;
  }
  choice.accepting = best;
  return Status::kOk;
}

Status plan_lasso(const GraphView& g, const LassoQuery& q, const PlannerWorkspace& ws, Plan& out,
                  LassoReport& report) {
  report = LassoReport{};
  out.clear();
  COUPLET_TRY(check_query(g, q, ws));

  // Prefix costs of every accepting state: one forward search, over once all are settled.
  const Source start{q.start, 0.0};
  COUPLET_TRY(dijkstra(g, SearchRequest{{&start, 1}, q.accepting, StopWhen::kAllTargets, kInfinity},
                       ws.first));
  LassoChoice choice;
  const Status completed = complete_lasso(g, g, q.accepting, q.alpha, ws, out, choice);
  report.accepting_reachable = choice.reachable;
  report.cycle_searches = choice.cycle_searches;
  if (completed == Status::kNotFound)
    report.verdict = choice.reachable == 0 ? LassoVerdict::kNoAcceptingReachable
                                           : LassoVerdict::kNoAcceptingCycle;
  else if (completed == Status::kOk)
    report.verdict = LassoVerdict::kFound;
  return completed;
}

Status plan_lasso(const GraphView& g, const LassoQuery& query, const PlannerWorkspace& ws,
                  Plan& out) {
  LassoReport report;
  return plan_lasso(g, query, ws, out, report);
}

Result<LassoVerdict> diagnose_lasso(const GraphView& g, const LassoQuery& q,
                                    const PlannerWorkspace& ws) {
  COUPLET_TRY(check_query(g, q, ws));
  constexpr std::uint8_t kOnStack = 1;
  constexpr std::uint8_t kSelfLoop = 2;
  constexpr std::uint8_t kAccepting = 1;
  // The workspace's arrays, lent to Tarjan's bookkeeping.
  const std::span<std::uint32_t> index = ws.first.prev;
  const std::span<std::uint32_t> low = ws.first.heap;
  const std::span<std::uint32_t> stack = ws.first.position;
  const std::span<std::uint8_t> mark = ws.first.flags;
  const std::span<std::uint32_t> call = ws.second.prev;
  const std::span<std::uint32_t> cursor = ws.second.heap;
  const std::span<std::uint8_t> accepting = ws.second.flags;
  const std::uint32_t n = g.state_count;
  for (std::uint32_t v = 0; v < n; ++v) {
    index[v] = kNoState;
    mark[v] = 0;
    accepting[v] = 0;
  }
  for (const StateId a : q.accepting) accepting[a] = kAccepting;

  std::uint32_t counter = 0;
  std::uint32_t sp = 0;
  std::uint32_t csp = 0;
  bool reached_accepting = false;
  const auto enter = [&](StateId v) {
    index[v] = low[v] = counter++;
    stack[sp++] = v;
    mark[v] |= kOnStack;
    call[csp] = v;
    cursor[csp] = g.begin(v);
    ++csp;
    if (accepting[v] != 0) reached_accepting = true;
  };
  enter(q.start);
  while (csp > 0) {
    const StateId v = call[csp - 1];
    const std::uint32_t i = cursor[csp - 1];
    if (i < g.end(v)) {
      ++cursor[csp - 1];
      const StateId w = g.targets[i];
      if (w == v) mark[v] |= kSelfLoop;
      if (index[w] == kNoState)
        enter(w);
      else if ((mark[w] & kOnStack) != 0)
        low[v] = std::min(low[v], index[w]);
      continue;
    }
    --csp;
    if (csp > 0) low[call[csp - 1]] = std::min(low[call[csp - 1]], low[v]);
    if (low[v] != index[v]) continue;
    // v roots a component: pop it.
    std::uint32_t size = 0;
    bool has_accepting = false;
    StateId w = kNoState;
    do {
      w = stack[--sp];
      mark[w] &= static_cast<std::uint8_t>(~kOnStack);
      ++size;
      if (accepting[w] != 0) has_accepting = true;
    } while (w != v);
    if (has_accepting && (size >= 2 || (mark[v] & kSelfLoop) != 0)) return LassoVerdict::kFound;
  }
  return reached_accepting ? LassoVerdict::kNoAcceptingCycle : LassoVerdict::kNoAcceptingReachable;
}

}  // namespace couplet::planner
