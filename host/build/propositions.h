// Local and remote propositions of every task (docs/design.md §3.3): local if it labels a
// region of the group's partial workspace, remote if it labels only regions of other groups'
// partial workspaces; one that labels nothing, or a remote one under a negation in NNF, is an
// error naming the formula column.
#pragma once

#include <string>
#include <vector>

#include "host/scenario/scenario.h"

namespace couplet::build {

struct TaskPropositions {
  std::vector<std::string> local;  // in order of first appearance in the task
  std::vector<std::string> remote;
};

// Parses every group's task and classifies its propositions. Throws UserError with the file, the
// JSON path of the task and the column: for a syntax error, a proposition that labels no region,
// or a remote proposition that occurs negatively.
[[nodiscard]] std::vector<TaskPropositions> classify_propositions(
    const scenario::Scenario& scenario);

}  // namespace couplet::build
