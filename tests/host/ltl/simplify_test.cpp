// The simplifier's rules, one table row per rule: the input, the expected result, and a check
// that the two agree on random lasso words (so a wrong row cannot pass by agreeing with a wrong
// rule).
#include <doctest/doctest.h>

#include <string>

#include "host/ltl/evaluate.h"
#include "host/ltl/nnf.h"
#include "host/ltl/parser.h"
#include "host/ltl/printer.h"
#include "host/ltl/simplify.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::ltl;

namespace {

struct SimplifyRow {
  const char* input;
  const char* expected;
};

Formula parse_ok(Arena& a, const char* text) {
  const ParseResult r = parse(text, a);
  INFO(text);
  REQUIRE(r.ok());
  return r.formula;
}

void check_rows(std::initializer_list<SimplifyRow> rows) {
  for (const SimplifyRow& r : rows) {
    SUBCASE(r.input) {
      Arena a;
      const Formula in = parse_ok(a, r.input);
      const Formula want = nnf(parse_ok(a, r.expected));
      const Formula got = simplify(in);
      INFO("simplified to " << to_string(got));
      CHECK(got == want);
      const std::vector<std::string> props{"a", "b", "c", "p0", "p1", "p2"};
      testing::Rng rng(5);
      for (int i = 0; i < 200; ++i) {
        const LassoWord w = testing::random_word(rng, props.size());
        REQUIRE(evaluate(in, w, props) == evaluate(want, w, props));
      }
    }
  }
}

}  // namespace

TEST_CASE("constants fold through every operator") {
  check_rows({
      {"X 1", "1"},     {"X 0", "0"},     {"F 1", "1"},    {"F 0", "0"},     {"G 1", "1"},
      {"G 0", "0"},     {"a U 1", "1"},   {"a U 0", "0"},  {"0 U a", "a"},   {"1 U a", "F a"},
      {"a R 1", "1"},   {"a R 0", "0"},   {"1 R a", "a"},  {"0 R a", "G a"}, {"a W 1", "1"},
      {"1 W a", "1"},   {"a W 0", "G a"}, {"0 W a", "a"},  {"a M 0", "0"},   {"0 M a", "0"},
      {"a M 1", "F a"}, {"1 M a", "a"},   {"a & 1", "a"},  {"a & 0", "0"},   {"a | 0", "a"},
      {"a | 1", "1"},   {"!1", "0"},      {"a -> 1", "1"}, {"0 -> a", "1"},  {"a <-> 1", "a"},
      {"a ^ 0", "a"},
  });
}

TEST_CASE("idempotence and complements") {
  check_rows({
      {"a & b & a", "a & b"},
      {"a | a", "a"},
      {"a U a", "a"},
      {"a R a", "a"},
      {"a W a", "a"},
      {"a M a", "a"},
      {"a & !a", "0"},
      {"a | !a", "1"},
      {"b & a & c & !a", "0"},
      {"!!a", "a"},
  });
}

TEST_CASE("F and G absorption") {
  check_rows({
      {"F F a", "F a"},
      {"G G a", "G a"},
      {"F G F a", "G F a"},
      {"G F G a", "F G a"},
      {"F(a U b)", "F b"},
      {"F(a M b)", "F(a & b)"},
      {"G(a R b)", "G b"},
      {"G(a W b)", "G(a | b)"},
      {"G F a & F a", "G F a"},
      {"F G a | G a", "F G a"},
  });
}

TEST_CASE("X is pushed out of F and G and factored out of binary operators") {
  check_rows({
      {"F X a", "X F a"},
      {"G X a", "X G a"},
      {"X a & X b", "X(a & b)"},
      {"X a | X b", "X(a | b)"},
      {"X a U X b", "X(a U b)"},
      {"X a R X b", "X(a R b)"},
      {"X a W X b", "X(a W b)"},
      {"X a M X b", "X(a M b)"},
      {"G F X a", "G F a"},
      {"X G F a", "G F a"},
      {"X F G a", "F G a"},
  });
}

TEST_CASE("operators of the same shape are merged") {
  check_rows({
      {"G a & G b", "G(a & b)"},
      {"F a | F b", "F(a | b)"},
      {"F G a & F G b", "F G(a & b)"},
      {"G F a | G F b", "G F(a | b)"},
      {"(a U c) & (b U c)", "(a & b) U c"},
      {"(a U b) | (a U c)", "a U (b | c)"},
      {"(a R b) & (a R c)", "a R (b & c)"},
      {"(a R c) | (b R c)", "(a | b) R c"},
      {"(a W c) & (b W c)", "(a & b) W c"},
      {"(a W b) | (a W c)", "a W (b | c)"},
      {"(a M b) & (a M c)", "a M (b & c)"},
      {"(a M c) | (b M c)", "(a | b) M c"},
  });
}

TEST_CASE("until and release nest into each other (ltl2ba's rules)") {
  check_rows({
      {"a U (a U b)", "a U b"},
      {"a U (b U a)", "b U a"},
      {"(a U b) U b", "a U b"},
      {"a R (a R b)", "a R b"},
      {"a R (b R a)", "b R a"},
      {"(a R b) R b", "a R b"},
      {"a W (a W b)", "a W b"},
      {"a W (b W a)", "b W a"},
      {"(a W b) W b", "a W b"},
      {"a U G a", "G a"},
      {"a R F a", "F a"},
      {"a U (b | G a)", "a W b"},
      {"a W (b | G a)", "a W b"},
      {"a R (b & F a)", "a M b"},
      {"a M (b & F a)", "a M b"},
      {"(a U b) | G a", "a W b"},
      {"(a R b) & F a", "a M b"},
      {"F(a & F b) & X !a", "(!a U (a & F b)) & X !a"},
      {"F(a & !b & X F c) & X(!a & b)", "((!a | b) U (a & !b & X F c)) & X(!a & b)"},
      // Not when it would negate a proposition that occurs only positively.
      {"F(a & F b)", "F(a & F b)"},
      {"F(a & X F b) | G !a", "!a W (a & X F b)"},
  });
}

TEST_CASE("pure eventualities and purely universal formulas (Etessami-Holzmann)") {
  check_rows({
      {"a U F b", "F b"},
      {"a U G F b", "G F b"},
      {"a R G b", "G b"},
      {"a R F G b", "F G b"},
      {"G a W b", "G a | b"},
      {"F a M F b", "F a & F b"},
      {"a M G b", "F a & G b"},
      {"F(a | F b)", "F(a | b)"},
      {"F(a & G F b)", "F a & G F b"},
      {"G(a & G b)", "G(a & b)"},
      {"G(a | F G b)", "G a | F G b"},
      {"G(a & X F b)", "G a & G F b"},
      {"G F(a & F b)", "G F a & G F b"},
      {"G F(a & X F b)", "G F a & G F b"},
      {"G(p0 & X F(p1 & X F p2))", "G p0 & G F p1 & G F p2"},
      {"G a & G F b", "G a & G F b"},
      {"F G(a | G b)", "F(G a | G b)"},
      // Final pass: suffix-independent disjuncts wait under a single F.
      {"F G a | G F b", "F(G a | G F b)"},
      {"(G F a & F G b) | (G F b & F G a)", "F((G F a & G b) | (G F b & G a))"},
  });
}

TEST_CASE("syntactic implication (Somenzi-Bloem)") {
  check_rows({
      {"a & (a | b)", "a"},
      {"a | (a & b)", "a"},
      {"G a & a", "G a"},
      {"F a | a", "F a"},
      {"(a U b) & b", "b"},
      {"(a U b) | b", "a U b"},
      {"G a & F !a", "0"},
      {"G a | F !a", "1"},
      {"a U (a | b)", "a | b"},
      {"(a & b) U b", "b"},
      {"!b U b", "F b"},
      {"(a | b) R b", "b"},
      {"a R (a & b)", "a & b"},
      {"!a R a", "G a"},
      {"a W (a | b)", "a | b"},
      {"!b W b", "1"},
      {"(a | b) M b", "b"},
      {"!b M b", "0"},
      {"X a & X X a", "X(a & X a)"},
      {"(b R c) & c", "b R c"},
      {"(a M b) | b", "b"},
  });
}

TEST_CASE(
    "an operand simplifies the others: inside their Boolean structure, and at every instant when "
    "it is universal (or, under |, eventual)") {
  check_rows({
      {"a & (b | (a & c))", "a & (b | c)"},
      {"a | (b & (a | c))", "a | (b & c)"},
      {"G a & F(a & b)", "G a & F b"},
      {"F a | G(!a & b)", "F a | G b"},
      {"F!p0 & F!p2 & ((F!p0 & GF!p1) | (F!p2 & GFp1))", "F!p0 & F!p2"},
  });
}

TEST_CASE("results are in negation normal form") {
  check_rows({
      {"!(a U b)", "!a R !b"},
      {"!(a R b)", "!a U !b"},
      {"!(a W b)", "!a M !b"},
      {"!(a M b)", "!a W !b"},
      {"!(a -> b)", "a & !b"},
      {"!G a", "F !a"},
      {"!F a", "G !a"},
      {"!X a", "X !a"},
      {"a <-> b", "(a & b) | (!a & !b)"},
      {"a ^ b", "(a & !b) | (!a & b)"},
  });
}

TEST_CASE("syntactic implication is sound on its own") {
  Arena a;
  CHECK(syntactically_implies(parse_ok(a, "G a"), parse_ok(a, "F a")));
  CHECK(syntactically_implies(parse_ok(a, "a U b"), parse_ok(a, "F b")));
  CHECK(syntactically_implies(parse_ok(a, "X G a"), parse_ok(a, "F a")));
  CHECK(syntactically_implies(parse_ok(a, "a M b"), parse_ok(a, "a R b")));
  CHECK_FALSE(syntactically_implies(parse_ok(a, "F a"), parse_ok(a, "G a")));
  CHECK_FALSE(syntactically_implies(parse_ok(a, "a"), parse_ok(a, "X a")));
  CHECK_FALSE(syntactically_implies(parse_ok(a, "a R b"), parse_ok(a, "a M b")));
}

TEST_CASE("without implication rules only the structural rules apply") {
  Arena a;
  SimplifyOptions o;
  o.implication_rules = false;
  CHECK(simplify(parse_ok(a, "a & (a | b)"), o) == parse_ok(a, "a & (a | b)"));
  CHECK(simplify(parse_ok(a, "F F a"), o) == parse_ok(a, "F a"));
}
