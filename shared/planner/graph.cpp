#include "shared/planner/graph.h"

namespace couplet::planner {

Status validate_graph(const GraphView& g) {
  if (g.offsets.size() != std::size_t{g.state_count} + 1) return Status::kCorrupt;
  if (g.offsets[0] != 0) return Status::kCorrupt;
  for (std::uint32_t v = 0; v < g.state_count; ++v)
    if (g.offsets[v + 1] < g.offsets[v]) return Status::kCorrupt;
  const std::size_t m = g.offsets[g.state_count];
  if (g.targets.size() < m || g.weights.size() < m || g.requirement.size() < m)
    return Status::kCorrupt;
  for (std::size_t i = 0; i < m; ++i) {
    if (g.targets[i] >= g.state_count) return Status::kCorrupt;
    const float w = g.weights[i];
    if (!(w >= 0.0f) || !(w <= 3.0e38f)) return Status::kCorrupt;
  }
  return Status::kOk;
}

std::optional<std::uint32_t> edge_between(const GraphView& g, StateId u, StateId v) {
  std::optional<std::uint32_t> best;
  for (std::uint32_t i = g.begin(u); i < g.end(u); ++i) {
    if (g.targets[i] != v) continue;
    if (!best) {
      best = i;
      continue;
    }
    const float w = g.weights[i];
    const float bw = g.weights[*best];
    if (w < bw ||
        (w == bw && g.requirement[i] == kNoRequirement && g.requirement[*best] != kNoRequirement))
      best = i;
  }
  return best;
}

bool has_waiting_loop(const GraphView& g, StateId v) {
  for (std::uint32_t i = g.begin(v); i < g.end(v); ++i)
    if (g.targets[i] == v && g.requirement[i] == kNoRequirement) return true;
  return false;
}

}  // namespace couplet::planner
