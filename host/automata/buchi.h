// The nondeterministic Büchi automaton every task is translated to: state-based acceptance,
// one initial state, guards as disjunctions of cubes over the automaton's own proposition list.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shared/logic/guard.h"

namespace couplet::automata {

struct BuchiEdge {
  std::uint32_t target = 0;
  std::vector<Cube> guard;  // disjunction; bit i of a cube refers to Buchi::props[i]
};

struct Buchi {
  std::vector<std::string> props;  // proposition names, index = bit position
  std::uint32_t initial = 0;
  std::vector<bool> accepting;                // one flag per state
  std::vector<std::vector<BuchiEdge>> edges;  // outgoing edges per state, at most one per target

  [[nodiscard]] std::size_t state_count() const { return accepting.size(); }
  [[nodiscard]] std::size_t edge_count() const {
    std::size_t n = 0;
    for (const auto& out : edges) n += out.size();
    return n;
  }
  [[nodiscard]] std::size_t accepting_count() const {
    std::size_t n = 0;
    for (bool a : accepting) n += a ? 1 : 0;
    return n;
  }
};

}  // namespace couplet::automata
