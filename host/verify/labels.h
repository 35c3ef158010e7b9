// The global label: which propositions hold at each instant of a run, from where the agents
// stand, and each group's model read over it (local propositions from the region an agent stands
// on, remote ones from the whole team).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"
#include "host/verify/replay.h"
#include "shared/logic/guard.h"

namespace couplet::verify {

// Per group: the label of each region over the NBA's propositions (local ones label regions of
// the group's workspace; reading all regions lets a bridge be checked on the region it leaves,
// which may lie outside the workspace of the model it enters) and which propositions are remote.
struct GroupModel {
  const automata::Buchi* nba = nullptr;
  std::vector<bool> in_workspace;  // by global region id
  PropSet local = 0;               // NBA bits that are local propositions
  PropSet remote = 0;
  std::vector<PropSet> region_label;  // by global region id, over NBA bits
  std::vector<int> global_bit;        // NBA bit → bit in the run-wide proposition set
};

// The run-wide propositions (every task's) and each group's model over them.
struct Propositions {
  std::vector<std::string> names;    // run-wide bit → proposition
  std::vector<PropSet> region_bits;  // run-wide bits labelling each region
  std::vector<GroupModel> models;    // by group
};

// `automata[g]` is group g's NBA; throws UserError past 64 propositions.
[[nodiscard]] Propositions propositions(const scenario::Scenario& scenario,
                                        const std::vector<automata::Buchi>& automata);

// The run-wide bits a guard's positive literals need, in model m.
[[nodiscard]] PropSet needed_props(const GroupModel& m, const std::vector<Cube>& guard);

// The set of true propositions between change points: every agent whose process runs
// contributes its region's labels (a broken one too: it still stands there).
class GlobalLabel {
 public:
  GlobalLabel(const std::vector<AgentRun>& agents, const std::vector<PropSet>& region_bits);

  // The first instant of [from, to) (or `from` alone for a zero-length stay) at which `guard` of
  // model m fails at `region`, with the letter that held then.
  [[nodiscard]] std::optional<std::pair<double, PropSet>> guard_failure(
      const GroupModel& m, scenario::RegionId region, double from, double to,
      const std::vector<Cube>& guard) const;

 private:
  [[nodiscard]] std::size_t index_at(double t) const;  // last change point ≤ t

  std::vector<double> times_;      // change points
  std::vector<PropSet> label_at_;  // run-wide bits after all events at each change point
};

}  // namespace couplet::verify
