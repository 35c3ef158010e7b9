// Open-RMF navigation graphs (the YAML rmf_building_map_tools writes and the fleet adapters read)
// as a workspace: one region per vertex of a level, one edge per lane.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "host/scenario/scenario.h"

namespace couplet::scenario {

struct NavGraphLevel {
  std::vector<std::string> levels;  // every level of the file, in file order
  bool found = false;               // whether the chosen level exists (its regions fill `ws`)
  std::string level;                // the level read
  Workspace ws;
};

// Parses a nav graph and reads `level` (or the only level when none is given: with several,
// `found` is false). A vertex becomes region `name` (or `v<index>` when unnamed) with labels from
// its name and properties; a lane becomes a directed edge (undirected with is_bidirectional),
// weighing its Euclidean length. Throws UserError "file:line:column: what was expected".
[[nodiscard]] NavGraphLevel parse_rmf_nav_graph(const std::string& text, const std::string& path,
                                                const std::optional<std::string>& level);

// A name as a proposition: ASCII lower case, other characters than [a-z0-9_] as '_', and a
// leading '_' when it would start with a digit or be true/false ("Lift 1" → "lift_1").
[[nodiscard]] std::string proposition_of(const std::string& name);

}  // namespace couplet::scenario
