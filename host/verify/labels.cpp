#include "host/verify/labels.h"

#include <algorithm>

#include "host/util/error.h"

namespace couplet::verify {
namespace {

using scenario::RegionId;

std::size_t index_of(const std::vector<std::string>& names, const std::string& p) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), p) - names.begin());
}

GroupModel group_model(const scenario::Scenario& sc, std::size_t g, const automata::Buchi& nba,
                       const std::vector<std::string>& names) {
  const std::size_t n_regions = sc.workspace.regions.size();
  GroupModel m;
  m.nba = &nba;
  m.in_workspace.assign(n_regions, false);
  for (RegionId r : sc.groups[g].regions) m.in_workspace[r] = true;
  m.region_label.assign(n_regions, 0);
  for (std::size_t i = 0; i < nba.props.size(); ++i) {
    const std::string& p = nba.props[i];
    m.global_bit.push_back(static_cast<int>(index_of(names, p)));
    bool local = false;
    for (RegionId r = 0; r < n_regions; ++r) {
      const auto& labels = sc.workspace.regions[r].labels;
      if (std::find(labels.begin(), labels.end(), p) == labels.end()) continue;
      m.region_label[r] |= PropSet{1} << i;
      if (m.in_workspace[r]) local = true;
    }
    (local ? m.local : m.remote) |= PropSet{1} << i;
  }
  return m;
}

}  // namespace

Propositions propositions(const scenario::Scenario& sc,
                          const std::vector<automata::Buchi>& automata) {
  Propositions out;
  for (const auto& a : automata)
    for (const auto& p : a.props)
      if (index_of(out.names, p) == out.names.size()) out.names.push_back(p);
  if (out.names.size() > static_cast<std::size_t>(kMaxPropositions))
    throw UserError("verify: the tasks mention more than 64 propositions");
  const std::size_t n_regions = sc.workspace.regions.size();
  out.region_bits.assign(n_regions, 0);
  for (RegionId r = 0; r < n_regions; ++r)
    for (const auto& l : sc.workspace.regions[r].labels) {
      const std::size_t bit = index_of(out.names, l);
      if (bit != out.names.size()) out.region_bits[r] |= PropSet{1} << bit;
    }
  for (std::size_t g = 0; g < sc.groups.size(); ++g)
    out.models.push_back(group_model(sc, g, automata[g], out.names));
  return out;
}

PropSet needed_props(const GroupModel& m, const std::vector<Cube>& guard) {
  PropSet pos = 0;
  for (const Cube& c : guard) pos |= c.pos;
  PropSet out = 0;
  for (std::size_t b = 0; b < m.nba->props.size(); ++b)
    if (pos >> b & 1) out |= PropSet{1} << m.global_bit[b];
  return out;
}

GlobalLabel::GlobalLabel(const std::vector<AgentRun>& agents,
                         const std::vector<PropSet>& region_bits) {
  for (const auto& a : agents)
    for (const auto& o : a.occupancy) times_.push_back(o.t);
  std::sort(times_.begin(), times_.end());
  times_.erase(std::unique(times_.begin(), times_.end()), times_.end());
  label_at_.assign(times_.size(), 0);
  std::vector<std::size_t> cursor(agents.size(), 0);
  std::vector<int> where(agents.size(), kDead);
  for (std::size_t k = 0; k < times_.size(); ++k) {
    PropSet l = 0;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const auto& occ = agents[i].occupancy;
      while (cursor[i] < occ.size() && occ[cursor[i]].t <= times_[k])
        where[i] = occ[cursor[i]++].region;
      if (where[i] != kDead) l |= region_bits[static_cast<std::size_t>(where[i])];
    }
    label_at_[k] = l;
  }
}

std::size_t GlobalLabel::index_at(double t) const {
  auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return it == times_.begin() ? 0 : static_cast<std::size_t>(it - times_.begin()) - 1;
}

std::optional<std::pair<double, PropSet>> GlobalLabel::guard_failure(
    const GroupModel& m, RegionId region, double from, double to,
    const std::vector<Cube>& guard) const {
  const automata::Buchi& nba = *m.nba;
  const std::size_t c0 = index_at(from);
  for (std::size_t c = c0; c < std::max<std::size_t>(times_.size(), 1); ++c) {
    if (c > c0 && times_[c] >= to) break;
    const double at = times_.empty() ? from : std::max(times_[c], from);
    PropSet remote_true = 0;
    for (std::size_t b = 0; b < nba.props.size(); ++b)
      if ((m.remote >> b & 1) && !label_at_.empty() && (label_at_[c] >> m.global_bit[b] & 1))
        remote_true |= PropSet{1} << b;
    const PropSet letter = m.region_label[region] | remote_true;
    if (!guard_holds(guard, letter)) return std::make_pair(at, letter);
    if (from == to) break;
  }
  return std::nullopt;
}

}  // namespace couplet::verify
