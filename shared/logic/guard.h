// Proposition sets and Büchi guards: a set of up to 64 propositions is one bitmask; a cube is a
// conjunction of literals (must-be-true and must-be-false masks); a guard is a disjunction of
// cubes.
#pragma once

#include <bit>
#include <cstdint>
#include <span>

namespace couplet {

using PropSet = std::uint64_t;
inline constexpr int kMaxPropositions = 64;

struct Cube {
  PropSet pos = 0;  // propositions that must be true
  PropSet neg = 0;  // propositions that must be false

  [[nodiscard]] constexpr bool holds(PropSet label) const {
    return (label & pos) == pos && (label & neg) == 0;
  }
  [[nodiscard]] constexpr bool is_false() const { return (pos & neg) != 0; }
  [[nodiscard]] constexpr bool is_true() const { return pos == 0 && neg == 0; }
  // This cube implies `o` (every letter satisfying this satisfies o).
  [[nodiscard]] constexpr bool implies(const Cube& o) const {
    return (o.pos & ~pos) == 0 && (o.neg & ~neg) == 0;
  }
  [[nodiscard]] constexpr Cube operator&(const Cube& o) const { return {pos | o.pos, neg | o.neg}; }
  constexpr bool operator==(const Cube&) const = default;
};

// True when some cube of the disjunction holds on `label`.
[[nodiscard]] constexpr bool guard_holds(std::span<const Cube> guard, PropSet label) {
  for (const Cube& c : guard)
    if (c.holds(label)) return true;
  return false;
}

// The smallest set R of propositions from `remote` such that some cube holds on label ∪ R, or
// nothing when no such R exists. Ties (equal size) go to the cube listed first, so the answer is
// deterministic. Cubes needing a remote proposition to be false never count (remote propositions
// occur only positively, docs/design.md §3.3).
struct Requirement {
  bool possible = false;
  PropSet props = 0;
};
[[nodiscard]] constexpr Requirement smallest_requirement(std::span<const Cube> guard, PropSet label,
                                                         PropSet remote) {
  Requirement best;
  int best_count = 65;
  for (const Cube& c : guard) {
    if (c.is_false()) continue;
    if ((c.neg & label) != 0) continue;      // a local literal fails
    const PropSet missing = c.pos & ~label;  // what the label does not give
    if ((missing & ~remote) != 0) continue;  // a local proposition is missing
    const int n = std::popcount(missing);
    if (n < best_count) {
      best_count = n;
      best = {true, missing};
    }
  }
  return best;
}

}  // namespace couplet
