#include "host/scenario/analysis.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

#include "host/util/error.h"
#include "shared/core/csr.h"

namespace couplet::scenario {

namespace {

std::vector<char> membership(const Workspace& ws, const std::vector<RegionId>& regions) {
  std::vector<char> in(ws.regions.size(), 0);
  for (RegionId r : regions)
    if (r < in.size()) in[r] = 1;
  return in;
}

}  // namespace

PartialWorkspaceSize partial_workspace_size(const Workspace& ws, const Group& group) {
  const auto in = membership(ws, group.regions);
  PartialWorkspaceSize size;
  size.regions = group.regions.size();
  for (const Edge& e : ws.edges)
    if (e.from != e.to && in[e.from] && in[e.to]) ++size.edges;
  return size;
}

std::vector<RegionId> unreachable_regions(const Workspace& ws, const std::vector<RegionId>& regions,
                                          RegionId from) {
  const auto in = membership(ws, regions);
  const std::size_t n = ws.regions.size();
  // Undirected adjacency of the induced subgraph in CSR form.
  std::vector<std::size_t> start(n + 1, 0);
  const auto for_each_end = [&](const auto& f) {
    for (const Edge& e : ws.edges) {
      if (!in[e.from] || !in[e.to]) continue;
      f(e.from, e.to);
      f(e.to, e.from);
    }
  };
  std::vector<RegionId> adj(2 * ws.edges.size());
  scatter_csr(n, start.data(), for_each_end,
              [&](std::size_t slot, RegionId other) { adj[slot] = other; });
  adj.resize(start[n]);

  std::vector<char> seen(n, 0);
  std::vector<RegionId> stack;
  if (from < n && in[from]) {
    seen[from] = 1;
    stack.push_back(from);
  }
  while (!stack.empty()) {
    const RegionId r = stack.back();
    stack.pop_back();
    for (std::size_t i = start[r]; i < start[r + 1]; ++i) {
      if (!seen[adj[i]]) {
        seen[adj[i]] = 1;
        stack.push_back(adj[i]);
      }
    }
  }
  std::vector<RegionId> out;
  for (RegionId r : regions)
    if (r < n && !seen[r]) out.push_back(r);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<RegionId> unreachable_regions(const Workspace& ws, const Group& group) {
  if (group.agents.empty()) return {};
  return unreachable_regions(ws, group.regions, group.agents.front().start);
}

std::vector<Bordering> bordering(const Scenario& scenario) {
  const Workspace& ws = scenario.workspace;
  const std::size_t g = scenario.groups.size();
  // groups_of[r]: the groups whose partial workspace holds region r, ascending.
  std::vector<std::vector<std::size_t>> groups_of(ws.regions.size());
  for (std::size_t k = 0; k < g; ++k)
    for (RegionId r : scenario.groups[k].regions)
      if (r < groups_of.size()) groups_of[r].push_back(k);

  // Count first: heavily overlapping workspaces could otherwise ask for billions of entries.
  std::uint64_t entries = 0;
  for (const auto& gs : groups_of) entries += gs.size() * (gs.size() - (gs.empty() ? 0 : 1)) / 2;
  for (const Edge& e : ws.edges) {
    if (e.from == e.to || e.from >= groups_of.size() || e.to >= groups_of.size()) continue;
    entries += static_cast<std::uint64_t>(groups_of[e.from].size()) * groups_of[e.to].size();
  }
  if (entries > kMaxBorderingEntries) {
    throw UserError(scenario.path + ": the groups' partial workspaces overlap too much to list " +
                    "their bordering regions (" + std::to_string(entries) + " entries, limit " +
                    std::to_string(kMaxBorderingEntries) + ")");
  }

  std::vector<Bordering> out;
  std::vector<std::size_t> slot(g * g, 0);  // (a, b) → index into out
  for (std::size_t a = 0; a < g; ++a) {
    for (std::size_t b = a + 1; b < g; ++b) {
      slot[a * g + b] = out.size();
      out.push_back({a, b, {}, {}});
    }
  }
  for (RegionId r = 0; r < groups_of.size(); ++r) {
    const auto& gs = groups_of[r];
    for (std::size_t i = 0; i < gs.size(); ++i)
      for (std::size_t j = i + 1; j < gs.size(); ++j)
        out[slot[gs[i] * g + gs[j]]].shared.push_back(r);
  }
  // Every pair (group holding u, group holding v) gets the edge, oriented so that its first
  // region lies in the lower-numbered group; the reverse direction adds nothing new.
  auto add = [&](RegionId u, RegionId v) {
    for (std::size_t a : groups_of[u]) {
      for (std::size_t b : groups_of[v]) {
        if (a < b) out[slot[a * g + b]].pairs.emplace_back(u, v);
        if (b < a) out[slot[b * g + a]].pairs.emplace_back(v, u);
      }
    }
  };
  for (const Edge& e : ws.edges) {
    if (e.from == e.to || e.from >= groups_of.size() || e.to >= groups_of.size()) continue;
    add(e.from, e.to);
  }
  for (auto& b : out) {
    std::sort(b.pairs.begin(), b.pairs.end());
    b.pairs.erase(std::unique(b.pairs.begin(), b.pairs.end()), b.pairs.end());
  }
  return out;
}

}  // namespace couplet::scenario
