// Test support for the union model: scenarios built through the host pipeline, and references
// computed from the host's own types (FTS border edges, products, Büchi automata) and the
// scenario's workspace, independently of the model images the union store reads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "host/build/pipeline.h"
#include "host/scenario/loader.h"
#include "shared/image/reader.h"
#include "shared/model/union_model.h"
#include "tests/shared/planner/support.h"

namespace couplet::testing {

struct Built {
  scenario::Scenario scenario;
  build::BuildResult models;
  std::vector<image::ImageView> images;

  [[nodiscard]] std::size_t group(const std::string& name) const {
    for (std::size_t g = 0; g < scenario.groups.size(); ++g)
      if (scenario.groups[g].name == name) return g;
    throw std::runtime_error("no group " + name);
  }
};

inline std::unique_ptr<Built> build_scenario(scenario::Scenario s) {
  auto b = std::make_unique<Built>();
  b->scenario = std::move(s);
  b->models = build::build_models(b->scenario);
  for (const auto& g : b->models.groups) {
    auto v = image::ImageView::from_bytes(g.image);
    if (!v.ok()) throw std::runtime_error("image does not validate");
    b->images.push_back(*v);
  }
  return b;
}

inline const Built& depot() {
  static const std::unique_ptr<Built> built = build_scenario(
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json"));
  return *built;
}

inline std::unique_ptr<Built> from_text(const std::string& json) {
  return build_scenario(scenario::load_scenario_from_string(json, "test.json", "."));
}

// One edge of the union, as (from, to, weight, τ in global bits; 0 = ordinary).
struct UEdge {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  double weight = 0.0;
  PropSet tau = 0;
};

inline std::vector<UEdge> bridges_of(const model::UnionModel& u) {
  std::vector<UEdge> out;
  const auto& g = u.graph;
  for (std::uint32_t v = 0; v < g.state_count; ++v)
    for (std::uint32_t i = g.begin(v); i < g.end(v); ++i)
      if (u.is_bridge(v, g.targets[i])) {
        const std::uint8_t r = g.requirement[i];
        out.push_back({v, g.targets[i], g.weights[i],
                       r == planner::kNoRequirement ? PropSet{0} : u.requirements[r]});
      }
  std::sort(out.begin(), out.end(), [](const UEdge& a, const UEdge& b) {
    return std::tie(a.from, a.to) < std::tie(b.from, b.to);
  });
  return out;
}

// The labels of workspace region `region` over task `props`, keeping only propositions that
// `known` (the task whose image labels the region) also has: the semantics documented in
// union_model.h for a region of the part being left.
inline PropSet label_over(const scenario::Scenario& s, scenario::RegionId region,
                          const std::vector<std::string>& props,
                          const std::vector<std::string>& known) {
  PropSet out = 0;
  for (const auto& l : s.workspace.regions[region].labels) {
    const auto p = std::find(props.begin(), props.end(), l);
    if (p == props.end()) continue;
    if (std::find(known.begin(), known.end(), l) == known.end()) continue;
    out |= PropSet{1} << (p - props.begin());
  }
  return out;
}

inline PropSet to_global(const Built& b, const std::vector<std::string>& props, PropSet local) {
  PropSet out = 0;
  for (std::size_t p = 0; p < props.size(); ++p)
    if ((local >> p) & 1u) {
      const auto it =
          std::find(b.models.global_props.begin(), b.models.global_props.end(), props[p]);
      out |= PropSet{1} << (it - b.models.global_props.begin());
    }
  return out;
}

// The bridges Algorithm 4 asks for, from the host's types: every bordered pair (FTS border edge
// into the other group's partial workspace, or a shared region) × every state of the part being
// left there × every NBA edge from the entered task's initial state whose guard holds on the
// label being left (possibly with remote propositions), when the entered product has the target.
inline std::vector<UEdge> expected_bridges(const Built& b, std::size_t own, std::size_t inherited,
                                           float couple_weight = 0.0f) {
  const std::uint32_t own_states =
      static_cast<std::uint32_t>(b.models.groups[own].product.state_count());
  std::map<std::pair<std::uint32_t, std::uint32_t>, UEdge> best;
  const auto side = [&](std::size_t from, std::size_t to, std::uint32_t from_offset,
                        std::uint32_t to_offset) {
    const auto& A = b.models.groups[from];
    const auto& B = b.models.groups[to];
    const auto add = [&](std::uint32_t ra, std::uint32_t rb, PropSet label, double w) {
      for (std::uint32_t s = 0; s < A.product.state_count(); ++s) {
        if (A.product.states[s].region != ra) continue;
        for (const auto& be : B.nba.edges[B.nba.initial]) {
          const Requirement r = smallest_requirement(be.guard, label, B.fts.remote);
          if (!r.possible) continue;
          const auto t = B.product.find(rb, be.target);
          if (!t) continue;
          UEdge e{from_offset + s, to_offset + *t,
                  static_cast<double>(static_cast<float>(w)) + (r.props != 0 ? couple_weight : 0.0),
                  r.props != 0 ? to_global(b, B.nba.props, r.props) : PropSet{0}};
          const auto key = std::make_pair(e.from, e.to);
          const auto it = best.find(key);
          if (it == best.end() || e.weight < it->second.weight ||
              (e.weight == it->second.weight && e.tau == 0))
            best[key] = e;
        }
      }
    };
    for (const auto& be : A.fts.border) {
      const auto rb = B.fts.local_index(be.to_global);
      if (!rb) continue;
      add(be.from, *rb, label_over(b.scenario, A.fts.regions[be.from], B.nba.props, A.nba.props),
          be.weight);
    }
    for (std::uint32_t ra = 0; ra < A.fts.regions.size(); ++ra) {
      const auto rb = B.fts.local_index(A.fts.regions[ra]);
      if (!rb) continue;
      double wait = 0.0;
      for (const auto& fe : B.fts.out[*rb])
        if (fe.to == *rb) wait = fe.weight;
      add(ra, *rb, label_over(b.scenario, A.fts.regions[ra], B.nba.props, B.nba.props), wait);
    }
  };
  side(own, inherited, 0, own_states);
  side(inherited, own, own_states, 0);
  std::vector<UEdge> out;
  for (const auto& [k, e] : best) out.push_back(e);
  return out;
}

// The union's graph as a reference-planner graph.
inline planner::testing::TestGraph to_test_graph(const planner::GraphView& g) {
  planner::testing::TestGraph t;
  t.n = g.state_count;
  for (std::uint32_t v = 0; v < g.state_count; ++v)
    for (std::uint32_t i = g.begin(v); i < g.end(v); ++i)
      t.edges.push_back({v, g.targets[i], g.weights[i], g.requirement[i]});
  return t;
}

// min over accepting a of the target part of dist(sources → a) + α·cycle(a), by textbook
// Dijkstra (prefix over the whole union, cycles over the bridge-less products).
inline double reference_union_plan(const model::UnionModel& u, std::uint32_t from, model::Part to,
                                   double alpha) {
  using planner::testing::kInf;
  const auto all = to_test_graph(u.graph);
  const auto products = to_test_graph(u.products);
  std::vector<planner::Source> sources;
  for (const auto s : u.states_at(u.state_region[from])) sources.push_back({s, 0.0});
  const auto dist = planner::testing::reference_dijkstra(all, sources);
  double best = kInf;
  for (const auto a : u.accepting_of(to)) {
    if (dist[a] == kInf) continue;
    const auto back = planner::testing::reference_dijkstra(products, {{a, 0.0}}, true);
    double cycle = kInf;
    for (const auto& e : products.edges)
      if (e.from == a && back[e.to] < kInf) cycle = std::min(cycle, e.weight + back[e.to]);
    if (cycle < kInf) best = std::min(best, dist[a] + alpha * cycle);
  }
  return best;
}

// The edges of one host product, as (from, to) pairs in local ids.
inline std::set<std::pair<std::uint32_t, std::uint32_t>> product_edges(const build::Product& p) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& e : p.edges) out.insert({e.from, e.to});
  return out;
}

// Workspace adjacency: (from, to) pairs one step apart (undirected edges both ways).
inline std::set<std::pair<std::uint32_t, std::uint32_t>> workspace_steps(
    const scenario::Scenario& s) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& e : s.workspace.edges) {
    out.insert({e.from, e.to});
    if (!e.directed) out.insert({e.to, e.from});
  }
  return out;
}

}  // namespace couplet::testing
