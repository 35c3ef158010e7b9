#include "host/ltl/nnf.h"

#include <unordered_map>

namespace couplet::ltl {

namespace {

class Nnf {
 public:
  explicit Nnf(Arena& arena) : a_(arena) {}

  Formula run(Formula f, bool negated) {
    auto& memo = negated ? neg_ : pos_;
    if (auto it = memo.find(f.id()); it != memo.end()) return it->second;
    const Formula r = compute(f, negated);
    memo.emplace(f.id(), r);
    return r;
  }

 private:
  Formula compute(Formula f, bool neg) {
    switch (f.op()) {
      case Op::kTrue:
      case Op::kFalse:
        return neg ? a_.make_not(f) : f;
      case Op::kAp:
        return neg ? a_.make_not(f) : f;
      case Op::kNot:
        return run(f[0], !neg);
      case Op::kNext:
        return a_.next(run(f[0], neg));
      case Op::kFinally:
        return a_.make_unary(neg ? Op::kGlobally : Op::kFinally, run(f[0], neg));
      case Op::kGlobally:
        return a_.make_unary(neg ? Op::kFinally : Op::kGlobally, run(f[0], neg));
      case Op::kAnd:
      case Op::kOr: {
        std::vector<Formula> kids;
        kids.reserve(f.arity());
        for (std::size_t i = 0; i < f.arity(); ++i) kids.push_back(run(f[i], neg));
        return (f.is(Op::kAnd) != neg) ? a_.make_and(std::move(kids)) : a_.make_or(std::move(kids));
      }
      case Op::kImplies:  // a -> b = !a | b
        return neg ? a_.make_and(run(f[0], false), run(f[1], true))
                   : a_.make_or(run(f[0], true), run(f[1], false));
      case Op::kEquiv:
      case Op::kXor: {
        const bool equiv = f.is(Op::kEquiv) != neg;
        const Formula pa = run(f[0], false), na = run(f[0], true);
        const Formula pb = run(f[1], false), nb = run(f[1], true);
        return equiv ? a_.make_or(a_.make_and(pa, pb), a_.make_and(na, nb))
                     : a_.make_or(a_.make_and(pa, nb), a_.make_and(na, pb));
      }
      case Op::kUntil:
        return a_.make_binary(neg ? Op::kRelease : Op::kUntil, run(f[0], neg), run(f[1], neg));
      case Op::kRelease:
        return a_.make_binary(neg ? Op::kUntil : Op::kRelease, run(f[0], neg), run(f[1], neg));
      case Op::kWeakUntil:
        return a_.make_binary(neg ? Op::kStrongRelease : Op::kWeakUntil, run(f[0], neg),
                              run(f[1], neg));
      case Op::kStrongRelease:
        return a_.make_binary(neg ? Op::kWeakUntil : Op::kStrongRelease, run(f[0], neg),
                              run(f[1], neg));
    }
    return f;
  }

  Arena& a_;
  std::unordered_map<std::uint32_t, Formula> pos_;
  std::unordered_map<std::uint32_t, Formula> neg_;
};

}  // namespace

Formula nnf(Formula f) {
  return Nnf(f.arena()).run(f, false);
}

Formula negated_nnf(Formula f) {
  return Nnf(f.arena()).run(f, true);
}

bool is_nnf(Formula f) {
  for (Formula g : subformulas(f)) {
    if (g.is(Op::kImplies) || g.is(Op::kEquiv) || g.is(Op::kXor)) return false;
    if (g.is(Op::kNot) && !g[0].is(Op::kAp)) return false;
  }
  return true;
}

}  // namespace couplet::ltl
