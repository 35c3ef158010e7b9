// A scenario in plain C++ types: the workspace, the groups with their tasks and agents, run
// parameters and failure schedules (docs/design.md §3.1–3.2). Loading lives in loader.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "host/automata/hoa.h"
#include "shared/core/region_id.h"

namespace couplet::scenario {

using RegionId = couplet::RegionId;  // index into Workspace::regions

struct Region {
  std::string id;
  Eigen::Vector2d pos{0.0, 0.0};  // metres
  std::vector<std::string> labels;
  std::vector<std::string> tags;  // free-form names a partial workspace may select by
};

struct Edge {
  RegionId from = 0;
  RegionId to = 0;
  double weight = 0.0;  // metres
  bool directed = false;
};

struct Workspace {
  std::vector<Region> regions;
  std::vector<Edge> edges;
  std::unordered_map<std::string, RegionId> index;  // region id → index
  // Grid provenance (empty when the workspace is given as regions): the cell of each region.
  struct Cell {
    int row = 0;
    int col = 0;
  };
  std::vector<Cell> cells;
  int grid_width = 0;
  int grid_height = 0;
  double cell_size = 1.0;
  Eigen::Vector2d grid_origin{0.0, 0.0};   // metres: the lower corner of cell (0, 0)
  std::vector<std::vector<bool>> blocked;  // [row][col] for grid workspaces: true = obstacle
  std::string map_path;  // the map file as resolved at load time (map workspaces only)
  int connectivity = 0;  // 4 or 8 for grid workspaces, 0 for explicit regions

  [[nodiscard]] std::optional<RegionId> find(const std::string& id) const {
    auto it = index.find(id);
    if (it == index.end()) return std::nullopt;
    return it->second;
  }
};

struct Agent {
  std::string id;
  RegionId start = 0;
};

struct Group {
  std::string name;
  std::vector<RegionId> regions;      // partial workspace, sorted ascending, no duplicates
  std::string task;                   // LTL, as written; empty when the task is task_hoa
  double speed = 1.0;                 // m/s
  int importance = 0;                 // the paper's virtual order O: larger = more important
  std::vector<std::string> inherits;  // names of groups whose tasks its agents may take over
  std::vector<Agent> agents;
  std::string color;     // optional display colour (#rrggbb), empty = automatic
  std::string task_hoa;  // the HOA file as resolved at load time, or empty
  std::optional<automata::HoaAutomaton> automaton;  // read from task_hoa
};

struct RunParams {
  double horizon = 30.0;          // T_H, seconds
  double ultimate_time = 60.0;    // T_u, seconds
  double suffix_weight = 1.0;     // α
  double help_weight = 1.0;       // β
  double tick = 0.5;              // seconds of simulated time per lockstep tick
  double self_loop_weight = 0.0;  // cost of waiting one step in place
  double couple_weight = 0.0;     // metres added to every couple-edge: the price of a collaboration
};

enum class FailureKind { kBreak, kCrash };

struct Failure {
  std::string agent;
  double at = 0.0;  // seconds
  FailureKind kind = FailureKind::kBreak;
  std::optional<double> repair_at;  // seconds
};

struct Scenario {
  std::string path;  // file it was loaded from (for messages)
  std::string name;
  std::string description;
  Workspace workspace;
  std::vector<Group> groups;
  RunParams run;
  std::vector<Failure> failures;
  // Problems that do not stop loading (a disconnected partial workspace), one line each, already
  // naming the file and JSON path; the CLI prints them to stderr as `warning: …`.
  std::vector<std::string> warnings;

  [[nodiscard]] std::size_t agent_count() const {
    std::size_t n = 0;
    for (const auto& g : groups) n += g.agents.size();
    return n;
  }
};

}  // namespace couplet::scenario
