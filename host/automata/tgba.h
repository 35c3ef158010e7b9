// The working form of an automaton inside the translator: guards as BDDs, generalized Büchi
// acceptance on transitions (Inf of every set). A state-based automaton is the special case with
// one set whose mark every edge of an accepting state carries (state_based = true); reductions
// keep that invariant.
#pragma once

#include <cstdint>
#include <vector>

#include "host/automata/buchi.h"
#include "host/logic/bdd.h"

namespace couplet::automata {

using Marks = std::uint64_t;  // acceptance sets, bit i = set i
inline constexpr int kMaxAcceptanceSets = 64;

struct TEdge {
  std::uint32_t dst = 0;
  logic::Bdd guard = logic::kBddFalse;
  Marks marks = 0;
};

struct Tgba {
  logic::BddManager* bdd = nullptr;
  std::uint32_t initial = 0;
  int num_sets = 0;
  bool state_based = false;
  std::vector<bool> accepting;  // state_based only
  std::vector<std::vector<TEdge>> out;

  [[nodiscard]] std::size_t state_count() const { return out.size(); }
  [[nodiscard]] std::size_t edge_count() const {
    std::size_t n = 0;
    for (const auto& o : out) n += o.size();
    return n;
  }
  [[nodiscard]] Marks all_sets() const {
    return num_sets >= 64 ? ~Marks{0} : (Marks{1} << num_sets) - 1;
  }
};

// Converts a state-based working automaton to the result type: states renumbered breadth-first
// from the initial state (which becomes 0), one edge per target, guards as irredundant covers.
[[nodiscard]] Buchi to_buchi(const Tgba& a, std::vector<std::string> props);
// The reverse, for reductions and checks on a Buchi (e.g. one read from HOA).
[[nodiscard]] Tgba from_buchi(const Buchi& b, logic::BddManager& bdd);

}  // namespace couplet::automata
