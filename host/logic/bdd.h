// Reduced ordered binary decision diagrams over up to 64 propositions (variable i = bit i of a
// PropSet): the exact representation of guards that automaton reductions compare and combine.
// One manager per task; nodes are never freed before the manager is.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "shared/logic/guard.h"

namespace couplet::logic {

using Bdd = std::uint32_t;
inline constexpr Bdd kBddFalse = 0;
inline constexpr Bdd kBddTrue = 1;

class BddManager {
 public:
  explicit BddManager(int num_vars);

  [[nodiscard]] int num_vars() const { return num_vars_; }
  Bdd var(int v) { return make(v, kBddFalse, kBddTrue); }
  Bdd nvar(int v) { return make(v, kBddTrue, kBddFalse); }

  Bdd bdd_and(Bdd a, Bdd b);
  Bdd bdd_or(Bdd a, Bdd b);
  Bdd bdd_not(Bdd a);
  Bdd bdd_and_not(Bdd a, Bdd b) { return bdd_and(a, bdd_not(b)); }
  // a implies b.
  bool implies(Bdd a, Bdd b);

  Bdd cube(const Cube& c);
  Bdd guard(std::span<const Cube> cubes);
  // An irredundant disjunction of prime cubes equal to f (Minato-Morreale). A function monotone
  // in a variable never gets that variable negated.
  std::vector<Cube> cover(Bdd f);

  // The least function above f that is monotone (positive) in every variable of `vars`.
  Bdd monotone_closure(Bdd f, PropSet vars);
  bool eval(Bdd f, PropSet letter) const;
  [[nodiscard]] std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    int var;
    Bdd lo, hi;
  };
  enum class OpCode : std::uint32_t { kAnd = 1, kOr, kNot, kImplies };
  struct CacheEntry {
    std::uint32_t op = 0;
    Bdd a = 0, b = 0, r = 0;
  };
  static constexpr std::size_t kCacheSize = 1u << 16;

  Bdd make(int v, Bdd lo, Bdd hi);
  [[nodiscard]] int top(Bdd f) const { return nodes_[f].var; }
  bool cache_get(OpCode op, Bdd a, Bdd b, Bdd& r) const;
  void cache_put(OpCode op, Bdd a, Bdd b, Bdd r);
  Bdd isop(Bdd lower, Bdd upper, std::vector<Cube>& out);

  int num_vars_;
  std::vector<Node> nodes_;
  std::unordered_map<std::uint64_t, Bdd> unique_;
  std::vector<CacheEntry> cache_;
};

}  // namespace couplet::logic
