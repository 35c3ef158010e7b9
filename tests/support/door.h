// Test fixture: a tiny coupled deployment built by hand, without the host's build pipeline.
// One collector walks p – d – n and back forever and may only cross the door d while both
// switches o and o2 are held; two helpers park at x and y next to the switches. The products are
// built here by a plain breadth-first search (Algorithm 1), the images with write_image and the
// binaries with write_agents.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "host/automata/buchi.h"
#include "host/deploy/agents.h"
#include "host/deploy/deploy.h"
#include "host/deploy/record_writer.h"
#include "host/image/image_writer.h"
#include "host/image/model_data.h"
#include "host/scenario/scenario.h"
#include "shared/logic/guard.h"
#include "shared/wire/frame.h"

namespace couplet::testing {

struct DoorDeployment {
  scenario::Scenario scenario;
  std::vector<automata::Buchi> nbas;  // per group
  std::vector<image::ModelData> models;
  std::vector<deploy::RecordInput> records;
  std::vector<deploy::AgentBinary> binaries;
};

// Regions: 0 p, 1 d (door), 2 n, 3 o (switch), 4 o2 (switch), 5 x, 6 y.
inline scenario::Scenario door_scenario() {
  scenario::Scenario s;
  s.name = "door";
  const char* ids[] = {"p", "d", "n", "o", "o2", "x", "y"};
  const double xs[] = {0, 1, 2, 1, 1.5, 0, 2.5};
  const double ys[] = {0, 0, 0, 1, 1, 1, 1};
  for (int i = 0; i < 7; ++i) {
    scenario::Region r;
    r.id = ids[i];
    r.pos = {xs[i], ys[i]};
    s.workspace.index[r.id] = static_cast<scenario::RegionId>(i);
    s.workspace.regions.push_back(r);
  }
  s.workspace.regions[0].labels = {"p"};
  s.workspace.regions[1].labels = {"d"};
  s.workspace.regions[2].labels = {"n"};
  s.workspace.regions[3].labels = {"o"};
  s.workspace.regions[4].labels = {"o2"};
  s.workspace.edges = {
      {0, 1, 1.0, false}, {1, 2, 1.0, false}, {3, 5, 1.0, false}, {4, 6, 1.0, false}};
  s.groups = {
      {"collectors",
       {0, 1, 2},
       "[]<> n && []<> p && [](d -> (o && o2))",
       1.0,
       3,
       {},
       {{"c1", 0}},
       "",
       "",
       std::nullopt},
      {"belt_t", {3, 5}, "true", 1.0, 1, {}, {{"b1", 5}}, "", "", std::nullopt},
      {"belt_m", {4, 6}, "true", 1.0, 1, {}, {{"m1", 6}}, "", "", std::nullopt},
  };
  s.run.tick = 0.5;
  s.run.horizon = 30.0;
  s.run.ultimate_time = 4.0;  // a helper walking back declines; the re-send comes soon
  return s;
}

// q0 seeks n, q1 seeks p, q2 (accepting) has just left p; every step out of d needs o and o2.
// Props: d=0, o=1, o2=2, n=3, p=4.
inline automata::Buchi door_nba() {
  constexpr PropSet d = 1, o = 2, o2 = 4, n = 8, p = 16;
  const auto safe_and = [&](PropSet pos, PropSet neg) {
    return std::vector<Cube>{Cube{pos, neg | d}, Cube{pos | o | o2, neg}};
  };
  automata::Buchi b;
  b.props = {"d", "o", "o2", "n", "p"};
  b.initial = 0;
  b.accepting = {false, false, true};
  b.edges = {{{1, safe_and(n, 0)}, {0, safe_and(0, n)}},
             {{2, safe_and(p, 0)}, {1, safe_and(0, p)}},
             {{1, safe_and(n, 0)}, {0, safe_and(0, n)}}};
  return b;
}

inline automata::Buchi always_true() {
  automata::Buchi b;
  b.initial = 0;
  b.accepting = {true};
  b.edges = {{{0, {Cube{}}}}};
  return b;
}

// Algorithm 1 by breadth-first search from the agents' start states.
inline image::ModelData build_model(const scenario::Scenario& s, std::size_t g,
                                    const automata::Buchi& nba,
                                    const std::vector<std::string>& global_props,
                                    const std::map<std::string, std::uint32_t>& agent_index) {
  const scenario::Group& grp = s.groups[g];
  image::ModelData m;
  m.group = grp.name;
  m.group_index = static_cast<std::uint32_t>(g);
  m.speed = static_cast<float>(grp.speed);
  m.importance = grp.importance;
  m.task = grp.task;
  m.props = nba.props;  // the NBA's bits first, so its cubes keep their meaning
  std::map<scenario::RegionId, std::uint32_t> local;
  for (scenario::RegionId r : grp.regions) {
    local[r] = static_cast<std::uint32_t>(m.regions.size());
    for (const auto& l : s.workspace.regions[r].labels)
      if (std::find(m.props.begin(), m.props.end(), l) == m.props.end()) m.props.push_back(l);
    image::RegionData rd;
    rd.name = s.workspace.regions[r].id;
    rd.global_id = r;
    rd.x = static_cast<float>(s.workspace.regions[r].pos.x());
    rd.y = static_cast<float>(s.workspace.regions[r].pos.y());
    m.regions.push_back(rd);
  }
  for (const auto& name : m.props) {
    const auto it = std::find(global_props.begin(), global_props.end(), name);
    m.prop_global.push_back(static_cast<std::uint8_t>(it - global_props.begin()));
  }
  PropSet local_props = 0;
  for (auto& rd : m.regions)
    for (const auto& l : s.workspace.regions[rd.global_id].labels) {
      const auto bit = std::find(m.props.begin(), m.props.end(), l) - m.props.begin();
      rd.labels |= PropSet{1} << bit;
      local_props |= PropSet{1} << bit;
    }
  m.remote =
      ((m.props.size() >= 64) ? ~PropSet{0} : ((PropSet{1} << m.props.size()) - 1)) & ~local_props;
  m.workspace_regions = static_cast<std::uint32_t>(s.workspace.regions.size());
  for (std::uint32_t r = 0; r < m.regions.size(); ++r) m.fts_edges.push_back({r, r, 0.0f});
  for (const auto& e : s.workspace.edges) {
    if (!local.count(e.from) || !local.count(e.to)) continue;
    const auto w = static_cast<float>(e.weight);
    m.fts_edges.push_back({local[e.from], local[e.to], w});
    if (!e.directed) m.fts_edges.push_back({local[e.to], local[e.from], w});
  }
  m.buchi_states = static_cast<std::uint32_t>(nba.state_count());
  m.buchi_initial = nba.initial;
  m.buchi_accepting = nba.accepting;
  for (std::uint32_t q = 0; q < nba.edges.size(); ++q)
    for (const auto& e : nba.edges[q]) m.buchi_edges.push_back({q, e.target, e.guard});

  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> id;
  std::deque<std::pair<std::uint32_t, std::uint32_t>> todo;
  const auto state = [&](std::uint32_t r, std::uint32_t q) {
    auto [it, fresh] =
        id.emplace(std::make_pair(r, q), static_cast<std::uint32_t>(m.states.size()));
    if (fresh) {
      m.states.push_back({r, q});
      m.accepting.push_back(nba.accepting[q]);
      todo.emplace_back(r, q);
    }
    return it->second;
  };
  for (const auto& a : grp.agents)
    m.starts.push_back({a.id, agent_index.at(a.id), state(local[a.start], nba.initial)});
  while (!todo.empty()) {
    const auto [r, q] = todo.front();
    todo.pop_front();
    const std::uint32_t from = id[{r, q}];
    const PropSet label = m.regions[r].labels;
    for (const auto& be : nba.edges[q]) {
      const Requirement req = smallest_requirement(be.guard, label, m.remote);
      if (!req.possible) continue;
      std::uint8_t ri = 0xFF;
      if (req.props != 0) {
        auto it = std::find(m.requirements.begin(), m.requirements.end(), req.props);
        if (it == m.requirements.end()) it = m.requirements.insert(m.requirements.end(), req.props);
        ri = static_cast<std::uint8_t>(it - m.requirements.begin());
      }
      for (const auto& fe : m.fts_edges)
        if (fe.from == r) {
          const std::uint32_t to = state(fe.to, be.target);
          m.edges.push_back({from, to, fe.weight, ri});
        }
    }
  }
  return m;
}

// Builds the three models and writes one binary per agent into `dir`.
inline DoorDeployment make_door_deployment(const std::string& dir) {
  DoorDeployment out;
  out.scenario = door_scenario();
  const scenario::Scenario& s = out.scenario;
  out.nbas = {door_nba(), always_true(), always_true()};
  const std::vector<std::string> global_props = {"d", "o", "o2", "n", "p"};
  std::map<std::string, std::uint32_t> agent_index;
  std::vector<deploy::PeerInput> peers;
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (const auto& a : s.groups[g].agents) {
      agent_index[a.id] = static_cast<std::uint32_t>(peers.size());
      peers.push_back({a.id,
                       "127.0.0.1",
                       static_cast<std::uint16_t>(40000 + peers.size()),
                       static_cast<std::uint8_t>(g),
                       {},
                       false});
    }
  std::vector<std::vector<std::uint8_t>> images;
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    out.models.push_back(build_model(s, g, out.nbas[g], global_props, agent_index));
    images.push_back(image::write_image(out.models.back()));
  }
  std::vector<deploy::PropInput> props;
  for (const auto& p : global_props) {
    std::uint64_t providers = 0;
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      for (auto r : s.groups[g].regions)
        for (const auto& l : s.workspace.regions[r].labels)
          if (l == p) providers |= std::uint64_t{1} << g;
    props.push_back({p, providers});
  }
  const deploy::DeploymentKeys keys = deploy::generate_keys(peers.size());
  for (std::size_t a = 0; a < peers.size(); ++a) {
    deploy::RecordInput in;
    in.agent_index = static_cast<std::uint16_t>(a);
    in.control_host = "127.0.0.1";
    in.control_port = 39999;
    in.horizon = static_cast<float>(s.run.horizon);
    in.ultimate_time = static_cast<float>(s.run.ultimate_time);
    in.suffix_weight = static_cast<float>(s.run.suffix_weight);
    in.help_weight = static_cast<float>(s.run.help_weight);
    in.tick = static_cast<float>(s.run.tick);
    in.peers = peers;
    in.props = props;
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      in.groups.push_back({s.groups[g].name, static_cast<float>(s.groups[g].speed),
                           s.groups[g].importance, 0, static_cast<std::uint32_t>(g)});
    in.images = images;
    out.records.push_back(in);
  }
  deploy::assign_keys(out.records, keys);
  out.binaries = deploy::write_agents(dir, COUPLET_AGENT, out.records);
  (void)deploy::write_host_key(dir, keys.host);
  return out;
}

}  // namespace couplet::testing
