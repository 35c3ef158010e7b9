// A group's finite transition system (paper Sec. III-A, docs/design.md §3.2–3.3): its partial
// workspace as a digraph with waiting self-loops, region labels over the task's propositions, and
// the edges that leave the partial workspace (needed later for union models).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/scenario/scenario.h"
#include "shared/logic/guard.h"

namespace couplet::build {

using scenario::RegionId;

struct FtsEdge {
  std::uint32_t to = 0;  // local region index
  double weight = 0.0;   // metres; the self-loop weighs run.self_loop_weight
};

// An edge from a local region to a workspace region outside the partial workspace.
struct BorderEdge {
  std::uint32_t from = 0;  // local region index
  RegionId to_global = 0;
  double weight = 0.0;
};

struct Fts {
  std::string group;
  std::size_t group_index = 0;
  std::string context;  // group_context(): "FILE: group 'NAME'", the prefix of messages about it
  std::vector<RegionId> regions;          // local index → workspace region, ascending
  std::vector<std::vector<FtsEdge>> out;  // per local region, by ascending target; one self-loop
  std::vector<BorderEdge> border;         // by ascending (from, to_global)
  std::vector<std::string> props;         // the task's propositions; bit i = props[i]
  std::vector<PropSet> labels;            // per local region, over props
  PropSet local = 0;                      // props labelling some region of this partial workspace
  PropSet remote = 0;  // props labelling only regions of other groups' partial workspaces
  std::vector<std::uint32_t> initial;  // Π_0: local start region of each agent, in agent order
  double couple_weight = 0.0;          // run.couple_weight, added to every couple-edge

  [[nodiscard]] std::optional<std::uint32_t> local_index(RegionId region) const;
  [[nodiscard]] std::size_t region_count() const { return regions.size(); }
  // Edges within the partial workspace, self-loops included, border edges not.
  [[nodiscard]] std::size_t edge_count() const;
};

// Builds group `group`'s FTS with labels over `props` (the task's propositions, in the order of
// its Büchi automaton). Undirected workspace edges become two directed edges; parallel edges
// between the same pair keep the lightest, so every product edge is one FTS edge. Every region
// gets a waiting self-loop of weight run.self_loop_weight: the paper weighs a move by the
// distance travelled, and waiting travels none, so the default is 0; a positive value makes
// plans prefer moving on to idling when both satisfy the task equally.
// Throws UserError (naming the file and JSON path) when a proposition labels no region of any
// group's partial workspace, when there are more than 64 propositions, when an agent starts
// outside the partial workspace, or on a negative or non-finite weight.
[[nodiscard]] Fts build_fts(const scenario::Scenario& scenario, std::size_t group,
                            std::span<const std::string> props);

// "FILE: group 'NAME'": the prefix of every message about one group.
[[nodiscard]] std::string group_context(const scenario::Scenario& scenario, std::size_t group);

}  // namespace couplet::build
