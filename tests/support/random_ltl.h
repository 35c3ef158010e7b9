// Deterministic random formulas and lasso words for the differential tests (a hand-rolled
// generator, so that a seed gives the same cases with any standard library).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/ltl/evaluate.h"
#include "host/ltl/formula.h"
#include "host/ltl/random.h"

namespace couplet::testing {

// Concatenation by appending (GCC 12 misreports `"literal" + std::string` under -Wrestrict).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

// The generator of host/ltl/random.h, seeded as these tests always were.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : m_(seed * 0x9e3779b97f4a7c15ull + 1) {}
  std::uint64_t next() { return m_.next(); }
  std::uint32_t below(std::uint32_t n) { return m_.below(n); }

 private:
  ltl::SplitMix m_;
};

// Every operator of the syntax, leaves with probability 1/4 above depth 0.
inline ltl::Formula random_formula(Rng& rng, ltl::Arena& a, const std::vector<std::string>& props,
                                   int depth) {
  using ltl::Op;
  if (depth == 0 || rng.below(4) == 0) {
    const std::uint32_t r = rng.below(20);
    if (r == 0) return a.tt();
    if (r == 1) return a.ff();
    return a.ap(props[rng.below(static_cast<std::uint32_t>(props.size()))]);
  }
  static const Op kOps[] = {Op::kNot,     Op::kNext,      Op::kFinally,       Op::kGlobally,
                            Op::kAnd,     Op::kOr,        Op::kAnd,           Op::kOr,
                            Op::kImplies, Op::kEquiv,     Op::kXor,           Op::kUntil,
                            Op::kRelease, Op::kWeakUntil, Op::kStrongRelease, Op::kUntil};
  const Op op = kOps[rng.below(sizeof kOps / sizeof kOps[0])];
  const ltl::Formula x = random_formula(rng, a, props, depth - 1);
  if (ltl::is_unary(op)) return a.make_unary(op, x);
  const ltl::Formula y = random_formula(rng, a, props, depth - 1);
  if (op == Op::kAnd) return a.make_and(x, y);
  if (op == Op::kOr) return a.make_or(x, y);
  return a.make_binary(op, x, y);
}

inline ltl::LassoWord random_word(Rng& rng, std::size_t props) {
  ltl::LassoWord w;
  const std::uint32_t letters = 1u << props;
  const std::uint32_t m = rng.below(5), n = 1 + rng.below(4);
  for (std::uint32_t i = 0; i < m; ++i) w.prefix.push_back(rng.below(letters));
  for (std::uint32_t i = 0; i < n; ++i) w.loop.push_back(rng.below(letters));
  return w;
}

inline std::string word_text(const ltl::LassoWord& w) {
  std::string s;
  for (auto l : w.prefix) s += cat(std::to_string(l), " ");
  s += "(";
  for (std::size_t i = 0; i < w.loop.size(); ++i) s += cat(i ? " " : "", std::to_string(w.loop[i]));
  s += ")^w";
  return s;
}

}  // namespace couplet::testing
