// Static facts about a loaded scenario that `couplet check` reports and later stages build on:
// partial workspace sizes and connectivity, the propositions of each task, and where groups'
// partial workspaces border each other (the union model of Sec. VI needs bordering pairs).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "host/scenario/scenario.h"

namespace couplet::scenario {

struct PartialWorkspaceSize {
  std::size_t regions = 0;
  std::size_t edges = 0;  // workspace edges with both ends inside; the waiting self-loops excluded
};

// Size of the subgraph induced by the group's partial workspace.
[[nodiscard]] PartialWorkspaceSize partial_workspace_size(const Workspace& ws, const Group& group);

// Regions of `regions` (sorted) that cannot be reached from `from` inside the induced subgraph,
// edges taken as undirected; sorted ascending.
[[nodiscard]] std::vector<RegionId> unreachable_regions(const Workspace& ws,
                                                        const std::vector<RegionId>& regions,
                                                        RegionId from);
// The same from the group's first agent's start (empty when the group has no agents).
[[nodiscard]] std::vector<RegionId> unreachable_regions(const Workspace& ws, const Group& group);

// Where the partial workspaces of groups a < b meet: pairs (u ∈ W_a, v ∈ W_b, u ≠ v) joined by a
// workspace edge in either direction (the paper's bordered position pairs, Sec. VI), and the
// regions both contain. Both lists sorted, no duplicates.
struct Bordering {
  std::size_t a = 0;  // group indices, a < b
  std::size_t b = 0;
  std::vector<std::pair<RegionId, RegionId>> pairs;
  std::vector<RegionId> shared;
};

inline constexpr std::size_t kMaxBorderingEntries = std::size_t{1} << 24;

// One entry per pair of groups (a < b, lexicographic), also for pairs that do not border.
// Throws UserError when the lists would hold more than kMaxBorderingEntries entries in all.
[[nodiscard]] std::vector<Bordering> bordering(const Scenario& scenario);

}  // namespace couplet::scenario
