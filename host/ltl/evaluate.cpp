#include "host/ltl/evaluate.h"

#include <stdexcept>
#include <unordered_map>

namespace couplet::ltl {

namespace {

using Bits = std::vector<std::uint8_t>;

// Iterates val[i] = base(i, val[succ(i)]) from `start` until stable. Sweeping backwards makes
// information flow along the word in one pass; the loop needs at most a few more.
template <typename Step>
Bits fixpoint(std::size_t n, std::size_t loop_start, bool start, Step step) {
  Bits val(n, start ? 1 : 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = n; k-- > 0;) {
      const std::size_t next = k + 1 < n ? k + 1 : loop_start;
      const std::uint8_t v = step(k, val[next] != 0) ? 1 : 0;
      if (v != val[k]) {
        val[k] = v;
        changed = true;
      }
    }
  }
  return val;
}

}  // namespace

bool evaluate(Formula f, const LassoWord& word, std::span<const std::string> props) {
  if (word.loop.empty()) throw std::invalid_argument("lasso word with an empty loop");
  const std::size_t m = word.prefix.size();
  const std::size_t n = m + word.loop.size();
  auto letter = [&](std::size_t i) { return i < m ? word.prefix[i] : word.loop[i - m]; };
  auto succ = [&](std::size_t i) { return i + 1 < n ? i + 1 : m; };

  std::unordered_map<std::string, int> bit;
  for (std::size_t i = 0; i < props.size(); ++i) bit.emplace(props[i], static_cast<int>(i));

  std::unordered_map<std::uint32_t, Bits> val;
  for (Formula g : subformulas(f)) {  // children first
    Bits v(n, 0);
    auto kid = [&](std::size_t c) -> const Bits& { return val.at(g[c].id()); };
    switch (g.op()) {
      case Op::kTrue:
        v.assign(n, 1);
        break;
      case Op::kFalse:
        break;
      case Op::kAp: {
        auto it = bit.find(g.name());
        if (it != bit.end())
          for (std::size_t i = 0; i < n; ++i) v[i] = (letter(i) >> it->second) & 1u;
        break;
      }
      case Op::kNot:
        for (std::size_t i = 0; i < n; ++i) v[i] = !kid(0)[i];
        break;
      case Op::kNext:
        for (std::size_t i = 0; i < n; ++i) v[i] = kid(0)[succ(i)];
        break;
      case Op::kAnd:
      case Op::kOr: {
        const bool is_and = g.is(Op::kAnd);
        v.assign(n, is_and ? 1 : 0);
        for (std::size_t c = 0; c < g.arity(); ++c)
          for (std::size_t i = 0; i < n; ++i)
            v[i] = is_and ? (v[i] & kid(c)[i]) : (v[i] | kid(c)[i]);
        break;
      }
      case Op::kImplies:
        for (std::size_t i = 0; i < n; ++i) v[i] = !kid(0)[i] || kid(1)[i];
        break;
      case Op::kEquiv:
        for (std::size_t i = 0; i < n; ++i) v[i] = kid(0)[i] == kid(1)[i];
        break;
      case Op::kXor:
        for (std::size_t i = 0; i < n; ++i) v[i] = kid(0)[i] != kid(1)[i];
        break;
      case Op::kFinally: {
        const Bits& a = kid(0);
        v = fixpoint(n, m, false, [&](std::size_t i, bool nx) { return a[i] || nx; });
        break;
      }
      case Op::kGlobally: {
        const Bits& a = kid(0);
        v = fixpoint(n, m, true, [&](std::size_t i, bool nx) { return a[i] && nx; });
        break;
      }
      case Op::kUntil: {
        const Bits &a = kid(0), &b = kid(1);
        v = fixpoint(n, m, false, [&](std::size_t i, bool nx) { return b[i] || (a[i] && nx); });
        break;
      }
      case Op::kWeakUntil: {
        const Bits &a = kid(0), &b = kid(1);
        v = fixpoint(n, m, true, [&](std::size_t i, bool nx) { return b[i] || (a[i] && nx); });
        break;
      }
      case Op::kRelease: {
        const Bits &a = kid(0), &b = kid(1);
        v = fixpoint(n, m, true, [&](std::size_t i, bool nx) { return b[i] && (a[i] || nx); });
        break;
      }
      case Op::kStrongRelease: {
        const Bits &a = kid(0), &b = kid(1);
        v = fixpoint(n, m, false, [&](std::size_t i, bool nx) { return b[i] && (a[i] || nx); });
        break;
      }
    }
    val.emplace(g.id(), std::move(v));
  }
  return val.at(f.id())[0] != 0;
}

}  // namespace couplet::ltl
