#include "host/ltl/simplify.h"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "host/ltl/nnf.h"

namespace couplet::ltl {

namespace {

// Pairwise rules are quadratic; beyond this many operands only the linear rules run.
constexpr std::size_t kMaxPairwise = 24;

class Implication {
 public:
  bool operator()(Formula f, Formula g) {
    const std::uint64_t key = (static_cast<std::uint64_t>(f.id()) << 32) | g.id();
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    const bool r = compute(f, g);
    memo_.emplace(key, r);
    return r;
  }

 private:
  bool all_left(Formula f, Formula g) {  // every operand of f implies g
    for (std::size_t i = 0; i < f.arity(); ++i)
      if (!(*this)(f[i], g)) return false;
    return true;
  }
  bool all_right(Formula f, Formula g) {  // f implies every operand of g
    for (std::size_t i = 0; i < g.arity(); ++i)
      if (!(*this)(f, g[i])) return false;
    return true;
  }

  bool compute(Formula f, Formula g) {
    if (f == g || g.is_true() || f.is_false()) return true;
    if (g.is_false() || f.is_true()) return false;
    // Exact decompositions.
    if (g.is(Op::kAnd)) return all_right(f, g);
    if (f.is(Op::kOr)) return all_left(f, g);
    if (f.is(Op::kAnd))
      for (std::size_t i = 0; i < f.arity(); ++i)
        if ((*this)(f[i], g)) return true;
    if (g.is(Op::kOr))
      for (std::size_t i = 0; i < g.arity(); ++i)
        if ((*this)(f, g[i])) return true;

    // By the shape of g.
    switch (g.op()) {
      case Op::kNext:
        if (f.is(Op::kNext) && (*this)(f[0], g[0])) return true;
        if (f.is(Op::kGlobally) && (*this)(f, g[0])) return true;  // G a => X G a
        break;
      case Op::kFinally:
        if ((*this)(f, g[0])) return true;
        if ((f.is(Op::kFinally) || f.is(Op::kUntil)) &&
            (*this)(f.is(Op::kFinally) ? f[0] : f[1], g[0]))
          return true;
        if (f.is(Op::kStrongRelease) && ((*this)(f[0], g[0]) || (*this)(f[1], g[0]))) return true;
        if (f.is(Op::kNext) && (*this)(f[0], g)) return true;  // X a => F a
        break;
      case Op::kGlobally:
        if (f.is(Op::kGlobally) && (*this)(f[0], g[0])) return true;
        if (f.is_universal() && (*this)(f, g[0])) return true;
        break;
      case Op::kUntil:
        if ((*this)(f, g[1])) return true;
        if (f.is(Op::kUntil) && (*this)(f[0], g[0]) && (*this)(f[1], g[1])) return true;
        if (f.is(Op::kFinally) && g[0].is_true() && (*this)(f[0], g[1])) return true;
        if (f.is(Op::kStrongRelease) && (*this)(f[1], g[0]) &&
            ((*this)(f[0], g[1]) || (*this)(f[1], g[1])))
          return true;  // a M b = b U (a & b)
        break;
      case Op::kWeakUntil:
        if ((*this)(f, g[1])) return true;
        if ((f.is(Op::kUntil) || f.is(Op::kWeakUntil)) && (*this)(f[0], g[0]) &&
            (*this)(f[1], g[1]))
          return true;
        if (f.is(Op::kGlobally) && (*this)(f[0], g[0])) return true;
        if (f.is_universal() && (*this)(f, g[0])) return true;
        break;
      case Op::kRelease:
        if ((*this)(f, g[0]) && (*this)(f, g[1])) return true;
        if ((f.is(Op::kRelease) || f.is(Op::kStrongRelease)) && (*this)(f[0], g[0]) &&
            (*this)(f[1], g[1]))
          return true;
        if (f.is(Op::kGlobally) && (*this)(f[0], g[1])) return true;
        if (f.is_universal() && (*this)(f, g[1])) return true;
        break;
      case Op::kStrongRelease:
        if ((*this)(f, g[0]) && (*this)(f, g[1])) return true;
        if (f.is(Op::kStrongRelease) && (*this)(f[0], g[0]) && (*this)(f[1], g[1])) return true;
        break;
      default:
        break;
    }
    // By the shape of f.
    switch (f.op()) {
      case Op::kGlobally:  // G a => a
        if ((*this)(f[0], g)) return true;
        break;
      case Op::kRelease:  // a R b => b
      case Op::kStrongRelease:
        if ((*this)(f[1], g)) return true;
        break;
      case Op::kUntil:  // a U b => a | b
      case Op::kWeakUntil:
        if ((*this)(f[0], g) && (*this)(f[1], g)) return true;
        break;
      case Op::kFinally:  // F a => F g = g when g is a pure eventuality
        if (g.is_eventual() && (*this)(f[0], g)) return true;
        break;
      case Op::kNext:  // X a => X g => g when g is a pure eventuality
        if (g.is_eventual() && (*this)(f[0], g)) return true;
        break;
      default:
        break;
    }
    return false;
  }

  std::unordered_map<std::uint64_t, bool> memo_;
};

class Simplifier {
 public:
  Simplifier(Arena& arena, const SimplifyOptions& options) : a_(arena), opt_(options) {}

  Formula run(Formula f) {
    const Formula g = nnf(f);
    for (Formula s : subformulas(g))
      if (s.is(Op::kNot)) negative_.insert(s[0].id());
    const Formula r = simp(g);
    memo_.clear();
    final_pass_ = true;
    return simp(r);
  }

 private:
  Formula neg(Formula f) {
    if (auto it = neg_.find(f.id()); it != neg_.end()) return it->second;
    const Formula r = negated_nnf(f);
    neg_.emplace(f.id(), r);
    return r;
  }
  bool implies(Formula f, Formula g) { return opt_.implication_rules && implies_(f, g); }

  Formula simp(Formula f) {
    if (auto it = memo_.find(f.id()); it != memo_.end()) return it->second;
    Formula g = f;
    if (f.arity() > 0) {
      std::vector<Formula> kids;
      kids.reserve(f.arity());
      for (std::size_t i = 0; i < f.arity(); ++i) kids.push_back(simp(f[i]));
      g = a_.make(f.op(), kids);
    }
    Formula r = g;
    // A rewrite may build formulas that need rewriting in turn; the guard only protects against
    // an unforeseen cycle between rules.
    if (active_ < 4000) {
      ++active_;
      r = rewrite(g);
      --active_;
    }
    memo_.emplace(f.id(), r);
    memo_.emplace(g.id(), r);
    return r;
  }

  Formula rewrite(Formula f) {
    switch (f.op()) {
      case Op::kNext:
        return rewrite_next(f);
      case Op::kFinally:
        return rewrite_finally(f);
      case Op::kGlobally:
        return rewrite_globally(f);
      case Op::kUntil:
        return rewrite_until(f);
      case Op::kRelease:
        return rewrite_release(f);
      case Op::kWeakUntil:
        return rewrite_weak_until(f);
      case Op::kStrongRelease:
        return rewrite_strong_release(f);
      case Op::kAnd:
      case Op::kOr:
        return rewrite_nary(f);
      default:
        return f;
    }
  }

  Formula rewrite_next(Formula f) {
    const Formula a = f[0];
    if (a.is_constant()) return a;            // X 1 = 1, X 0 = 0
    if (a.is_suffix_independent()) return a;  // X q = q (e.g. X G F a = G F a)
    return f;
  }

  Formula rewrite_finally(Formula f) {
    const Formula a = f[0];
    if (a.is_constant()) return a;                        // F 1 = 1, F 0 = 0
    if (a.is_eventual()) return a;                        // F e = e (F F a = F a)
    if (a.is(Op::kUntil)) return simp(a_.finally(a[1]));  // F(a U b) = F b
    if (a.is(Op::kStrongRelease))                         // F(a M b) = F(a & b)
      return simp(a_.finally(a_.make_and(a[0], a[1])));
    if (a.is(Op::kNext)) return simp(a_.next(a_.finally(a[0])));  // F X a = X F a
    // The first pass splits F over eventual and suffix-independent operands; the final pass
    // gathers suffix-independent disjunctions back under one F (see rewrite_nary), so it does
    // not split them again.
    if (a.is(Op::kOr) && !final_pass_) {  // F(a | e) = F a | e
      std::vector<Formula> rest, out;
      for (std::size_t i = 0; i < a.arity(); ++i) (a[i].is_eventual() ? out : rest).push_back(a[i]);
      if (!out.empty()) {
        if (!rest.empty()) out.push_back(a_.finally(a_.make_or(rest)));
        return simp(a_.make_or(out));
      }
    }
    if (a.is(Op::kGlobally) && a[0].is(Op::kOr)) {  // F G(a | u) = F G a | F u
      const Formula b = a[0];
      std::vector<Formula> rest, out;
      for (std::size_t i = 0; i < b.arity(); ++i)
        (b[i].is_universal() ? out : rest).push_back(b[i]);
      if (!out.empty()) {
        for (Formula& u : out) u = a_.finally(u);
        out.push_back(a_.finally(a_.globally(a_.make_or(rest))));
        return simp(a_.make_or(out));
      }
    }
    if (a.is(Op::kAnd) && !final_pass_) {  // F(a & q) = F a & q, q suffix-independent
      std::vector<Formula> rest, q;
      for (std::size_t i = 0; i < a.arity(); ++i)
        (a[i].is_suffix_independent() ? q : rest).push_back(a[i]);
      if (!q.empty()) {
        q.push_back(a_.finally(a_.make_and(rest)));
        return simp(a_.make_and(q));
      }
    }
    // Second pass only: F(b & e) = !b U (b & e), since at the first b the pure eventuality e
    // holds already; the until is deterministic and, next to G !b, becomes a weak until. In the
    // first pass F-shapes feed the G F rules instead.
    if (final_pass_ && a.is(Op::kAnd)) {
      std::vector<Formula> now;
      bool eventual = false, other = false;
      for (std::size_t i = 0; i < a.arity(); ++i) {
        if (a[i].is_boolean()) {
          now.push_back(a[i]);
        } else if (a[i].is_eventual()) {
          eventual = true;
        } else {
          other = true;
        }
      }
      if (!now.empty() && eventual && !other) {
        const Formula before = neg(a_.make_and(now));
        // Only when it negates no proposition that occurs only positively: guards must stay
        // monotone in those (remote propositions, docs/design.md §3.3).
        bool keeps_polarity = true;
        for (Formula s : subformulas(before))
          if (s.is(Op::kNot) && !negative_.count(s[0].id())) keeps_polarity = false;
        if (keeps_polarity) return simp(a_.until(before, a));
      }
    }
    return f;
  }

  Formula rewrite_globally(Formula f) {
    const Formula a = f[0];
    if (a.is_constant()) return a;                           // G 1 = 1, G 0 = 0
    if (a.is_universal()) return a;                          // G u = u (G G a = G a)
    if (a.is(Op::kRelease)) return simp(a_.globally(a[1]));  // G(a R b) = G b
    if (a.is(Op::kWeakUntil))                                // G(a W b) = G(a | b)
      return simp(a_.globally(a_.make_or(a[0], a[1])));
    if (a.is(Op::kNext)) return simp(a_.next(a_.globally(a[0])));  // G X a = X G a
    if (a.is(Op::kAnd)) {  // G(a & u) = G a & u;  G(a & e) = G a & G e (suffix-independent)
      std::vector<Formula> rest, out;
      for (std::size_t i = 0; i < a.arity(); ++i) {
        if (a[i].is_universal()) {
          out.push_back(a[i]);
        } else if (a[i].is_eventual()) {
          out.push_back(a_.globally(a[i]));
        } else {
          rest.push_back(a[i]);
        }
      }
      if (!out.empty()) {
        if (!rest.empty()) out.push_back(a_.globally(a_.make_and(rest)));
        return simp(a_.make_and(out));
      }
    }
    if (a.is(Op::kFinally) && a[0].is(Op::kAnd)) {  // G F(a & e) = G F a & G e
      const Formula b = a[0];
      std::vector<Formula> rest, out;
      for (std::size_t i = 0; i < b.arity(); ++i) (b[i].is_eventual() ? out : rest).push_back(b[i]);
      if (!out.empty()) {
        for (Formula& e : out) e = a_.globally(e);
        out.push_back(a_.globally(a_.finally(a_.make_and(rest))));
        return simp(a_.make_and(out));
      }
    }
    if (a.is(Op::kOr)) {  // G(a | q) = G a | q, q suffix-independent
      std::vector<Formula> rest, q;
      for (std::size_t i = 0; i < a.arity(); ++i)
        (a[i].is_suffix_independent() ? q : rest).push_back(a[i]);
      if (!q.empty()) {
        q.push_back(a_.globally(a_.make_or(rest)));
        return simp(a_.make_or(q));
      }
    }
    return f;
  }

  // b without the operand `drop` of its top-level Or (or And); nothing when drop is not one.
  std::optional<Formula> without(Formula b, Op op, Formula drop) {
    if (!b.is(op)) return std::nullopt;
    std::vector<Formula> rest;
    bool found = false;
    for (std::size_t i = 0; i < b.arity(); ++i) {
      if (b[i] == drop) {
        found = true;
      } else {
        rest.push_back(b[i]);
      }
    }
    if (!found) return std::nullopt;
    return op == Op::kOr ? a_.make_or(rest) : a_.make_and(rest);
  }

  Formula rewrite_until(Formula f) {
    const Formula a = f[0], b = f[1];
    if (b.is_constant()) return b;                // a U 1 = 1, a U 0 = 0
    if (a.is_false()) return b;                   // 0 U b = b
    if (a.is_true()) return simp(a_.finally(b));  // 1 U b = F b
    if (a == b) return a;                         // a U a = a
    if (b.is_eventual()) return b;                // a U e = e
    if (b.is(Op::kUntil) && (b[0] == a || b[1] == a))
      return b;                                           // a U (a U c) = a U c,
                                                          // a U (c U a) = c U a
    if (a.is(Op::kUntil) && a[1] == b) return a;          // (c U b) U b = c U b
    if (b == a_.globally(a)) return b;                    // a U G a = G a
    if (auto rest = without(b, Op::kOr, a_.globally(a)))  // a U (b | G a) = a W b
      return simp(a_.make_binary(Op::kWeakUntil, a, *rest));
    if (a.is(Op::kNext) && b.is(Op::kNext))  // X a U X b = X(a U b)
      return simp(a_.next(a_.until(a[0], b[0])));
    if (implies(a, b)) return b;                         // a U b = b when a => b
    if (implies(neg(b), a)) return simp(a_.finally(b));  // a U b = F b when !b => a
    return f;
  }

  Formula rewrite_release(Formula f) {
    const Formula a = f[0], b = f[1];
    if (b.is_constant()) return b;                  // a R 1 = 1, a R 0 = 0
    if (a.is_true()) return b;                      // 1 R b = b
    if (a.is_false()) return simp(a_.globally(b));  // 0 R b = G b
    if (a == b) return a;                           // a R a = a
    if (b.is_universal()) return b;                 // a R u = u
    if (b.is(Op::kRelease) && (b[0] == a || b[1] == a))
      return b;                                           // a R (a R c) = a R c,
                                                          // a R (c R a) = c R a
    if (a.is(Op::kRelease) && a[1] == b) return a;        // (c R b) R b = c R b
    if (b == a_.finally(a)) return b;                     // a R F a = F a
    if (auto rest = without(b, Op::kAnd, a_.finally(a)))  // a R (b & F a) = a M b
      return simp(a_.make_binary(Op::kStrongRelease, a, *rest));
    if (a.is(Op::kNext) && b.is(Op::kNext))  // X a R X b = X(a R b)
      return simp(a_.next(a_.release(a[0], b[0])));
    if (implies(b, a)) return b;                          // a R b = b when b => a
    if (implies(b, neg(a))) return simp(a_.globally(b));  // a R b = G b when b => !a
    return f;
  }

  Formula rewrite_weak_until(Formula f) {
    const Formula a = f[0], b = f[1];
    if (b.is_true() || a.is_true()) return a_.tt();       // a W 1 = 1 W b = 1
    if (b.is_false()) return simp(a_.globally(a));        // a W 0 = G a
    if (a.is_false()) return b;                           // 0 W b = b
    if (a == b) return a;                                 // a W a = a
    if (a.is_universal()) return simp(a_.make_or(a, b));  // u W b = u | b
    if (b.is(Op::kWeakUntil) && (b[0] == a || b[1] == a))
      return b;                                           // a W (a W c) = a W c,
                                                          // a W (c W a) = c W a
    if (a.is(Op::kWeakUntil) && a[1] == b) return a;      // (c W b) W b = c W b
    if (auto rest = without(b, Op::kOr, a_.globally(a)))  // a W (b | G a) = a W b
      return simp(a_.make_binary(Op::kWeakUntil, a, *rest));
    if (a.is(Op::kNext) && b.is(Op::kNext))  // X a W X b = X(a W b)
      return simp(a_.next(a_.make_binary(Op::kWeakUntil, a[0], b[0])));
    if (implies(a, b)) return b;             // a W b = b when a => b
    if (implies(neg(b), a)) return a_.tt();  // a W b = 1 when !b => a
    return f;
  }

  Formula rewrite_strong_release(Formula f) {
    const Formula a = f[0], b = f[1];
    if (b.is_false() || a.is_false()) return a_.ff();                        // a M 0 = 0 M b = 0
    if (b.is_true()) return simp(a_.finally(a));                             // a M 1 = F a
    if (a.is_true()) return b;                                               // 1 M b = b
    if (a == b) return a;                                                    // a M a = a
    if (a.is_eventual() && b.is_eventual()) return simp(a_.make_and(a, b));  // = e U (a & b)
    if (b.is_universal()) return simp(a_.make_and(a_.finally(a), b));        // a M u = F a & u
    if (auto rest = without(b, Op::kAnd, a_.finally(a)))  // a M (b & F a) = a M b
      return simp(a_.make_binary(Op::kStrongRelease, a, *rest));
    if (a.is(Op::kNext) && b.is(Op::kNext))  // X a M X b = X(a M b)
      return simp(a_.next(a_.make_binary(Op::kStrongRelease, a[0], b[0])));
    if (implies(b, a)) return b;             // a M b = b when b => a
    if (implies(a, neg(b))) return a_.ff();  // a M b = 0 when a => !b
    return f;
  }

  // And/Or: merge operands of the same shape, then drop operands implied by (And) or implying
  // (Or) another one.
  Formula rewrite_nary(Formula f) {
    const bool is_and = f.is(Op::kAnd);
    std::vector<Formula> kids;
    kids.reserve(f.arity());
    for (std::size_t i = 0; i < f.arity(); ++i) kids.push_back(f[i]);

    // p & !p = 0, p | !p = 1, at any arity.
    {
      std::unordered_set<std::uint32_t> lits;
      for (Formula k : kids)
        if (k.is_literal()) lits.insert(k.id());
      for (Formula k : kids)
        if (k.is(Op::kNot) && lits.count(k[0].id())) return a_.constant(!is_and);
    }

    bool changed = false;
    // X a & X b = X(a & b); X a | X b = X(a | b).
    changed |= merge_unary(kids, Op::kNext, is_and);
    if (is_and) {
      changed |= merge_unary(kids, Op::kGlobally, true);                 // G a & G b = G(a & b)
      changed |= merge_nested(kids, Op::kFinally, Op::kGlobally, true);  // FG a & FG b = FG(a & b)
      changed |= merge_binary(kids, Op::kUntil, 1, true);      // (a U c) & (b U c) = (a & b) U c
      changed |= merge_binary(kids, Op::kWeakUntil, 1, true);  // likewise for W
      changed |= merge_binary(kids, Op::kRelease, 0, true);    // (a R b) & (a R c) = a R (b & c)
      changed |= merge_binary(kids, Op::kStrongRelease, 0, true);  // likewise for M
    } else {
      changed |= merge_unary(kids, Op::kFinally, false);                  // F a | F b = F(a | b)
      changed |= merge_nested(kids, Op::kGlobally, Op::kFinally, false);  // GF a | GF b = GF(a | b)
      changed |= merge_binary(kids, Op::kUntil, 0, false);      // (a U b) | (a U c) = a U (b | c)
      changed |= merge_binary(kids, Op::kWeakUntil, 0, false);  // likewise for W
      changed |= merge_binary(kids, Op::kRelease, 1, false);    // (a R c) | (b R c) = (a | b) R c
      changed |= merge_binary(kids, Op::kStrongRelease, 1, false);  // likewise for M
    }
    // Final pass: suffix-independent disjuncts go under one F, F x & q written F(x & q), so
    // that a single state waits for any of them (F G a | G F b = F(G a | G F b)).
    if (final_pass_ && !is_and) {
      std::vector<Formula> gathered, rest;
      bool has_finally = false;
      for (Formula k : kids) {
        if (!k.is_suffix_independent()) {
          rest.push_back(k);
          continue;
        }
        if (k.is(Op::kFinally)) {
          has_finally = true;
          gathered.push_back(k[0]);
          continue;
        }
        if (k.is(Op::kAnd)) {
          std::vector<Formula> parts;
          int finally_at = -1;
          for (std::size_t i = 0; i < k.arity(); ++i) {
            if (finally_at < 0 && k[i].is(Op::kFinally)) {
              finally_at = static_cast<int>(i);
              parts.push_back(k[i][0]);
            } else {
              parts.push_back(k[i]);
            }
          }
          if (finally_at >= 0) {
            has_finally = true;
            gathered.push_back(a_.make_and(parts));
            continue;
          }
        }
        gathered.push_back(k);
      }
      if (has_finally && gathered.size() >= 2) {
        rest.push_back(a_.finally(a_.make_or(gathered)));
        return simp(a_.make_or(rest));
      }
    }
    // (a U b) | G a = a W b;  (a R b) & F a = a M b.
    {
      const Op strong = is_and ? Op::kRelease : Op::kUntil;
      const Op closure = is_and ? Op::kFinally : Op::kGlobally;
      std::unordered_set<std::uint32_t> closures;
      for (Formula k : kids)
        if (k.is(closure)) closures.insert(k[0].id());
      for (Formula& k : kids) {
        if (!k.is(strong) || !closures.count(k[0].id())) continue;
        const Formula gone = a_.make_unary(closure, k[0]);
        k = a_.make_binary(is_and ? Op::kStrongRelease : Op::kWeakUntil, k[0], k[1]);
        for (Formula& c : kids)
          if (c == gone) c = a_.constant(is_and);
        changed = true;
      }
    }
    if (changed) return simp(is_and ? a_.make_and(kids) : a_.make_or(kids));

    if (!opt_.implication_rules || kids.size() > kMaxPairwise) return f;
    std::vector<bool> drop(kids.size(), false);
    for (std::size_t i = 0; i < kids.size(); ++i) {
      if (drop[i]) continue;
      for (std::size_t j = 0; j < kids.size(); ++j) {
        if (i == j || drop[j]) continue;
        // And: a & b = a when a => b.  Or: a | b = b when a => b.
        if (is_and ? implies(kids[i], kids[j]) : implies(kids[j], kids[i])) {
          drop[j] = true;
          changed = true;
          continue;
        }
        // And: a & b = 0 when a => !b.  Or: a | b = 1 when !a => b.
        if (is_and ? implies(kids[i], neg(kids[j])) : implies(neg(kids[i]), kids[j]))
          return a_.constant(!is_and);
      }
    }
    if (changed) {
      std::vector<Formula> kept;
      for (std::size_t i = 0; i < kids.size(); ++i)
        if (!drop[i]) kept.push_back(kids[i]);
      return simp(is_and ? a_.make_and(kept) : a_.make_or(kept));
    }
    // a & g[s] = a & g[1/s] when a => s, inside g's Boolean structure (and everywhere when a is
    // purely universal, since it then holds at every instant); dually for |.
    for (std::size_t i = 0; i < kids.size(); ++i)
      for (std::size_t j = 0; j < kids.size(); ++j) {
        if (i == j) continue;
        const Formula fact = kids[j];
        const bool temporal = is_and ? fact.is_universal() : fact.is_eventual();
        int budget = 400;
        const Formula r = substitute(kids[i], fact, is_and, temporal, budget, true);
        if (r != kids[i]) {
          kids[i] = r;
          changed = true;
        }
      }
    if (changed) return simp(is_and ? a_.make_and(kids) : a_.make_or(kids));
    return f;
  }

  // Replaces the subformulas of g that `fact` decides: where fact holds (and_ctx), s by 1 when
  // fact => s and by 0 when fact => !s; where fact is false (an operand of the same |), s by 0
  // when s => fact and by 1 when !s => fact. Only Boolean positions, unless `temporal`.
  Formula substitute(Formula g, Formula fact, bool and_ctx, bool temporal, int& budget, bool top) {
    if (budget-- <= 0 || g.is_constant()) return g;
    if (!top) {
      if (and_ctx ? implies(fact, g) : implies(neg(g), fact)) return a_.tt();
      if (and_ctx ? implies(fact, neg(g)) : implies(g, fact)) return a_.ff();
    }
    const bool descend = is_nary(g.op()) || (temporal && g.arity() > 0 && !g.is_literal());
    if (!descend) return g;
    std::vector<Formula> kids;
    bool changed = false;
    for (std::size_t i = 0; i < g.arity(); ++i) {
      kids.push_back(substitute(g[i], fact, and_ctx, temporal, budget, false));
      changed |= kids.back() != g[i];
    }
    return changed ? a_.make(g.op(), kids) : g;
  }

  // Replaces all operands `op x` by one `op (x1 & x2 ...)` (or |).
  bool merge_unary(std::vector<Formula>& kids, Op op, bool is_and) {
    std::vector<Formula> args, rest;
    for (Formula k : kids) {
      const bool merge = k.is(op) && (op != Op::kGlobally || !k.is_suffix_independent());
      (merge ? args : rest).push_back(merge ? k[0] : k);
    }
    if (args.size() < 2) return false;
    rest.push_back(a_.make_unary(op, is_and ? a_.make_and(args) : a_.make_or(args)));
    kids = std::move(rest);
    return true;
  }

  // Replaces all operands `outer inner x` by one `outer inner (x1 & x2 ...)` (or |).
  bool merge_nested(std::vector<Formula>& kids, Op outer, Op inner, bool is_and) {
    std::vector<Formula> args, rest;
    for (Formula k : kids) {
      if (k.is(outer) && k[0].is(inner)) {
        args.push_back(k[0][0]);
      } else {
        rest.push_back(k);
      }
    }
    if (args.size() < 2) return false;
    const Formula joined = is_and ? a_.make_and(args) : a_.make_or(args);
    rest.push_back(a_.make_unary(outer, a_.make_unary(inner, joined)));
    kids = std::move(rest);
    return true;
  }

  // Groups operands `x op y` sharing the operand at `shared` (0 left, 1 right) and joins the
  // other operands with & (is_and) or |.
  bool merge_binary(std::vector<Formula>& kids, Op op, int shared, bool is_and) {
    std::map<std::uint32_t, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < kids.size(); ++i)
      if (kids[i].is(op)) groups[kids[i][static_cast<std::size_t>(shared)].id()].push_back(i);
    bool changed = false;
    std::vector<bool> gone(kids.size(), false);
    std::vector<Formula> added;
    for (auto& [id, members] : groups) {
      if (members.size() < 2) continue;
      std::vector<Formula> others;
      for (std::size_t i : members) {
        others.push_back(kids[i][static_cast<std::size_t>(1 - shared)]);
        gone[i] = true;
      }
      const Formula s = kids[members[0]][static_cast<std::size_t>(shared)];
      const Formula o = is_and ? a_.make_and(others) : a_.make_or(others);
      added.push_back(shared == 0 ? a_.make_binary(op, s, o) : a_.make_binary(op, o, s));
      changed = true;
    }
    if (!changed) return false;
    std::vector<Formula> rest;
    for (std::size_t i = 0; i < kids.size(); ++i)
      if (!gone[i]) rest.push_back(kids[i]);
    rest.insert(rest.end(), added.begin(), added.end());
    kids = std::move(rest);
    return true;
  }

  Arena& a_;
  SimplifyOptions opt_;
  Implication implies_;
  std::unordered_map<std::uint32_t, Formula> memo_;
  std::unordered_map<std::uint32_t, Formula> neg_;
  int active_ = 0;
  bool final_pass_ = false;
  std::unordered_set<std::uint32_t> negative_;  // propositions with a negative occurrence
};

}  // namespace

Formula simplify(Formula f, const SimplifyOptions& options) {
  return Simplifier(f.arena(), options).run(f);
}

bool syntactically_implies(Formula f, Formula g) {
  return Implication()(f, g);
}

}  // namespace couplet::ltl
