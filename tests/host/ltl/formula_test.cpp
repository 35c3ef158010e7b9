// Hash-consing and the syntactic properties every node carries.
#include <doctest/doctest.h>

#include "host/ltl/nnf.h"
#include "host/ltl/parser.h"
#include "host/ltl/printer.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::ltl;

namespace {
Formula p(Arena& a, const char* text) {
  const ParseResult r = parse(text, a);
  REQUIRE(r.ok());
  return r.formula;
}
}  // namespace

TEST_CASE("equal subformulas are one node") {
  Arena a;
  const Formula f = p(a, "(a U b) & G(a U b)");
  CHECK(f.is(Op::kAnd));
  const Formula u = f[0].is(Op::kUntil) ? f[0] : f[1];
  const Formula g = f[0].is(Op::kGlobally) ? f[0] : f[1];
  CHECK(g[0].node() == u.node());
  CHECK(p(a, "a U b") == u);
  const std::size_t before = a.node_count();
  CHECK(p(a, "G(a U b) & (a U b)") == f);
  CHECK(a.node_count() == before);
}

TEST_CASE("And and Or are flattened, sorted and deduplicated") {
  Arena a;
  CHECK(p(a, "a & b") == p(a, "b & a"));
  CHECK(p(a, "(a & b) & c") == p(a, "a & (b & c)"));
  CHECK(p(a, "a | b | a") == p(a, "b | a"));
  CHECK(p(a, "a & b & c").arity() == 3);
  CHECK(p(a, "a & 1") == a.ap("a"));
  CHECK(p(a, "a & 0") == a.ff());
  CHECK(p(a, "a | 1") == a.tt());
  CHECK(p(a, "!!a") == a.ap("a"));
  CHECK(p(a, "F F a") != p(a, "F a"));  // left to the simplifier
}

TEST_CASE("children always have smaller ids, so id order is a bottom-up order") {
  Arena a;
  testing::Rng rng(3);
  const std::vector<std::string> props{"a", "b", "c"};
  for (int i = 0; i < 200; ++i) {
    const Formula f = testing::random_formula(rng, a, props, 5);
    const std::vector<Formula> subs = subformulas(f);
    CHECK(subs.back() == f);
    for (Formula g : subs)
      for (std::size_t c = 0; c < g.arity(); ++c) CHECK(g[c].id() < g.id());
  }
}

TEST_CASE("depth counts nested operators") {
  Arena a;
  CHECK(p(a, "a").depth() == 0);
  CHECK(p(a, "X X a").depth() == 2);
  CHECK(p(a, "(a & b) U X c").depth() == 2);
}

TEST_CASE("eventual, universal and the syntactic classes") {
  Arena a;
  CHECK(p(a, "F a").is_eventual());
  CHECK(p(a, "b U F a").is_eventual());
  CHECK_FALSE(p(a, "F a U b").is_eventual());
  CHECK(p(a, "G a").is_universal());
  CHECK(p(a, "G F a").is_suffix_independent());
  CHECK(p(a, "F G a").is_suffix_independent());
  CHECK_FALSE(p(a, "a").is_eventual());
  CHECK(p(a, "G(a -> X b)").is_syntactic_safety());
  CHECK(p(a, "a U (b & X c)").is_syntactic_guarantee());
  CHECK(p(a, "G a | F b").is_syntactic_obligation());
  CHECK_FALSE(p(a, "G F a").is_syntactic_obligation());
  CHECK(p(a, "!(a U b)").is_syntactic_safety());
  CHECK(p(a, "F a -> G b").is_syntactic_safety());
}

TEST_CASE("negation normal form keeps the semantics and leaves negations on propositions only") {
  Arena a;
  testing::Rng rng(11);
  const std::vector<std::string> props{"a", "b", "c"};
  for (int i = 0; i < 300; ++i) {
    const Formula f = testing::random_formula(rng, a, props, 5);
    const Formula g = nnf(f), ng = negated_nnf(f);
    CHECK(is_nnf(g));
    CHECK(is_nnf(ng));
    for (int w = 0; w < 20; ++w) {
      const LassoWord word = testing::random_word(rng, props.size());
      const bool v = evaluate(f, word, props);
      REQUIRE(evaluate(g, word, props) == v);
      REQUIRE(evaluate(ng, word, props) == !v);
    }
  }
  CHECK_FALSE(is_nnf(p(a, "!(a & b)")));
  CHECK(is_nnf(p(a, "!a & b")));
}
