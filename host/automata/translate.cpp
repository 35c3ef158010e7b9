#include "host/automata/translate.h"

#include <algorithm>
#include <unordered_map>

#include "host/automata/degeneralize.h"
#include "host/automata/emptiness.h"
#include "host/automata/reduce.h"
#include "host/automata/scc.h"
#include "host/automata/wdba.h"
#include "host/ltl/evaluate.h"
#include "host/ltl/nnf.h"
#include "host/ltl/simplify.h"
#include "host/util/deep_stack.h"
#include "host/util/error.h"

namespace couplet::automata {

using ltl::Formula;
using ltl::Op;

PropSet positive_only(Formula f, const std::vector<std::string>& props) {
  const Formula g = ltl::nnf(f);
  std::unordered_map<std::string, int> bit;
  for (std::size_t i = 0; i < props.size(); ++i) bit.emplace(props[i], static_cast<int>(i));
  PropSet all = props.size() >= 64 ? ~PropSet{0} : (PropSet{1} << props.size()) - 1;
  PropSet negative = 0;
  for (Formula s : ltl::subformulas(g))
    if (s.is(Op::kNot) && s[0].is(Op::kAp)) {
      auto it = bit.find(s[0].name());
      if (it != bit.end()) negative |= PropSet{1} << it->second;
    }
  return all & ~negative;
}

namespace {

bool smaller(const Tgba& a, const Tgba& b) {
  const std::size_t ca = 3 * a.state_count() + a.edge_count();
  const std::size_t cb = 3 * b.state_count() + b.edge_count();
  return ca < cb || (ca == cb && a.state_count() < b.state_count());
}

bool same_automaton(const Tgba& a, const Tgba& b) {
  if (a.initial != b.initial || a.accepting != b.accepting || a.out.size() != b.out.size())
    return false;
  for (std::size_t s = 0; s < a.out.size(); ++s) {
    if (a.out[s].size() != b.out[s].size()) return false;
    for (std::size_t i = 0; i < a.out[s].size(); ++i) {
      const TEdge &x = a.out[s][i], &y = b.out[s][i];
      if (x.dst != y.dst || x.guard != y.guard || x.marks != y.marks) return false;
    }
  }
  return true;
}

// The reductions on a generalized automaton, then every degeneralization choice, each reduced
// with transient states accepting and not, keeping the smallest (a state weighs three edges).
// The choices: the order in which the counter visits the sets (all orders for up to four sets,
// or five on small automata; otherwise the given order and its reverse), and whether a
// component is entered at its accepting level or at the bottom. Different choices often give
// the same automaton: each distinct one is reduced once.
Tgba reduce_to_sba(Tgba tgba, PropSet monotone) {
  tgba = reduce_tgba(tgba, monotone);
  std::vector<std::vector<int>> orders;
  std::vector<int> order(static_cast<std::size_t>(tgba.num_sets));
  for (int i = 0; i < tgba.num_sets; ++i) order[static_cast<std::size_t>(i)] = i;
  if ((tgba.num_sets <= 4 && tgba.state_count() <= 300) ||
      (tgba.num_sets == 5 && tgba.state_count() <= 150)) {
    do orders.push_back(order);
    while (std::next_permutation(order.begin(), order.end()));
  } else {
    orders.push_back(order);
    std::reverse(order.begin(), order.end());
    orders.push_back(order);
  }
  Tgba best;
  bool have = false;
  std::vector<Tgba> seen;
  for (const std::vector<int>& o : orders)
    for (bool top : {true, false}) {
      DegeneralizeOptions d;
      d.order = o;
      d.enter_at_top = top;
      Tgba sba = degeneralize(tgba, d);
      if (std::any_of(seen.begin(), seen.end(),
                      [&](const Tgba& t) { return same_automaton(t, sba); }))
        continue;
      for (bool transient : {false, true}) {
        Tgba r = reduce_sba(sba, monotone, transient);
        if (!have || smaller(r, best)) {
          best = std::move(r);
          have = true;
        }
      }
      seen.push_back(std::move(sba));
    }
  return best;
}

bool has_disjunction_under_next(Formula g) {
  for (Formula s : ltl::subformulas(g))
    if (s.is(Op::kNext))
      for (Formula t : ltl::subformulas(s[0]))
        if (t.is(Op::kOr)) return true;
  return false;
}

// Gastin-Oddoux, then the reductions. Where a disjunction sits under X, both ways of choosing
// it are built and the smaller automaton kept (ties: the choice made a step early, the
// classic construction); the classic one may give up early once it is far larger.
Tgba build_sba(Formula g, const std::vector<std::string>& props, logic::BddManager& bdd,
               PropSet monotone, const TranslateOptions& options) {
  if (!options.reduce)
    return sba_filter(
        degeneralize(gastin_oddoux(g, props, bdd, options.limits, options.delay_choice)));
  if (!options.delay_choice || !has_disjunction_under_next(g))
    return reduce_to_sba(gastin_oddoux(g, props, bdd, options.limits, false), monotone);
  Tgba delayed;
  try {
    delayed = gastin_oddoux(g, props, bdd, options.limits, true);
  } catch (const UserError&) {  // too large this way: the classic construction decides
    return reduce_to_sba(gastin_oddoux(g, props, bdd, options.limits, false), monotone);
  }
  TranslationLimits bounded = options.limits;
  bounded.max_states = std::min(bounded.max_states, 8 * delayed.state_count() + 100);
  Tgba delayed_sba = reduce_to_sba(delayed, monotone);
  try {
    Tgba classic = reduce_to_sba(gastin_oddoux(g, props, bdd, bounded, false), monotone);
    if (!smaller(delayed_sba, classic)) return classic;
  } catch (const UserError&) {  // the classic construction is far larger: keep the other
  }
  return delayed_sba;
}

// For obligations, the minimal weak deterministic automaton is often smaller. It replaces the
// translation only once proven equivalent with the automaton of the negation.
Tgba try_wdba(Formula g, const std::vector<std::string>& props, logic::BddManager& bdd,
              PropSet monotone, const TranslateOptions& options, Tgba best) {
  if (best.state_count() <= 1 || best.state_count() > 100 || props.size() > 16) return best;
  if (!g.is_syntactic_obligation()) {
    // Weakened: every state of a component with an accepting cycle accepting. If that accepts
    // a cycle the automaton rejects, the components mix accepting and rejecting behaviour, and
    // (in practice) no weak automaton is smaller: skip the subset construction.
    Tgba weak = best;
    {
      std::vector<std::vector<std::uint32_t>> succ(weak.state_count());
      for (std::size_t s = 0; s < weak.state_count(); ++s)
        for (const TEdge& e : weak.out[s]) succ[s].push_back(e.dst);
      const SccResult scc = strongly_connected(succ, {weak.initial});
      std::vector<bool> good(scc.count, false);
      for (std::size_t s = 0; s < weak.state_count(); ++s)
        if (scc.component[s] != SccResult::kUnreached && weak.accepting[s])
          good[scc.component[s]] = true;
      for (std::size_t s = 0; s < weak.state_count(); ++s)
        if (scc.component[s] != SccResult::kUnreached && good[scc.component[s]])
          weak.accepting[s] = true;
    }
    for (const ltl::LassoWord& w : sample_accepted(weak, 16))
      if (!accepts(best, w)) return best;
  }
  std::optional<WdbaCandidate> cand = wdba_candidate(best);
  if (!cand || cand->automaton.state_count() >= best.state_count()) return best;
  if (intersection_is_empty(best, cand->complement) != true) return best;
  // Cheap refutation first: the candidate accepting a word the translation rejects (typical for
  // recurrence properties, which have no weak deterministic automaton).
  for (const ltl::LassoWord& w : sample_accepted(cand->automaton))
    if (!accepts(best, w)) return best;
  const Formula neg = ltl::simplify(g.arena().make_not(g));
  Tgba not_phi;
  try {
    not_phi = build_sba(neg, props, bdd, 0, options);
  } catch (const UserError&) {  // the negation is too large to translate: keep what we have
    return best;
  }
  if (intersection_is_empty(cand->automaton, not_phi) != true) return best;
  // Guards must stay monotone in the positive-only propositions: widen them, then check that
  // the widened automaton still accepts nothing more.
  Tgba w = cand->automaton;
  bool widened = false;
  if (monotone != 0)
    for (auto& out : w.out)
      for (TEdge& e : out) {
        const logic::Bdd c = bdd.monotone_closure(e.guard, monotone);
        widened |= c != e.guard;
        e.guard = c;
      }
  if (widened && intersection_is_empty(w, not_phi) != true) return best;
  Tgba r = reduce_sba(w, monotone);
  return smaller(r, best) ? r : best;
}

bool empty_language(const Tgba& a) {
  return a.state_count() == 1 && a.out[0].empty();
}

// Whether f takes the same value on a few fixed pseudo-random lasso words: a formula that does
// not cannot be valid or unsatisfiable, and needs no translation to say so.
bool constant_on_samples(Formula f, const std::vector<std::string>& props) {
  std::uint64_t x = 0x2545f4914f6cdd1dull;
  auto next = [&] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  std::optional<bool> first;
  for (int i = 0; i < 24; ++i) {
    ltl::LassoWord w;
    const std::uint64_t m = next() % 4, n = 1 + next() % 4;
    for (std::uint64_t k = 0; k < m; ++k) w.prefix.push_back(next());
    for (std::uint64_t k = 0; k < n; ++k) w.loop.push_back(next());
    const bool v = ltl::evaluate(f, w, props);
    if (first && *first != v) return false;
    first = v;
  }
  return true;
}

// Operands of the top-level And/Or that are valid or unsatisfiable, found by translating them
// (Spot's containment checks, on the operands only): replaced by the constant.
Formula drop_trivial_operands(Formula g, const std::vector<std::string>& props,
                              logic::BddManager& bdd, const TranslateOptions& options) {
  if (!(g.is(Op::kAnd) || g.is(Op::kOr)) || g.arity() > 6) return g;
  ltl::Arena& arena = g.arena();
  std::vector<Formula> kids;
  bool changed = false;
  for (std::size_t i = 0; i < g.arity(); ++i) {
    const Formula c = g[i];
    Formula r = c;
    if (!c.is_literal() && ltl::subformulas(c).size() <= 40 && constant_on_samples(c, props)) {
      try {
        if (empty_language(build_sba(ltl::simplify(arena.make_not(c)), props, bdd, 0, options))) {
          r = arena.tt();
        } else if (empty_language(build_sba(c, props, bdd, 0, options))) {
          r = arena.ff();
        }
      } catch (const UserError&) {  // too large to decide: leave the operand as it is
      }
    }
    changed |= r != c;
    kids.push_back(r);
  }
  if (!changed) return g;
  return ltl::simplify(g.is(Op::kAnd) ? arena.make_and(kids) : arena.make_or(kids));
}

// The recursions below (simplification, implication, the tableau) go as deep as the formula.
Buchi translate_here(Formula f, const std::vector<std::string>& props,
                     const TranslateOptions& options) {
  if (props.size() > static_cast<std::size_t>(kMaxPropositions))
    throw UserError("too many atomic propositions: at most " + std::to_string(kMaxPropositions) +
                    " are supported, the formula has " + std::to_string(props.size()));
  if (f.depth() > ltl::kMaxDepth)
    throw UserError("formula nested too deeply: more than " + std::to_string(ltl::kMaxDepth) +
                    " nested operators");
  Formula g = options.simplify ? ltl::simplify(f) : ltl::nnf(f);
  logic::BddManager bdd(static_cast<int>(props.size()));
  if (options.simplify && options.reduce) g = drop_trivial_operands(g, props, bdd, options);
  const PropSet monotone = positive_only(g, props);
  Tgba best = build_sba(g, props, bdd, monotone, options);
  if (options.reduce) best = try_wdba(g, props, bdd, monotone, options, std::move(best));
  return to_buchi(best, props);
}

}  // namespace

Buchi translate(Formula f, const std::vector<std::string>& props, const TranslateOptions& options) {
  return on_deep_stack([&] { return translate_here(f, props, options); });
}

Buchi translate(const ltl::ParseResult& parsed, const TranslateOptions& options) {
  if (!parsed.ok())
    throw UserError("invalid formula: " + ltl::format_error(parsed.errors.front(), parsed.text));
  return translate(parsed.formula, parsed.props, options);
}

Buchi translate(std::string_view text, const TranslateOptions& options) {
  ltl::Arena arena;
  const ltl::ParseResult parsed = ltl::parse(text, arena);
  return translate(parsed, options);
}

}  // namespace couplet::automata
