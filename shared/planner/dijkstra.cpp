#include "shared/planner/dijkstra.h"

#include <cmath>

namespace couplet::planner {

namespace {

constexpr std::uint8_t kTargetFlag = 1;

// One run over a space. relax() is the only place a distance or predecessor changes.
class Search {
 public:
  Search(const GraphView& g, const SearchSpace& s) : g_(g), s_(s), heap_(s.frontier()) {}

  [[nodiscard]] Status init() {
    if (s_.capacity() < g_.state_count) return Status::kCapacityExceeded;
    COUPLET_TRY(heap_.reset(g_.state_count));
    for (std::uint32_t v = 0; v < g_.state_count; ++v) {
      s_.dist[v] = kInfinity;
      s_.prev[v] = kNoState;
      s_.flags[v] = 0;
    }
    return Status::kOk;
  }

  // Marks targets; returns how many distinct ones there are.
  std::uint32_t mark_targets(std::span<const StateId> targets) {
    std::uint32_t count = 0;
    for (const StateId t : targets)
      if ((s_.flags[t] & kTargetFlag) == 0) {
        s_.flags[t] |= kTargetFlag;
        ++count;
      }
    return count;
  }

  void seed(StateId v, double cost) {
    if (cost < s_.dist[v]) {
      heap_.push_or_decrease(v, cost);
      s_.prev[v] = kNoState;
    }
  }

  void relax(StateId u, StateId v, double cost) {
    if (heap_.popped(v)) return;
    const double current = s_.dist[v];
    if (cost < current) {
      heap_.push_or_decrease(v, cost);
      s_.prev[v] = u;
    } else if (cost == current && s_.prev[v] != kNoState && u < s_.prev[v]) {
      s_.prev[v] = u;
    }
  }

  void expand(StateId u) { expand_at(u, s_.dist[u]); }
  void expand_at(StateId u, double du) {
    const std::uint32_t end = g_.end(u);
    for (std::uint32_t i = g_.begin(u); i < end; ++i)
      relax(u, g_.targets[i], du + static_cast<double>(g_.weights[i]));
  }

  SearchOutcome run(StopWhen stop, std::uint32_t target_count, double limit) {
    SearchOutcome out;
    std::uint32_t remaining = target_count;
    if (stop == StopWhen::kAllTargets && remaining == 0) return out;
    while (!heap_.empty()) {
      const StateId u = heap_.top();
      if (s_.dist[u] > limit) {
        out.stopped_at_limit = true;
        break;
      }
      heap_.pop();
      ++out.settled;
      if ((s_.flags[u] & kTargetFlag) != 0) {
        out.target = u;
        if (stop == StopWhen::kFirstTarget) {
          if (target_count > 1) settle_tie(out);
          break;
        }
        if (stop == StopWhen::kAllTargets && --remaining == 0) break;
      }
      expand(u);
    }
    return out;
  }

  // The first target popped is the nearest, but an equally near one with a lower id may still be
  // behind zero-weight edges: settle the whole level of its cost and keep the lowest id.
  void settle_tie(SearchOutcome& out) {
    const double level = s_.dist[*out.target];
    expand(*out.target);
    while (!heap_.empty() && s_.dist[heap_.top()] <= level) {
      const StateId u = heap_.pop();
      ++out.settled;
      if ((s_.flags[u] & kTargetFlag) != 0 && u < *out.target) out.target = u;
      expand(u);
    }
  }

 private:
  const GraphView& g_;
  const SearchSpace& s_;
  IndexedMinHeap<double> heap_;
};

bool valid_cost(double c) {
  return c >= 0.0 && c < kInfinity;
}

}  // namespace

Result<SearchOutcome> dijkstra(const GraphView& g, const SearchRequest& request,
                               const SearchSpace& space) {
  for (const Source& s : request.sources) {
    if (s.state >= g.state_count) return Status::kOutOfRange;
    if (!valid_cost(s.cost)) return Status::kInvalidArgument;
  }
  for (const StateId t : request.targets)
    if (t >= g.state_count) return Status::kOutOfRange;
  if (std::isnan(request.cost_limit)) return Status::kInvalidArgument;
  Search search(g, space);
  COUPLET_TRY(search.init());
  const std::uint32_t target_count = search.mark_targets(request.targets);
  for (const Source& s : request.sources) search.seed(s.state, s.cost);
  return search.run(request.stop, target_count, request.cost_limit);
}

Result<SearchOutcome> dijkstra(const GraphView& g, StateId source, const SearchSpace& space) {
  const Source s{source, 0.0};
  return dijkstra(g, SearchRequest{{&s, 1}, {}, StopWhen::kExhausted, kInfinity}, space);
}

Result<SearchOutcome> dijkstra_from_exits(const GraphView& g, std::span<const std::uint8_t> member,
                                          std::uint8_t bit, const SearchSpace& space) {
  if (member.size() < g.state_count) return Status::kCapacityExceeded;
  Search search(g, space);
  COUPLET_TRY(search.init());
  for (StateId u = 0; u < g.state_count; ++u) {
    if ((member[u] & bit) == 0) continue;
    for (std::uint32_t i = g.begin(u); i < g.end(u); ++i) {
      const StateId v = g.targets[i];
      if ((member[v] & bit) == 0) search.seed(v, static_cast<double>(g.weights[i]));
    }
  }
  return search.run(StopWhen::kExhausted, 0, kInfinity);
}

Result<SearchOutcome> dijkstra_to(const GraphView& reverse, StateId target,
                                  const SearchSpace& space) {
  return dijkstra(reverse, target, space);
}

Result<double> shortest_cycle(const GraphView& g, StateId a, double cost_limit,
                              const SearchSpace& space) {
  if (a >= g.state_count) return Status::kOutOfRange;
  if (std::isnan(cost_limit)) return Status::kInvalidArgument;
  Search search(g, space);
  COUPLET_TRY(search.init());
  (void)search.mark_targets({&a, 1});
  // a's out-edges are relaxed without settling a, so the search can come back to it.
  search.expand_at(a, 0.0);
  const SearchOutcome out = search.run(StopWhen::kFirstTarget, 1, cost_limit);
  if (!out.target) return Status::kNotFound;
  return space.dist[a];
}

Status extract_path(const SearchSpace& space, StateId target, Path& out) {
  const std::size_t bound = space.capacity();
  if (target >= bound) return Status::kOutOfRange;
  if (!space.reached(target)) return Status::kNotFound;
  std::uint32_t length = 1;
  for (StateId x = space.prev[target]; x != kNoState; x = space.prev[x]) {
    if (length > bound || x >= bound) return Status::kInternal;
    ++length;
  }
  const std::uint32_t base = out.size();
  if (std::size_t{base} + length > out.capacity()) return Status::kCapacityExceeded;
  COUPLET_TRY(out.resize(base + length));
  std::uint32_t i = base + length;
  for (StateId x = target; x != kNoState; x = space.prev[x]) out.set_state(--i, x);
  return Status::kOk;
}

Status extract_path_forward(const SearchSpace& reverse_space, StateId from, Path& out) {
  const std::size_t bound = reverse_space.capacity();
  if (from >= bound) return Status::kOutOfRange;
  if (!reverse_space.reached(from)) return Status::kNotFound;
  std::uint32_t length = 1;
  for (StateId x = reverse_space.prev[from]; x != kNoState; x = reverse_space.prev[x]) {
    if (length > bound || x >= bound) return Status::kInternal;
    ++length;
  }
  if (std::size_t{out.size()} + length > out.capacity()) return Status::kCapacityExceeded;
  for (StateId x = from; x != kNoState; x = reverse_space.prev[x]) COUPLET_TRY(out.push_back(x));
  return Status::kOk;
}

Status extract_cycle(const SearchSpace& space, StateId a, Path& out) {
  const std::size_t bound = space.capacity();
  if (a >= bound) return Status::kOutOfRange;
  if (!space.reached(a) || space.prev[a] == kNoState) return Status::kNotFound;
  std::uint32_t length = 1;
  for (StateId x = space.prev[a]; x != a; x = space.prev[x]) {
    if (length > bound || x >= bound) return Status::kInternal;
    ++length;
  }
  const std::uint32_t base = out.size();
  if (std::size_t{base} + length > out.capacity()) return Status::kCapacityExceeded;
  COUPLET_TRY(out.resize(base + length));
  out.set_state(base, a);
  std::uint32_t i = base + length;
  for (StateId x = space.prev[a]; x != a; x = space.prev[x]) out.set_state(--i, x);
  return Status::kOk;
}

Result<SetPath> shortest_between(const GraphView& g, std::span<const Source> sources,
                                 std::span<const StateId> targets, const SearchSpace& space,
                                 Path& out) {
  COUPLET_TRY_ASSIGN(
      const SearchOutcome r,
      dijkstra(g, SearchRequest{sources, targets, StopWhen::kFirstTarget, kInfinity}, space));
  if (!r.target) return Status::kNotFound;
  out.clear();
  COUPLET_TRY(extract_path(space, *r.target, out));
  COUPLET_TRY(out.annotate(g));
  SetPath result;
  result.source = out.state(0);
  result.target = *r.target;
  result.cost = space.dist[*r.target];
  result.path_cost = out.cost();
  return result;
}

}  // namespace couplet::planner
