#include "shared/planner/lasso.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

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

namespace {

// A float not above x (x ≥ 0): a lower bound that stays one when stored in 4 bytes.
float round_down(double x) {
  if (!(x < static_cast<double>(std::numeric_limits<float>::max())))
    return x < kInfinity ? std::numeric_limits<float>::max()
                         : std::numeric_limits<float>::infinity();
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  return f;
}

constexpr std::uint8_t kCandidate = 1;
constexpr std::uint8_t kInCycle = 2;  // on a cycle of candidates only
constexpr std::uint8_t kRoot = 4;     // no lower index reached yet (during the search below)

// Marks kInCycle on the candidates that lie on a cycle of the subgraph the candidates induce
// (a component of two or more, or a self-loop): Pearce's iterative strongly connected components
// with one index per state, component ids counting down from the top. O(V + E) over the
// candidates' edges; `cursor`, `call` and `stack` are scratch arrays of the graph's size.
void mark_candidate_cycles(const GraphView& g, std::span<const StateId> candidates,
                           std::span<std::uint8_t> flags, std::span<std::uint32_t> rindex,
                           std::span<std::uint32_t> cursor, std::span<std::uint32_t> call,
                           std::span<std::uint32_t> stack) {
  for (const StateId a : candidates) rindex[a] = 0;
  std::uint32_t index = 1;
  std::uint32_t component = kNoState - 1;  // above every index
  std::uint32_t csp = 0;
  std::uint32_t sp = 0;
  const auto enter = [&](StateId v) {
    rindex[v] = index++;
    flags[v] |= kRoot;
    cursor[v] = g.begin(v);
    call[csp++] = v;
  };
  for (const StateId root : candidates) {
    if (rindex[root] != 0) continue;
    enter(root);
    while (csp > 0) {
      const StateId v = call[csp - 1];
      if (cursor[v] < g.end(v)) {
        const StateId w = g.targets[cursor[v]];
        if ((flags[w] & kCandidate) == 0) {
          ++cursor[v];
        } else if (w == v) {
          flags[v] |= kInCycle;
          ++cursor[v];
        } else if (rindex[w] == 0) {
          enter(w);  // the edge v → w is looked at again once w is done
        } else {
          if (rindex[w] < rindex[v]) {
            rindex[v] = rindex[w];
            flags[v] &= static_cast<std::uint8_t>(~kRoot);
          }
          ++cursor[v];
        }
        continue;
      }
      --csp;
      if ((flags[v] & kRoot) == 0) {
        stack[sp++] = v;
        continue;
      }
      bool several = false;
      while (sp > 0 && rindex[v] <= rindex[stack[sp - 1]]) {
        const StateId w = stack[--sp];
        rindex[w] = component;
        flags[w] |= kInCycle;
        several = true;
      }
      rindex[v] = component--;
      if (several) flags[v] |= kInCycle;
    }
  }
}

// Writes into bound[a], for every candidate a, a lower bound on the cost of every cycle through
// a (kInfinity: a lies on none). A cycle that leaves the candidates returns over an edge
// a1 → x out of them and a path x → … → a: it costs at least that edge's weight plus the path,
// the cheapest of which one search from all such exits gives every candidate at once. A cycle
// that stays among them exists only when a is marked kInCycle, and costs at least its last
// edge, from a candidate into a. Both hold in the rounded arithmetic of the cycle search (sums
// from 0 along the path, rounding monotone), and the bound is stored rounded down: skipping a
// candidate on it never skips the exhaustive search's winner. O(E log V) for the one search.
// Uses ws.second and ws.first's flags.
Status cycle_bounds(const GraphView& cycles, std::span<const StateId> candidates,
                    const PlannerWorkspace& ws, std::span<std::uint32_t> bound) {
  const std::span<std::uint8_t> flags = ws.first.flags;
  for (std::uint32_t v = 0; v < cycles.state_count; ++v) flags[v] = 0;
  for (const StateId a : candidates) flags[a] |= kCandidate;
  mark_candidate_cycles(cycles, candidates, flags, ws.second.prev, ws.second.heap,
                        ws.second.position, bound);
  COUPLET_TRY(dijkstra_from_exits(cycles, flags, kCandidate, ws.second).status());
  const std::uint32_t inf = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::infinity());
  for (const StateId a : candidates) bound[a] = inf;
  for (const StateId u : candidates)
    for (std::uint32_t i = cycles.begin(u); i < cycles.end(u); ++i) {
      const StateId v = cycles.targets[i];
      if ((flags[v] & kInCycle) == 0) continue;
      const float b = round_down(static_cast<double>(cycles.weights[i]));
      if (b < std::bit_cast<float>(bound[v])) bound[v] = std::bit_cast<std::uint32_t>(b);
    }
  for (const StateId a : candidates) {
    const float back = round_down(ws.second.dist[a]);
    if (back < std::bit_cast<float>(bound[a])) bound[a] = std::bit_cast<std::uint32_t>(back);
  }
  return Status::kOk;
}

}  // namespace

Status complete_lasso(const GraphView& g, const GraphView& cycles,
                      std::span<const StateId> accepting, double alpha, const PlannerWorkspace& ws,
                      Plan& out, LassoChoice& choice, bool bound_cycles) {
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

  // The prefix search's heap slots are free once it is over: with two or more candidates they
  // hold the cycle bounds, and the candidates are taken by ascending bound on their total, so
  // that the first cycle found is likely the winner's and rules out the rest.
  const std::span<std::uint32_t> bound = ws.first.heap;
  const bool bounded = bound_cycles && count > 1;
  const auto lower_total = [&](StateId a) {
    const double lower = static_cast<double>(std::bit_cast<float>(bound[a]));
    return lower < kInfinity ? prefix[a] + alpha * lower : kInfinity;
  };
  if (bounded) {
    if (bound.size() < cycles.state_count) return Status::kCapacityExceeded;
    COUPLET_TRY(cycle_bounds(cycles, {first, count}, ws, bound));
    std::sort(first, first + count, [&](StateId x, StateId y) {
      const double lx = lower_total(x), ly = lower_total(y);
      return lx < ly || (lx == ly && order(x, y));
    });
  }
  bool have = false;
  StateId best = kNoState;
  double best_prefix = kInfinity;
  double best_total = kInfinity;
  StateId cycle_held = kNoState;  // whose cycle ws.second holds
  for (std::uint32_t k = 0; k < count; ++k) {
    const StateId a = ws.scratch[k];
    const double p = prefix[a];
    if (bounded) {
      // Every cycle through a costs at least its bound and p + α·c only grows with c, so a
      // loses when its bound's total exceeds the best, or equals it with a later (prefix, id);
      // the candidates after it have no lower bound.
      const double lower = lower_total(a);
      if (lower == kInfinity) break;  // on no cycle, nor is any later one
      if (have && lower > best_total) break;
      if (have && lower == best_total && !(p < best_prefix || (p == best_prefix && a < best)))
        continue;
    } else if (have && p >= best_total) {
      break;  // total ≥ prefix: a and every later state lose
    }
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
    // The order of the exhaustive search: lower total, then lower prefix, then lower id.
    const double total = p + alpha * *cycle;
    if (!have || total < best_total ||
        (total == best_total && (p < best_prefix || (p == best_prefix && a < best)))) {
      have = true;
      best = a;
      best_prefix = p;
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

namespace {

Status plan_lasso_with(const GraphView& g, const LassoQuery& q, const PlannerWorkspace& ws,
                       Plan& out, LassoReport& report, bool bound_cycles) {
  report = LassoReport{};
  out.clear();
  COUPLET_TRY(check_query(g, q, ws));

  // Prefix costs of every accepting state: one forward search, over once all are settled.
  const Source start{q.start, 0.0};
  COUPLET_TRY(dijkstra(g, SearchRequest{{&start, 1}, q.accepting, StopWhen::kAllTargets, kInfinity},
                       ws.first));
  LassoChoice choice;
  const Status completed =
      complete_lasso(g, g, q.accepting, q.alpha, ws, out, choice, bound_cycles);
  report.accepting_reachable = choice.reachable;
  report.cycle_searches = choice.cycle_searches;
  if (completed == Status::kNotFound)
    report.verdict = choice.reachable == 0 ? LassoVerdict::kNoAcceptingReachable
                                           : LassoVerdict::kNoAcceptingCycle;
  else if (completed == Status::kOk)
    report.verdict = LassoVerdict::kFound;
  return completed;
}

}  // namespace

Status plan_lasso(const GraphView& g, const LassoQuery& q, const PlannerWorkspace& ws, Plan& out,
                  LassoReport& report) {
  return plan_lasso_with(g, q, ws, out, report, true);
}

Status plan_lasso_exhaustive(const GraphView& g, const LassoQuery& q, const PlannerWorkspace& ws,
                             Plan& out, LassoReport& report) {
  return plan_lasso_with(g, q, ws, out, report, false);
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
