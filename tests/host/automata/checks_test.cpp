// The machinery that proves a candidate automaton equivalent before it is used: product
// emptiness, sampled lassos, and the weak deterministic candidate for obligations.
#include <doctest/doctest.h>

#include "host/automata/emptiness.h"
#include "host/automata/lasso.h"
#include "host/automata/reduce.h"
#include "host/automata/translate.h"
#include "host/automata/wdba.h"
#include "host/ltl/parser.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::automata;

namespace {
Buchi tr(const ltl::Formula f, const std::vector<std::string>& props) {
  return translate(f, props);
}
}  // namespace

TEST_CASE("a formula and its negation never share a word; a formula and itself do unless empty") {
  testing::Rng rng(31);
  const std::vector<std::string> props{"a", "b", "c"};
  for (int i = 0; i < 300; ++i) {
    ltl::Arena arena;
    const ltl::Formula f = testing::random_formula(rng, arena, props, 4);
    logic::BddManager bdd(3);
    const Tgba a = from_buchi(tr(f, props), bdd);
    const Tgba na = from_buchi(tr(arena.make_not(f), props), bdd);
    CHECK(intersection_is_empty(a, na) == true);
    const bool empty = a.state_count() == 1 && a.out[0].empty();
    CHECK(intersection_is_empty(a, a) == empty);
  }
}

TEST_CASE("sampled lassos are accepted by the automaton they come from") {
  testing::Rng rng(32);
  const std::vector<std::string> props{"a", "b"};
  int words = 0;
  for (int i = 0; i < 200; ++i) {
    ltl::Arena arena;
    const ltl::Formula f = testing::random_formula(rng, arena, props, 4);
    const Buchi b = tr(f, props);
    logic::BddManager bdd(2);
    const Tgba a = from_buchi(b, bdd);
    for (const ltl::LassoWord& w : sample_accepted(a)) {
      ++words;
      CHECK(accepts(a, w));
      CHECK(accepts(b, w));
      CHECK(ltl::evaluate(f, w, props));
    }
  }
  CHECK(words > 100);
}

TEST_CASE("the weak deterministic candidate of an obligation is deterministic and equivalent") {
  for (const char* text :
       {"G a | F b", "a U (b & X c)", "(a U b) | (b U (c U a))", "G(a -> X b)"}) {
    SUBCASE(text) {
      ltl::Arena arena;
      const ltl::ParseResult p = ltl::parse(text, arena);
      REQUIRE(p.ok());
      TranslateOptions raw;
      raw.reduce = false;
      logic::BddManager bdd(static_cast<int>(p.props.size()));
      const Tgba a = from_buchi(translate(p, raw), bdd);
      const Tgba na = from_buchi(translate(arena.make_not(p.formula), p.props, raw), bdd);
      const std::optional<WdbaCandidate> w = wdba_candidate(a);
      REQUIRE(w.has_value());
      for (const auto& out : w->automaton.out)
        for (std::size_t i = 0; i < out.size(); ++i)
          for (std::size_t j = i + 1; j < out.size(); ++j)
            CHECK(bdd.bdd_and(out[i].guard, out[j].guard) == logic::kBddFalse);
      for (const auto& out : w->complement.out) {  // complete
        logic::Bdd all = logic::kBddFalse;
        for (const TEdge& e : out) all = bdd.bdd_or(all, e.guard);
        CHECK(all == logic::kBddTrue);
      }
      CHECK(intersection_is_empty(w->automaton, na) == true);
      CHECK(intersection_is_empty(a, w->complement) == true);
    }
  }
}

TEST_CASE("a recurrence property's candidate is refuted") {
  ltl::Arena arena;
  const ltl::ParseResult p = ltl::parse("G F a", arena);
  logic::BddManager bdd(1);
  const Tgba a = from_buchi(translate(p), bdd);
  const std::optional<WdbaCandidate> w = wdba_candidate(a);
  REQUIRE(w.has_value());
  bool refuted = false;
  for (const ltl::LassoWord& word : sample_accepted(w->automaton))
    if (!accepts(a, word)) refuted = true;
  CHECK(refuted);
}

TEST_CASE("merging states that simulate each other backwards keeps the language") {
  testing::Rng rng(33);
  const std::vector<std::string> props{"a", "b", "c"};
  TranslateOptions raw;
  raw.reduce = false;
  int merged = 0, words = 0;
  for (int i = 0; i < 300; ++i) {
    ltl::Arena arena;
    const ltl::Formula f = testing::random_formula(rng, arena, props, 5);
    CAPTURE(i);
    logic::BddManager bdd(3);
    const Tgba a = from_buchi(translate(f, props, raw), bdd);
    const Tgba na = from_buchi(translate(arena.make_not(f), props, raw), bdd);
    const Tgba r = backward_simulation_reduce(a);
    CHECK(r.state_count() <= a.state_count());
    merged += r.state_count() < a.state_count() ? 1 : 0;
    // Nothing more (no word of the negation), nothing less (every sampled word of the original).
    CHECK(intersection_is_empty(r, na) == true);
    for (const ltl::LassoWord& w : sample_accepted(a, 8)) {
      ++words;
      CHECK(accepts(r, w));
    }
  }
  CHECK(merged > 10);  // the reduction does something on unreduced translations
  CHECK(words > 100);
}

TEST_CASE("two states entered on the same letters from the same states become one") {
  // 0 -a-> 1, 0 -a-> 2, 1 -b-> 3, 2 -c-> 3, 3 -true-> 3 (3 accepting): 1 and 2 have the same
  // past and different futures (forward simulation keeps them apart).
  logic::BddManager bdd(3);
  const logic::Bdd a = bdd.var(0), b = bdd.var(1), c = bdd.var(2);
  Tgba t;
  t.bdd = &bdd;
  t.num_sets = 1;
  t.state_based = true;
  t.accepting = {false, false, false, true};
  t.out = {{{1, a, 0}, {2, a, 0}}, {{3, b, 0}}, {{3, c, 0}}, {{3, logic::kBddTrue, 1}}};
  CHECK(simulation_reduce(t, 0).state_count() == 4);
  const Tgba r = backward_simulation_reduce(t);
  REQUIRE(r.state_count() == 3);
  CHECK(r.accepting == std::vector<bool>{false, false, true});
  REQUIRE(r.out[0].size() == 1);
  REQUIRE(r.out[1].size() == 1);
  CHECK(r.out[1][0].guard == bdd.bdd_or(b, c));  // the merged state goes on on b or c
  // Entered on different letters, the two pasts differ: nothing merges.
  t.out[0][1].guard = b;
  CHECK(backward_simulation_reduce(t).state_count() == 4);
}
