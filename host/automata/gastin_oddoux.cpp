#include "host/automata/gastin_oddoux.h"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "host/util/error.h"

namespace couplet::automata {

namespace {

using ltl::Formula;
using ltl::Op;

// A set of VWAA states as a bitset of fixed width; up to 128 states without a heap block.
class StateSet {
 public:
  StateSet() = default;
  explicit StateSet(std::size_t words) : n_(words) {
    if (n_ > kInline) heap_.assign(n_, 0);
  }

  void set(std::size_t i) { data()[i / 64] |= std::uint64_t{1} << (i % 64); }
  void reset(std::size_t i) { data()[i / 64] &= ~(std::uint64_t{1} << (i % 64)); }
  [[nodiscard]] bool test(std::size_t i) const { return (data()[i / 64] >> (i % 64)) & 1u; }
  void unite(const StateSet& o) {
    for (std::size_t k = 0; k < n_; ++k) data()[k] |= o.data()[k];
  }
  [[nodiscard]] bool intersects(const StateSet& o) const {
    for (std::size_t k = 0; k < n_; ++k)
      if (data()[k] & o.data()[k]) return true;
    return false;
  }
  [[nodiscard]] bool subset_of(const StateSet& o) const {
    for (std::size_t k = 0; k < n_; ++k)
      if (data()[k] & ~o.data()[k]) return false;
    return true;
  }
  bool operator==(const StateSet& o) const {
    for (std::size_t k = 0; k < n_; ++k)
      if (data()[k] != o.data()[k]) return false;
    return true;
  }
  [[nodiscard]] std::size_t words() const { return n_; }
  [[nodiscard]] const std::uint64_t* data() const { return n_ > kInline ? heap_.data() : inline_; }

 private:
  static constexpr std::size_t kInline = 2;
  std::uint64_t* data() { return n_ > kInline ? heap_.data() : inline_; }

  std::size_t n_ = 0;
  std::uint64_t inline_[kInline] = {0, 0};
  std::vector<std::uint64_t> heap_;
};

struct StateSetHash {
  std::size_t operator()(const StateSet& s) const {
    std::size_t h = 0x9e3779b97f4a7c15ull;
    for (std::size_t k = 0; k < s.words(); ++k) h = (h ^ s.data()[k]) * 0x100000001b3ull;
    return h;
  }
};

// "Read a letter satisfying cube, then satisfy every state of `to`"; `fulfilled` holds the
// eventualities whose own transition was chosen to leave them (their obligation is met now).
struct ATrans {
  Cube cube;
  StateSet to;
  StateSet fulfilled;
};
using Trans = std::vector<ATrans>;

// t is at least as good as u: weaker or equal letters, fewer obligations, more fulfilled.
bool dominates(const ATrans& t, const ATrans& u) {
  return u.cube.implies(t.cube) && t.to.subset_of(u.to) && u.fulfilled.subset_of(t.fulfilled);
}

void prune(Trans& ts) {
  std::vector<bool> gone(ts.size(), false);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (gone[i]) continue;
    for (std::size_t j = 0; j < ts.size(); ++j) {
      if (i == j || gone[j]) continue;
      if (dominates(ts[i], ts[j])) gone[j] = true;  // equal pairs: the first one stays
    }
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (!gone[i]) {
      if (k != i) ts[k] = std::move(ts[i]);
      ++k;
    }
  ts.resize(k);
}

class Builder {
 public:
  Builder(Formula phi, const std::vector<std::string>& props, logic::BddManager& bdd,
          const TranslationLimits& limits, bool delay_choice)
      : phi_(phi), bdd_(bdd), limits_(limits), delay_choice_(delay_choice) {
    for (std::size_t i = 0; i < props.size(); ++i) bit_.emplace(props[i], static_cast<int>(i));
    if (delay_choice_)
      for (Formula g : ltl::subformulas(phi))
        if (g.is(Op::kNext)) mark_delayed(g[0]);
    for (Formula g : ltl::subformulas(phi)) {
      if (g.is(Op::kAnd) || g.is_constant()) continue;
      if (g.is(Op::kOr) && !delayed_.count(g.id())) continue;
      index_.emplace(g.id(), states_.size());
      states_.push_back(g);
      if (g.is(Op::kFinally) || g.is(Op::kUntil) || g.is(Op::kStrongRelease)) {
        if (eventualities_.size() >= static_cast<std::size_t>(kMaxAcceptanceSets))
          throw UserError("formula too large to translate: more than " +
                          std::to_string(kMaxAcceptanceSets) +
                          " eventualities (F, U, M subformulas)");
        eventualities_.push_back(states_.size() - 1);
      }
    }
    words_ = std::max<std::size_t>(1, (states_.size() + 63) / 64);
    delta_state_.resize(states_.size());
  }

  Tgba build() {
    Tgba a;
    a.bdd = &bdd_;
    a.num_sets = static_cast<int>(eventualities_.size());
    const std::vector<StateSet> init = bar(phi_);
    if (init.empty()) {  // syntactically false: one state, no run
      a.out.resize(1);
      return a;
    }
    std::unordered_map<StateSet, std::uint32_t, StateSetHash> ids;
    std::vector<StateSet> configs;
    auto id_of = [&](const StateSet& s) {
      auto [it, fresh] = ids.emplace(s, static_cast<std::uint32_t>(configs.size()));
      if (fresh) {
        configs.push_back(s);
        if (configs.size() > limits_.max_states)
          throw UserError("formula too large to translate: the automaton exceeds " +
                          std::to_string(limits_.max_states) + " states");
      }
      return it->second;
    };
    bool virtual_initial = false;
    if (init.size() == 1) {
      id_of(canonical(init[0]));
    } else {
      // Several initial configurations: a fresh initial state reads delta(phi); it is never
      // entered again, so the marks on its edges do not matter.
      virtual_initial = true;
      configs.push_back(empty());
    }
    a.initial = 0;
    for (std::size_t c = 0; c < configs.size(); ++c) {
      Trans ts = (c == 0 && virtual_initial) ? delta(phi_) : config_delta(configs[c]);
      std::vector<std::pair<ATrans, Marks>> marked;
      marked.reserve(ts.size());
      for (ATrans& t : ts) {
        const Marks m = marks(t);
        marked.emplace_back(std::move(t), m);
      }
      prune_marked(marked);
      // One edge per (target, marks).
      std::map<std::pair<std::uint32_t, Marks>, logic::Bdd> edges;
      for (auto& [t, m] : marked) {
        const std::uint32_t dst = id_of(canonical(t.to));
        auto [it, fresh] = edges.emplace(std::make_pair(dst, m), logic::kBddFalse);
        it->second = bdd_.bdd_or(it->second, bdd_.cube(t.cube));
      }
      std::vector<TEdge> out;
      for (const auto& [key, g] : edges) out.push_back({key.first, g, key.second});
      if (a.out.size() <= c) a.out.resize(c + 1);
      a.out[c] = std::move(out);
    }
    a.out.resize(configs.size());
    return a;
  }

 private:
  StateSet empty() const { return StateSet(words_); }

  // The disjunctions an X operand is made of (through conjunctions): those become states.
  void mark_delayed(Formula f) {
    if (f.is(Op::kOr)) {
      delayed_.insert(f.id());
    } else if (f.is(Op::kAnd)) {
      for (std::size_t i = 0; i < f.arity(); ++i) mark_delayed(f[i]);
    }
  }

  // The configurations of a conjunction: every union of one from each side, minimal ones only.
  std::vector<StateSet> conjoin(const std::vector<StateSet>& r, const std::vector<StateSet>& k) {
    count(r.size() * k.size());
    check_list(r.size() * k.size());
    std::vector<StateSet> next;
    for (const StateSet& x : r)
      for (const StateSet& y : k) {
        StateSet z = x;
        z.unite(y);
        next.push_back(std::move(z));
      }
    return minimal(std::move(next));
  }

  // bar for the operand of X: a delayed disjunction stays whole.
  std::vector<StateSet> bar_next(Formula f) {
    if (f.is(Op::kOr) && delayed_.count(f.id())) {
      StateSet s = empty();
      s.set(index_.at(f.id()));
      return {s};
    }
    if (!f.is(Op::kAnd) || !delay_choice_) return bar(f);
    std::vector<StateSet> r{empty()};
    for (std::size_t i = 0; i < f.arity(); ++i) {
      r = conjoin(r, bar_next(f[i]));
    }
    return r;
  }

  // g absorbs f when delta(g) x delta(f) = delta(g): then any configuration holding g has the
  // same transitions with or without f, so f can be left out of it (the two are bisimilar).
  bool absorbs(std::size_t g, std::size_t f) {
    const std::uint64_t key = static_cast<std::uint64_t>(g) * states_.size() + f;
    if (auto it = absorbs_memo_.find(key); it != absorbs_memo_.end()) return it->second;
    const Trans& dg = delta_state(g);
    const Trans& df = delta_state(f);
    count(dg.size() * df.size());
    // The pruned product equals delta(g) exactly when (1) every t of delta(g) is its own
    // product with some u of delta(f), and (2) every product is dominated by some t.
    bool ok = true;
    for (const ATrans& t : dg) {
      bool found = false;
      for (const ATrans& u : df)
        if (t.cube.implies(u.cube) && u.to.subset_of(t.to) && u.fulfilled.subset_of(t.fulfilled)) {
          found = true;
          break;
        }
      if (!found) {
        ok = false;
        break;
      }
    }
    for (std::size_t i = 0; ok && i < dg.size(); ++i)
      for (const ATrans& u : df) {
        const Cube c = dg[i].cube & u.cube;
        if (c.is_false()) continue;
        if (u.fulfilled.subset_of(dg[i].fulfilled)) continue;  // dominated by dg[i] itself
        ATrans w{c, dg[i].to, dg[i].fulfilled};
        w.to.unite(u.to);
        w.fulfilled.unite(u.fulfilled);
        bool covered = false;
        for (const ATrans& t : dg)
          if (dominates(t, w)) {
            covered = true;
            break;
          }
        if (!covered) {
          ok = false;
          break;
        }
      }
    absorbs_memo_.emplace(key, ok);
    return ok;
  }

  // The configuration without the states that others in it absorb. Edges keep the marks their
  // full target gives them and go to this bisimilar, smaller one.
  StateSet canonical(const StateSet& c) {
    if (auto it = canonical_memo_.find(c); it != canonical_memo_.end()) return it->second;
    StateSet r = c;
    std::vector<std::size_t> members;
    for (std::size_t q = 0; q < states_.size(); ++q)
      if (c.test(q)) members.push_back(q);
    if (members.size() > 1)
      for (std::size_t f : members)
        for (std::size_t g : members)
          if (g != f && r.test(g) && absorbs(g, f)) {
            r.reset(f);
            break;
          }
    canonical_memo_.emplace(c, r);
    return r;
  }

  void check_list(std::size_t n) const {
    if (n > limits_.max_list)
      throw UserError("formula too large to translate: a state would need more than " +
                      std::to_string(limits_.max_list) + " transitions");
  }

  void count(std::size_t n) {
    generated_ += n;
    if (generated_ > limits_.max_transitions)
      throw UserError("formula too large to translate: more than " +
                      std::to_string(limits_.max_transitions) +
                      " transition combinations (the automaton would be too big)");
  }

  Cube literal(Formula f) {
    const bool negated = f.is(Op::kNot);
    const std::string& name = negated ? f[0].name() : f.name();
    const auto it = bit_.find(name);
    if (it == bit_.end()) throw std::logic_error("proposition '" + name + "' not in the list");
    const PropSet b = PropSet{1} << it->second;
    return negated ? Cube{0, b} : Cube{b, 0};
  }

  Trans product(const Trans& x, const Trans& y) {
    count(x.size() * y.size());
    check_list(x.size() * y.size());
    Trans r;
    r.reserve(x.size() * y.size());
    for (const ATrans& s : x)
      for (const ATrans& t : y) {
        const Cube c = s.cube & t.cube;
        if (c.is_false()) continue;
        ATrans u{c, s.to, s.fulfilled};
        u.to.unite(t.to);
        u.fulfilled.unite(t.fulfilled);
        r.push_back(std::move(u));
      }
    // Both operands are antichains; when they share no proposition and no state, neither can
    // their products dominate one another (e.g. the F's of G F a & G F b & ...), and the
    // quadratic pruning is skipped.
    if (!independent(x, y)) prune(r);
    return r;
  }

  bool independent(const Trans& x, const Trans& y) const {
    PropSet vx = 0, vy = 0;
    StateSet sx = empty(), sy = empty();
    for (const ATrans& t : x) {
      vx |= t.cube.pos | t.cube.neg;
      sx.unite(t.to);
      sx.unite(t.fulfilled);
    }
    for (const ATrans& t : y) {
      vy |= t.cube.pos | t.cube.neg;
      sy.unite(t.to);
      sy.unite(t.fulfilled);
    }
    return (vx & vy) == 0 && !sx.intersects(sy);
  }

  Trans unite(Trans x, const Trans& y) {
    check_list(x.size() + y.size());
    x.insert(x.end(), y.begin(), y.end());
    prune(x);
    return x;
  }

  Trans self_loop(std::size_t q) {
    ATrans t{{}, empty(), empty()};
    t.to.set(q);
    return {t};
  }

  Trans with_fulfilled(Trans ts, std::size_t q) {
    for (ATrans& t : ts) t.fulfilled.set(q);
    return ts;
  }

  // The disjunctive normal form of f over VWAA states (bar in Gastin-Oddoux).
  const std::vector<StateSet>& bar(Formula f) {
    if (auto it = bar_memo_.find(f.id()); it != bar_memo_.end()) return it->second;
    std::vector<StateSet> r;
    switch (f.op()) {
      case Op::kTrue:
        r.push_back(empty());
        break;
      case Op::kFalse:
        break;
      case Op::kAnd: {
        r.push_back(empty());
        for (std::size_t i = 0; i < f.arity(); ++i) {
          r = conjoin(r, bar(f[i]));
        }
        break;
      }
      case Op::kOr:
        for (std::size_t i = 0; i < f.arity(); ++i) {
          const std::vector<StateSet> k = bar(f[i]);
          check_list(r.size() + k.size());
          r.insert(r.end(), k.begin(), k.end());
        }
        r = minimal(std::move(r));
        break;
      default: {
        StateSet s = empty();
        s.set(index_.at(f.id()));
        r.push_back(std::move(s));
      }
    }
    return bar_memo_.emplace(f.id(), std::move(r)).first->second;
  }

  // Drops configurations that contain another one (they only add obligations).
  static std::vector<StateSet> minimal(std::vector<StateSet> v) {
    std::vector<bool> gone(v.size(), false);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (gone[i]) continue;
      for (std::size_t j = 0; j < v.size(); ++j)
        if (i != j && !gone[j] && v[i].subset_of(v[j])) gone[j] = true;
    }
    std::vector<StateSet> r;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!gone[i]) r.push_back(std::move(v[i]));
    return r;
  }

  // delta of any formula: states by their own transitions, And/Or by product and union.
  Trans delta(Formula f) {
    switch (f.op()) {
      case Op::kTrue:
        return {ATrans{{}, empty(), empty()}};
      case Op::kFalse:
        return {};
      case Op::kAnd: {
        Trans r = delta(f[0]);
        for (std::size_t i = 1; i < f.arity(); ++i) r = product(r, delta(f[i]));
        return r;
      }
      case Op::kOr: {
        if (delayed_.count(f.id())) return delta_state(index_.at(f.id()));
        Trans r;
        for (std::size_t i = 0; i < f.arity(); ++i) r = unite(std::move(r), delta(f[i]));
        return r;
      }
      default:
        return delta_state(index_.at(f.id()));
    }
  }

  const Trans& delta_state(std::size_t q) {
    if (delta_state_[q]) return *delta_state_[q];
    const Formula f = states_[q];
    Trans r;
    switch (f.op()) {
      case Op::kAp:
      case Op::kNot:
        r.push_back({literal(f), empty(), empty()});
        break;
      case Op::kNext:
        for (const StateSet& e : bar_next(f[0])) r.push_back({{}, e, empty()});
        break;
      case Op::kOr:  // a delayed disjunction: the union of its disjuncts'
        for (std::size_t i = 0; i < f.arity(); ++i) r = unite(std::move(r), delta(f[i]));
        break;
      case Op::kFinally:  // F a = a | X F a
        r = unite(with_fulfilled(delta(f[0]), q), self_loop(q));
        break;
      case Op::kGlobally:  // G a = a & X G a
        r = product(delta(f[0]), self_loop(q));
        break;
      case Op::kUntil:  // a U b = b | (a & X(a U b))
        r = unite(with_fulfilled(delta(f[1]), q), product(delta(f[0]), self_loop(q)));
        break;
      case Op::kWeakUntil:  // a W b = b | (a & X(a W b))
        r = unite(delta(f[1]), product(delta(f[0]), self_loop(q)));
        break;
      case Op::kRelease:  // a R b = (a & b) | (b & X(a R b))
        r = unite(product(delta(f[0]), delta(f[1])), product(delta(f[1]), self_loop(q)));
        break;
      case Op::kStrongRelease:  // a M b = (a & b) | (b & X(a M b))
        r = unite(with_fulfilled(product(delta(f[0]), delta(f[1])), q),
                  product(delta(f[1]), self_loop(q)));
        break;
      default:
        throw std::logic_error("translation needs a formula in negation normal form");
    }
    delta_state_[q] = std::move(r);
    return *delta_state_[q];
  }

  Trans config_delta(const StateSet& c) {
    Trans r{ATrans{{}, empty(), empty()}};
    for (std::size_t q = 0; q < states_.size(); ++q) {
      if (!c.test(q)) continue;
      r = product(r, delta_state(q));
      if (r.empty()) break;
    }
    return r;
  }

  // T_f holds when f is not owed any more, when its own transition was chosen to leave it, or
  // (Gastin-Oddoux's definition) when some leaving transition of f fits inside this one.
  Marks marks(const ATrans& t) {
    Marks m = 0;
    for (std::size_t k = 0; k < eventualities_.size(); ++k) {
      const std::size_t f = eventualities_[k];
      bool in = !t.to.test(f) || t.fulfilled.test(f);
      if (!in) {
        for (const ATrans& e : delta_state(f)) {
          if (e.to.test(f)) continue;
          if (t.cube.implies(e.cube) && e.to.subset_of(t.to)) {
            in = true;
            break;
          }
        }
      }
      if (in) m |= Marks{1} << k;
    }
    return m;
  }

  static void prune_marked(std::vector<std::pair<ATrans, Marks>>& ts) {
    std::vector<bool> gone(ts.size(), false);
    for (std::size_t i = 0; i < ts.size(); ++i) {
      if (gone[i]) continue;
      for (std::size_t j = 0; j < ts.size(); ++j) {
        if (i == j || gone[j]) continue;
        const auto& [t, mt] = ts[i];
        const auto& [u, mu] = ts[j];
        if (u.cube.implies(t.cube) && t.to.subset_of(u.to) && (mu & ~mt) == 0) gone[j] = true;
      }
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < ts.size(); ++i)
      if (!gone[i]) {
        if (k != i) ts[k] = std::move(ts[i]);
        ++k;
      }
    ts.resize(k);
  }

  Formula phi_;
  logic::BddManager& bdd_;
  TranslationLimits limits_;
  bool delay_choice_ = false;
  std::unordered_set<std::uint32_t> delayed_;  // ids of the disjunctions that are states
  std::unordered_map<std::string, int> bit_;
  std::vector<Formula> states_;
  std::unordered_map<std::uint32_t, std::size_t> index_;
  std::vector<std::size_t> eventualities_;
  std::size_t words_ = 1;
  std::vector<std::optional<Trans>> delta_state_;
  std::unordered_map<std::uint32_t, std::vector<StateSet>> bar_memo_;
  std::size_t generated_ = 0;
  std::unordered_map<std::uint64_t, bool> absorbs_memo_;
  std::unordered_map<StateSet, StateSet, StateSetHash> canonical_memo_;
};

}  // namespace

Tgba gastin_oddoux(ltl::Formula phi, const std::vector<std::string>& props, logic::BddManager& bdd,
                   const TranslationLimits& limits, bool delay_choice) {
  return Builder(phi, props, bdd, limits, delay_choice).build();
}

}  // namespace couplet::automata
