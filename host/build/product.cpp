#include "host/build/product.h"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>

#include "host/build/true_product.h"
#include "host/util/error.h"
#include "shared/core/capacity.h"

namespace couplet::build {

namespace {

using automata::Buchi;

constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();

[[noreturn]] void refuse(const std::string& context, const std::string& what, std::size_t needed,
                         const char* unit, std::size_t limit, const char* name) {
  throw UserError(context + ": " + what + " " + std::to_string(needed) + " " + unit +
                  "; the firmware holds at most " + std::to_string(limit) + " (" + name + ")");
}

}  // namespace

std::size_t Product::couple_edge_count() const {
  return static_cast<std::size_t>(std::count_if(
      edges.begin(), edges.end(), [](const ProductEdge& e) { return e.is_couple(); }));
}

std::size_t Product::accepting_count() const {
  return static_cast<std::size_t>(std::count(accepting.begin(), accepting.end(), true));
}

std::optional<std::uint32_t> Product::find(std::uint32_t region, std::uint32_t buchi) const {
  for (std::uint32_t i = 0; i < states.size(); ++i)
    if (states[i].region == region && states[i].buchi == buchi) return i;
  return std::nullopt;
}

Product build_product(const Fts& fts, const Buchi& nba) {
  check_well_formed(nba);
  if (nba.props != fts.props)
    throw std::invalid_argument("build_product: the FTS is labelled over other propositions");
  const std::size_t q_count = nba.state_count();
  std::vector<std::uint32_t> id(fts.region_count() * q_count, kNoSlot);
  Product p;
  auto intern_state = [&](std::uint32_t region, std::uint32_t q) {
    std::uint32_t& slot = id[region * q_count + q];
    if (slot == kNoSlot) {
      slot = static_cast<std::uint32_t>(p.states.size());
      p.states.push_back({region, q});
      p.accepting.push_back(nba.accepting[q]);
    }
    return slot;
  };
  // Q_0^* = Π_0 × Q_0 (Algorithm 1, lines 3–4), one per agent; agents may share a start.
  for (std::uint32_t start : fts.initial) p.starts.push_back(intern_state(start, nba.initial));

  std::map<PropSet, std::size_t> requirement_index;
  std::vector<PropSet> requirements;
  // The queue is p.states itself: states are expanded in discovery order, so edges come out
  // grouped by ascending source.
  for (std::uint32_t s = 0; s < p.states.size(); ++s) {
    const auto [region, q] = p.states[s];
    const PropSet label = fts.labels[region];
    for (const FtsEdge& move : fts.out[region]) {
      for (const automata::BuchiEdge& be : nba.edges[q]) {
        std::uint8_t requirement = planner::kNoRequirement;
        if (!guard_holds(be.guard, label)) {
          const Requirement need = smallest_requirement(be.guard, label, fts.remote);
          if (!need.possible) continue;
          auto [it, fresh] = requirement_index.emplace(need.props, requirements.size());
          if (fresh) requirements.push_back(need.props);
          // Indices past the table are never stored: the build is refused below.
          requirement = static_cast<std::uint8_t>(std::min<std::size_t>(it->second, 0xFE));
        }
        const std::uint32_t t = intern_state(move.to, be.target);
        const double w =
            move.weight +
            (requirement == planner::kNoRequirement ? 0.0 : kCoupleEdgeCost + fts.couple_weight);
        p.edges.push_back({s, t, w, requirement});
      }
    }
  }
  if (requirements.size() > kMaxRequirements)
    refuse(fts.context, "product needs", requirements.size(),
           "distinct couple-edge requirement sets", kMaxRequirements, "kMaxRequirements");
  p.requirements = std::move(requirements);
  return p;
}

void check_firmware_capacity(const scenario::Scenario& scenario, const Fts& fts, const Buchi& nba,
                             const Product& product) {
  const std::string& ctx = fts.context;
  if (fts.region_count() > kMaxRegions)
    refuse(ctx, "partial workspace has", fts.region_count(), "regions", kMaxRegions, "kMaxRegions");
  const std::size_t fts_edges = fts.edge_count() + fts.border.size();
  if (fts_edges > kMaxFtsEdges)
    refuse(ctx, "FTS has", fts_edges, "edges (self-loops and border edges included)", kMaxFtsEdges,
           "kMaxFtsEdges");
  if (nba.props.size() > static_cast<std::size_t>(kMaxPropositions))
    refuse(ctx, "task has", nba.props.size(), "propositions",
           static_cast<std::size_t>(kMaxPropositions), "kMaxPropositions");
  if (nba.state_count() > kMaxBuchiStates)
    refuse(ctx, "Büchi automaton has", nba.state_count(), "states", kMaxBuchiStates,
           "kMaxBuchiStates");
  if (nba.edge_count() > kMaxBuchiEdges)
    refuse(ctx, "Büchi automaton has", nba.edge_count(), "edges", kMaxBuchiEdges, "kMaxBuchiEdges");
  std::size_t cubes = 0;
  for (const auto& out : nba.edges)
    for (const auto& e : out) cubes += e.guard.size();
  if (cubes > kMaxCubes)
    refuse(ctx, "Büchi automaton has", cubes, "guard cubes", kMaxCubes, "kMaxCubes");
  if (product.state_count() > kMaxProductStates)
    refuse(ctx, "product has", product.state_count(), "states", kMaxProductStates,
           "kMaxProductStates");
  if (product.edge_count() > kMaxProductEdges)
    refuse(ctx, "product has", product.edge_count(), "edges", kMaxProductEdges, "kMaxProductEdges");
  if (product.requirements.size() > kMaxRequirements)
    refuse(ctx, "product has", product.requirements.size(), "couple-edge requirement sets",
           kMaxRequirements, "kMaxRequirements");
  const std::size_t agents = scenario.agent_count();
  if (agents > kMaxAgents)
    refuse(scenario.path.empty() ? std::string("scenario") : scenario.path, "the deployment has",
           agents, "agents", kMaxAgents, "kMaxAgents");
}

std::vector<std::string> global_propositions(std::span<const Buchi> per_group) {
  std::vector<std::string> all;
  for (const Buchi& nba : per_group) all.insert(all.end(), nba.props.begin(), nba.props.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

std::uint32_t agent_index(const scenario::Scenario& scenario, std::size_t group,
                          std::size_t agent) {
  std::size_t index = 0;
  for (std::size_t g = 0; g < group; ++g) index += scenario.groups.at(g).agents.size();
  if (agent >= scenario.groups.at(group).agents.size())
    throw std::out_of_range("agent_index: no such agent");
  return static_cast<std::uint32_t>(index + agent);
}

image::ModelData to_model_data(const scenario::Scenario& scenario, std::size_t group,
                               const Buchi& nba, const Product& product,
                               std::span<const std::string> global_props) {
  const scenario::Group& g = scenario.groups.at(group);
  const Fts fts = build_fts(scenario, group, nba.props);
  check_firmware_capacity(scenario, fts, nba, product);
  // Global ids are one byte in the image.
  if (global_props.size() > 256)
    refuse(scenario.path.empty() ? std::string("scenario") : scenario.path,
           "the deployment's tasks have", global_props.size(), "distinct propositions", 256,
           "one-byte global proposition ids");
  bool consistent = product.starts.size() == g.agents.size();
  for (const ProductState& s : product.states)
    consistent = consistent && s.region < fts.region_count() && s.buchi < nba.state_count();
  if (!consistent)
    throw std::invalid_argument("to_model_data: the product was built for another group");

  image::ModelData m;
  m.group = g.name;
  m.group_index = static_cast<std::uint32_t>(group);
  m.speed = static_cast<float>(g.speed);
  m.importance = g.importance;
  m.task = g.task;

  m.props = nba.props;
  for (const std::string& p : nba.props) {
    auto it = std::lower_bound(global_props.begin(), global_props.end(), p);
    if (it == global_props.end() || *it != p)
      throw std::invalid_argument("to_model_data: proposition '" + p +
                                  "' is missing from the global proposition table");
    m.prop_global.push_back(static_cast<std::uint8_t>(it - global_props.begin()));
  }
  m.remote = fts.remote;

  for (std::size_t i = 0; i < fts.region_count(); ++i) {
    const scenario::Region& r = scenario.workspace.regions[fts.regions[i]];
    m.regions.push_back({r.id, fts.regions[i], static_cast<float>(r.pos.x()),
                         static_cast<float>(r.pos.y()), fts.labels[i]});
  }
  for (std::uint32_t from = 0; from < fts.out.size(); ++from)
    for (const FtsEdge& e : fts.out[from])
      m.fts_edges.push_back({from, e.to, static_cast<float>(e.weight)});
  for (const BorderEdge& e : fts.border)
    m.border_edges.push_back({e.from, e.to_global, static_cast<float>(e.weight)});

  m.buchi_states = static_cast<std::uint32_t>(nba.state_count());
  m.buchi_initial = nba.initial;
  m.buchi_accepting = nba.accepting;
  for (std::uint32_t q = 0; q < nba.edges.size(); ++q)
    for (const auto& e : nba.edges[q]) m.buchi_edges.push_back({q, e.target, e.guard});

  for (const ProductState& s : product.states) m.states.push_back({s.region, s.buchi});
  m.accepting = product.accepting;
  for (const ProductEdge& e : product.edges)
    m.edges.push_back({e.from, e.to, static_cast<float>(e.weight), e.requirement});
  m.requirements = product.requirements;

  for (std::size_t a = 0; a < g.agents.size(); ++a)
    m.starts.push_back({g.agents[a].id, agent_index(scenario, group, a), product.starts[a]});
  return m;
}

}  // namespace couplet::build
