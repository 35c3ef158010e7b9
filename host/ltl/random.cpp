#include "host/ltl/random.h"

#include <unordered_set>

namespace couplet::ltl {

std::vector<std::string> numbered_props(std::size_t n) {
  std::vector<std::string> props;
  for (std::size_t i = 0; i < n; ++i) {
    std::string p = "p";  // appended, not `"p" + …` (GCC 12 misreports that under -Wrestrict)
    p += std::to_string(i);
    props.push_back(std::move(p));
  }
  return props;
}

Formula random_formula(SplitMix& rng, Arena& arena, const std::vector<std::string>& props,
                       int size) {
  static const Op kUnary[] = {Op::kNot, Op::kNext, Op::kFinally, Op::kGlobally};
  static const Op kBinary[] = {Op::kAnd,     Op::kOr,        Op::kImplies,
                               Op::kEquiv,   Op::kXor,       Op::kUntil,
                               Op::kRelease, Op::kWeakUntil, Op::kStrongRelease};
  if (size <= 1) {
    const std::uint32_t r = rng.below(static_cast<std::uint32_t>(props.size()) * 8 + 2);
    if (r == 0) return arena.tt();
    if (r == 1) return arena.ff();
    return arena.ap(props[(r - 2) % props.size()]);
  }
  // Unary and binary operators equally likely per operator, as randltl does by default.
  constexpr std::uint32_t kUnaryCount = sizeof kUnary / sizeof kUnary[0];
  constexpr std::uint32_t kBinaryCount = sizeof kBinary / sizeof kBinary[0];
  const std::uint32_t pick = rng.below(size == 2 ? kUnaryCount : kUnaryCount + kBinaryCount);
  if (pick < kUnaryCount) {
    const Formula x = random_formula(rng, arena, props, size - 1);
    return arena.make_unary(kUnary[pick], x);
  }
  const Op op = kBinary[pick - kUnaryCount];
  const int left = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(size - 2)));
  const Formula x = random_formula(rng, arena, props, left);
  const Formula y = random_formula(rng, arena, props, size - 1 - left);
  if (op == Op::kAnd) return arena.make_and(x, y);
  if (op == Op::kOr) return arena.make_or(x, y);
  return arena.make_binary(op, x, y);
}

std::vector<Formula> random_formulas(std::uint64_t seed, Arena& arena,
                                     const std::vector<std::string>& props, int count, int min_size,
                                     int max_size) {
  SplitMix rng(seed);
  std::vector<Formula> out;
  std::unordered_set<Formula, FormulaHash> seen;
  const auto span = static_cast<std::uint32_t>(max_size - min_size + 1);
  while (static_cast<int>(out.size()) < count) {
    const int size = min_size + static_cast<int>(rng.below(span));
    const Formula f = random_formula(rng, arena, props, size);
    if (f.is(Op::kTrue) || f.is(Op::kFalse) || !seen.insert(f).second) continue;
    out.push_back(f);
  }
  return out;
}

}  // namespace couplet::ltl
