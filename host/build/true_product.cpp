#include "host/build/true_product.h"

#include <algorithm>
#include <stdexcept>

namespace couplet::build {

void check_well_formed(const automata::Buchi& nba) {
  const std::size_t n = nba.state_count();
  if (n == 0) throw std::invalid_argument("Büchi automaton has no states");
  if (nba.edges.size() != n)
    throw std::invalid_argument("Büchi automaton: edge lists and acceptance flags disagree");
  if (nba.initial >= n) throw std::invalid_argument("Büchi automaton: initial state out of range");
  if (nba.props.size() > static_cast<std::size_t>(kMaxPropositions))
    throw std::invalid_argument("Büchi automaton: more than 64 propositions");
  const PropSet known = nba.props.size() == 64 ? ~PropSet{0} : (PropSet{1} << nba.props.size()) - 1;
  for (const auto& out : nba.edges)
    for (const auto& e : out) {
      if (e.target >= n) throw std::invalid_argument("Büchi automaton: edge target out of range");
      for (const Cube& c : e.guard)
        if (((c.pos | c.neg) & ~known) != 0)
          throw std::invalid_argument("Büchi automaton: guard refers to an unknown proposition");
    }
}

bool transition_allowed(const automata::Buchi& nba, std::uint32_t q_s, std::uint32_t q_t,
                        PropSet label) {
  if (q_s >= nba.edges.size() || q_t >= nba.state_count())
    throw std::out_of_range("transition_allowed: no such Büchi state");
  for (const automata::BuchiEdge& e : nba.edges[q_s])
    if (e.target == q_t && guard_holds(e.guard, label)) return true;
  return false;
}

PropSet task_label(std::span<const std::string> task_props,
                   std::span<const std::string> true_props) {
  PropSet label = 0;
  for (std::size_t bit = 0; bit < task_props.size() && bit < 64; ++bit)
    if (std::find(true_props.begin(), true_props.end(), task_props[bit]) != true_props.end())
      label |= PropSet{1} << bit;
  return label;
}

PropSet task_label(const automata::Buchi& nba, std::span<const std::string> true_props) {
  return task_label(nba.props, true_props);
}

std::vector<std::string> true_propositions(const scenario::Workspace& workspace,
                                           std::span<const scenario::RegionId> occupied) {
  std::vector<std::string> props;
  for (scenario::RegionId r : occupied) {
    const auto& labels = workspace.regions.at(r).labels;
    props.insert(props.end(), labels.begin(), labels.end());
  }
  std::sort(props.begin(), props.end());
  props.erase(std::unique(props.begin(), props.end()), props.end());
  return props;
}

std::vector<PropSet> region_labels(const scenario::Workspace& workspace,
                                   std::span<const std::string> task_props) {
  std::vector<PropSet> labels;
  labels.reserve(workspace.regions.size());
  for (const auto& region : workspace.regions)
    labels.push_back(task_label(task_props, region.labels));
  return labels;
}

}  // namespace couplet::build
