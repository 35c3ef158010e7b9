// Seeded random LTL formulas of a given tree size over p0 … p(n-1) and every operator (Spot's
// randltl shape): the same seed gives the same formulas with any standard library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/ltl/formula.h"

namespace couplet::ltl {

// splitmix64: tiny, and fixed by its definition.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>(next() % n); }

 private:
  std::uint64_t s_;
};

// The propositions p0 … p(n-1).
[[nodiscard]] std::vector<std::string> numbered_props(std::size_t n);

// A formula with exactly `size` nodes (before hash-consing and the arena's own n-ary
// flattening; a leaf counts one, a unary operator one plus its operand, a binary one plus both).
[[nodiscard]] Formula random_formula(SplitMix& rng, Arena& arena,
                                     const std::vector<std::string>& props, int size);

// `count` formulas with sizes drawn uniformly from [min_size, max_size], skipping repeats and
// the constants true and false.
[[nodiscard]] std::vector<Formula> random_formulas(std::uint64_t seed, Arena& arena,
                                                   const std::vector<std::string>& props, int count,
                                                   int min_size, int max_size);

}  // namespace couplet::ltl
