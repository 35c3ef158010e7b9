#include "host/build/fts.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::build {

namespace {

using scenario::Scenario;

bool region_has_label(const scenario::Region& region, const std::string& prop) {
  return std::find(region.labels.begin(), region.labels.end(), prop) != region.labels.end();
}

std::string json_path_prefix(const Scenario& scenario) {
  return scenario.path.empty() ? std::string() : scenario.path + ": ";
}

void check_weight(const Scenario& scenario, std::size_t edge_index, double weight) {
  if (std::isfinite(weight) && weight >= 0.0) return;
  throw UserError(json_path_prefix(scenario) + "/workspace/edges/" + std::to_string(edge_index) +
                  ": expected a finite weight >= 0, got " + format_number(weight));
}

}  // namespace

std::string group_context(const Scenario& scenario, std::size_t group) {
  return json_path_prefix(scenario) + "group '" + scenario.groups.at(group).name + "'";
}

std::optional<std::uint32_t> Fts::local_index(RegionId region) const {
  auto it = std::lower_bound(regions.begin(), regions.end(), region);
  if (it == regions.end() || *it != region) return std::nullopt;
  return static_cast<std::uint32_t>(it - regions.begin());
}

std::size_t Fts::edge_count() const {
  std::size_t n = 0;
  for (const auto& o : out) n += o.size();
  return n;
}

Fts build_fts(const Scenario& scenario, std::size_t group_index,
              std::span<const std::string> props) {
  const scenario::Group& group = scenario.groups.at(group_index);
  const scenario::Workspace& ws = scenario.workspace;
  const std::string task_path = "/groups/" + std::to_string(group_index) + "/task";
  if (props.size() > static_cast<std::size_t>(kMaxPropositions))
    throw UserError(json_path_prefix(scenario) + task_path + ": the task has " +
                    std::to_string(props.size()) + " propositions; at most " +
                    std::to_string(kMaxPropositions) + " are supported");
  const double self_loop = scenario.run.self_loop_weight;
  if (!(std::isfinite(self_loop) && self_loop >= 0.0))
    throw UserError(json_path_prefix(scenario) +
                    "/run/self_loop_weight: expected a finite number >= 0, got " +
                    format_number(self_loop));

  Fts fts;
  fts.group = group.name;
  fts.group_index = group_index;
  fts.context = group_context(scenario, group_index);
  fts.couple_weight = scenario.run.couple_weight;
  fts.regions = group.regions;
  std::sort(fts.regions.begin(), fts.regions.end());
  fts.regions.erase(std::unique(fts.regions.begin(), fts.regions.end()), fts.regions.end());
  for (RegionId r : fts.regions)
    if (r >= ws.regions.size())
      throw UserError(json_path_prefix(scenario) + "/groups/" + std::to_string(group_index) +
                      "/workspace: region index " + std::to_string(r) + " is not in the workspace");
  fts.props.assign(props.begin(), props.end());

  // docs/design.md §3.3: local if it labels a region of this partial workspace, remote if only
  // regions of other groups' partial workspaces; a proposition no agent can make true is an error.
  for (std::size_t bit = 0; bit < props.size(); ++bit) {
    const std::string& p = props[bit];
    bool local = false;
    for (RegionId r : fts.regions) local = local || region_has_label(ws.regions[r], p);
    if (local) {
      fts.local |= PropSet{1} << bit;
      continue;
    }
    bool remote = false;
    for (std::size_t g = 0; g < scenario.groups.size() && !remote; ++g) {
      if (g == group_index) continue;
      for (RegionId r : scenario.groups[g].regions)
        if (r < ws.regions.size() && region_has_label(ws.regions[r], p)) remote = true;
    }
    if (remote) {
      fts.remote |= PropSet{1} << bit;
      continue;
    }
    bool anywhere = false;
    for (const auto& region : ws.regions) anywhere = anywhere || region_has_label(region, p);
    throw UserError(json_path_prefix(scenario) + task_path + ": proposition '" + p +
                    "' of group '" + group.name + "' labels " +
                    (anywhere ? "only regions outside every group's partial workspace"
                              : "no region of the workspace") +
                    " (expected a label of some region an agent can reach)");
  }

  fts.labels.assign(fts.regions.size(), 0);
  for (std::size_t i = 0; i < fts.regions.size(); ++i)
    for (std::size_t bit = 0; bit < props.size(); ++bit)
      if (region_has_label(ws.regions[fts.regions[i]], props[bit]))
        fts.labels[i] |= PropSet{1} << bit;

  // Induced subgraph, keeping the lightest of parallel edges; input self-loops are dropped since
  // the waiting loop stands for them.
  std::vector<std::map<std::uint32_t, double>> out(fts.regions.size());
  std::map<std::pair<std::uint32_t, RegionId>, double> border;
  auto add = [&](RegionId from, RegionId to, double weight) {
    if (from == to) return;
    const auto lf = fts.local_index(from);
    if (!lf) return;
    if (const auto lt = fts.local_index(to)) {
      auto [it, fresh] = out[*lf].emplace(*lt, weight);
      if (!fresh) it->second = std::min(it->second, weight);
    } else {
      auto [it, fresh] = border.emplace(std::make_pair(*lf, to), weight);
      if (!fresh) it->second = std::min(it->second, weight);
    }
  };
  for (std::size_t e = 0; e < ws.edges.size(); ++e) {
    const scenario::Edge& edge = ws.edges[e];
    if (edge.from >= ws.regions.size() || edge.to >= ws.regions.size())
      throw UserError(json_path_prefix(scenario) + "/workspace/edges/" + std::to_string(e) +
                      ": refers to a region that is not in the workspace");
    check_weight(scenario, e, edge.weight);
    add(edge.from, edge.to, edge.weight);
    if (!edge.directed) add(edge.to, edge.from, edge.weight);
  }
  fts.out.resize(fts.regions.size());
  for (std::uint32_t i = 0; i < fts.regions.size(); ++i) {
    out[i][i] = self_loop;
    for (const auto& [to, w] : out[i]) fts.out[i].push_back({to, w});
  }
  for (const auto& [key, w] : border) fts.border.push_back({key.first, key.second, w});

  for (std::size_t a = 0; a < group.agents.size(); ++a) {
    const auto start = fts.local_index(group.agents[a].start);
    if (!start)
      throw UserError(json_path_prefix(scenario) + "/groups/" + std::to_string(group_index) +
                      "/agents/" + std::to_string(a) + "/start: agent '" + group.agents[a].id +
                      "' starts outside the partial workspace of group '" + group.name + "'");
    fts.initial.push_back(*start);
  }
  return fts;
}

}  // namespace couplet::build
