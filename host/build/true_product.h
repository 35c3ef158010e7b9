// The true product (docs/design.md §3.4 and §3.11): an agent's NBA read on the actual global label,
// with no couple-edges. The verifier checks executed runs against it; the centralized baseline
// searches it jointly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"
#include "shared/logic/guard.h"

namespace couplet::build {

// Throws std::invalid_argument when `nba` is not a well-formed automaton: no states, an initial
// state or edge target out of range, more than 64 propositions, or a guard bit past its props.
void check_well_formed(const automata::Buchi& nba);

// The NBA may move from q_s to q_t on `label` (over nba.props): the edge exists and its guard
// holds. Throws std::out_of_range for a state the automaton does not have.
[[nodiscard]] bool transition_allowed(const automata::Buchi& nba, std::uint32_t q_s,
                                      std::uint32_t q_t, PropSet label);

// The set of `true_props` that are among `task_props`, as a PropSet over `task_props`. Names of
// other tasks' propositions are ignored: a global label restricted to one task.
[[nodiscard]] PropSet task_label(std::span<const std::string> task_props,
                                 std::span<const std::string> true_props);
[[nodiscard]] PropSet task_label(const automata::Buchi& nba,
                                 std::span<const std::string> true_props);

// The propositions that hold while agents occupy `occupied` (docs/design.md §3.4: a proposition is
// true iff some agent is in a region labelled with it), sorted and without duplicates.
[[nodiscard]] std::vector<std::string> true_propositions(
    const scenario::Workspace& workspace, std::span<const scenario::RegionId> occupied);

// The label of every workspace region over `task_props`, so a global label restricted to a task
// is the OR of the occupied regions' entries.
[[nodiscard]] std::vector<PropSet> region_labels(const scenario::Workspace& workspace,
                                                 std::span<const std::string> task_props);

}  // namespace couplet::build
