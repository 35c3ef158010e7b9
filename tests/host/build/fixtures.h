// Scenarios and Büchi automata built by hand for the build tests, so they depend on neither the
// scenario loader nor the LTL translator.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"

namespace couplet::testing {

// "r" and 3 give "r3". (Spelt out: GCC 12 warns falsely on "literal" + std::to_string(i).)
inline std::string numbered(const std::string& prefix, int i) {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

class ScenarioBuilder {
 public:
  ScenarioBuilder& region(const std::string& id, double x, double y,
                          std::vector<std::string> labels = {}) {
    scenario::Region r;
    r.id = id;
    r.pos = {x, y};
    r.labels = std::move(labels);
    s_.workspace.index[id] = static_cast<scenario::RegionId>(s_.workspace.regions.size());
    s_.workspace.regions.push_back(std::move(r));
    return *this;
  }
  ScenarioBuilder& edge(const std::string& from, const std::string& to, double weight,
                        bool directed = false) {
    s_.workspace.edges.push_back({id(from), id(to), weight, directed});
    return *this;
  }
  ScenarioBuilder& group(const std::string& name, const std::vector<std::string>& regions,
                         const std::string& task,
                         std::vector<std::pair<std::string, std::string>> agents) {
    scenario::Group g;
    g.name = name;
    for (const auto& r : regions) g.regions.push_back(id(r));
    std::sort(g.regions.begin(), g.regions.end());
    g.task = task;
    for (const auto& [agent, start] : agents) g.agents.push_back({agent, id(start)});
    s_.groups.push_back(std::move(g));
    return *this;
  }
  ScenarioBuilder& self_loop_weight(double w) {
    s_.run.self_loop_weight = w;
    return *this;
  }
  ScenarioBuilder& suffix_weight(double a) {
    s_.run.suffix_weight = a;
    return *this;
  }
  ScenarioBuilder& path(const std::string& p) {
    s_.path = p;
    return *this;
  }
  [[nodiscard]] scenario::Scenario build() const { return s_; }
  [[nodiscard]] scenario::RegionId id(const std::string& name) const {
    return s_.workspace.index.at(name);
  }

 private:
  scenario::Scenario s_;
};

// A cube from literal names over `props`: "a" must be true, "!a" must be false.
inline Cube cube(const std::vector<std::string>& props, std::initializer_list<std::string> lits) {
  Cube c;
  for (std::string lit : lits) {
    const bool neg = !lit.empty() && lit[0] == '!';
    if (neg) lit = lit.substr(1);
    const auto it = std::find(props.begin(), props.end(), lit);
    if (it == props.end()) throw std::invalid_argument("cube: unknown proposition " + lit);
    const PropSet bit = PropSet{1} << (it - props.begin());
    (neg ? c.neg : c.pos) |= bit;
  }
  return c;
}

class BuchiBuilder {
 public:
  BuchiBuilder(std::vector<std::string> props, std::size_t states, std::uint32_t initial) {
    b_.props = std::move(props);
    b_.initial = initial;
    b_.accepting.assign(states, false);
    b_.edges.resize(states);
  }
  BuchiBuilder& accepting(std::uint32_t q) {
    b_.accepting[q] = true;
    return *this;
  }
  // Adds an edge; each inner list is one cube (an empty list is the true cube).
  BuchiBuilder& edge(std::uint32_t from, std::uint32_t to,
                     std::initializer_list<std::initializer_list<std::string>> cubes) {
    automata::BuchiEdge e;
    e.target = to;
    for (const auto& c : cubes) e.guard.push_back(cube(b_.props, c));
    b_.edges[from].push_back(std::move(e));
    return *this;
  }
  [[nodiscard]] automata::Buchi build() const { return b_; }

 private:
  automata::Buchi b_;
};

// The NBA of [](!d U (o && o2)) = G(o ∧ o2 ∨ ¬d) ∧ GF(o ∧ o2): q0 "the switches were just both
// held" (accepting), q1 "waiting for them" (initial). Props: d, o, o2.
inline automata::Buchi door_nba() {
  return BuchiBuilder({"d", "o", "o2"}, 2, 1)
      .accepting(0)
      .edge(0, 0, {{"o", "o2"}})
      .edge(0, 1, {{"!d"}})
      .edge(1, 0, {{"o", "o2"}})
      .edge(1, 1, {{"!d"}})
      .build();
}

// GF p over props {p}: q1 accepting after p, q0 otherwise (deterministic).
inline automata::Buchi infinitely_often(const std::string& p) {
  return BuchiBuilder({p}, 2, 0)
      .accepting(1)
      .edge(0, 1, {{p}})
      .edge(0, 0, {{"!" + p}})
      .edge(1, 1, {{p}})
      .edge(1, 0, {{"!" + p}})
      .build();
}

}  // namespace couplet::testing
