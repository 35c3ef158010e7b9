#include "shared/planner/detour.h"

#include "shared/planner/dijkstra.h"

namespace couplet::planner {

namespace {
bool contains(std::span<const std::uint32_t> set, std::uint32_t x) {
  for (const std::uint32_t y : set)
    if (y == x) return true;
  return false;
}
}  // namespace

Result<Detour> find_detour(const GraphView& g, const GraphView& reverse, const DetourQuery& q,
                           const PlannerWorkspace& ws, Path& out) {
  const std::uint32_t n = g.state_count;
  if (q.state_region.size() < n) return Status::kInvalidArgument;
  if (reverse.state_count != n || reverse.edge_count() != g.edge_count())
    return Status::kInvalidArgument;
  if (q.from >= n || q.to >= n) return Status::kOutOfRange;
  if (ws.capacity() < n) return Status::kCapacityExceeded;

  // Where the helper can provide and wait, in ascending id.
  std::uint32_t count = 0;
  for (StateId v = 0; v < n; ++v)
    if (contains(q.providing_regions, q.state_region[v]) && has_waiting_loop(g, v))
      ws.scratch[count++] = v;
  if (count == 0) return Status::kNotFound;
  const std::span<const StateId> candidates(ws.scratch.data(), count);

  const Source from{q.from, 0.0};
  COUPLET_TRY(dijkstra(g, SearchRequest{{&from, 1}, candidates, StopWhen::kAllTargets, kInfinity},
                       ws.first));
  const Source to{q.to, 0.0};
  COUPLET_TRY(dijkstra(
      reverse, SearchRequest{{&to, 1}, candidates, StopWhen::kAllTargets, kInfinity}, ws.second));

  StateId via = kNoState;
  double best = kInfinity;
  for (const StateId v : candidates) {
    if (!ws.first.settled(v) || !ws.second.settled(v)) continue;
    const double total = ws.first.dist[v] + ws.second.dist[v];
    if (total < best) {
      best = total;
      via = v;
    }
  }
  if (via == kNoState) return Status::kNotFound;

  out.clear();
  COUPLET_TRY(extract_path(ws.first, via, out));
  Detour d;
  d.via = via;
  d.via_index = out.size() - 1;
  d.cost_to_via = ws.first.dist[via];
  if (via != q.to) COUPLET_TRY(extract_path_forward(ws.second, ws.second.prev[via], out));
  const Status annotated = out.annotate(g);
  if (annotated != Status::kOk) return Status::kInternal;  // the two searches disagree on edges
  d.cost = out.cost();
  return d;
}

}  // namespace couplet::planner
