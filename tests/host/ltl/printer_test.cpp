// Printing in Spot's and Spin's syntax, and parsing the output back to the same formula.
#include <doctest/doctest.h>

#include "host/ltl/parser.h"
#include "host/ltl/printer.h"
#include "host/util/error.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::ltl;

namespace {
Formula pf(Arena& a, const char* text) {
  const ParseResult r = parse(text, a);
  REQUIRE(r.ok());
  return r.formula;
}
}  // namespace

TEST_CASE("Spot and Spin spellings") {
  Arena a;
  const Formula f = pf(a, "G(a -> F b) & (c U !d)");
  CHECK(to_string(f, Syntax::kSpot) == "G(a -> Fb) & (c U !d)");
  CHECK(to_string(f, Syntax::kSpin) == "[](a -> <>b) && (c U !d)");
  CHECK(to_string(pf(a, "a R b"), Syntax::kSpin) == "a V b");
  CHECK(to_string(pf(a, "a | X false"), Syntax::kSpot) == "a | X0");
  CHECK(to_string(pf(a, "a & X true"), Syntax::kSpin) == "a && X true");
  // Spin has neither M nor xor: they are written with U and <->.
  CHECK(to_string(pf(a, "a M b"), Syntax::kSpin) == "b U (a && b)");
  CHECK(to_string(pf(a, "a ^ b"), Syntax::kSpin) == "!(a <-> b)");
  CHECK(to_string(pf(a, "\"odd name\" & \"X\""), Syntax::kSpot) == "\"odd name\" & \"X\"");
}

TEST_CASE("printing then parsing gives back the same node, in both syntaxes") {
  Arena a;
  testing::Rng rng(42);
  const std::vector<std::string> props{"a", "b", "c_1", "two words", "G"};
  for (int i = 0; i < 500; ++i) {
    const Formula f = testing::random_formula(rng, a, props, 6);
    for (Syntax s : {Syntax::kSpot, Syntax::kSpin}) {
      const std::string text = to_string(f, s);
      const ParseResult r = parse(text, a);
      INFO(text);
      REQUIRE(r.ok());
      if (s == Syntax::kSpot) {
        CHECK(r.formula == f);
      } else {  // M and xor are rewritten; the meaning stays
        for (int w = 0; w < 10; ++w) {
          const LassoWord word = testing::random_word(rng, props.size());
          CHECK(evaluate(r.formula, word, props) == evaluate(f, word, props));
        }
      }
    }
  }
}

TEST_CASE("a formula of any depth prints without recursion") {
  Arena a;
  Formula f = a.ap("a");
  for (int i = 0; i < 100000; ++i) f = a.next(f);
  const std::string text = to_string(f);
  CHECK(text.size() == 100001);
  CHECK(text.substr(0, 3) == "XXX");
  CHECK(text.back() == 'a');
}

TEST_CASE("Spin text that would grow past the bound is refused: nested M doubles it per level") {
  Arena a;
  std::string text = "b";
  for (int i = 0; i < 30; ++i) {
    std::string outer = "a";
    outer += std::to_string(i);
    outer += " M (";
    outer += text;
    outer += ')';
    text = std::move(outer);
  }
  const Formula f = pf(a, text.c_str());
  // Spot's syntax writes every node once.
  CHECK(to_string(f).size() < 400);
  // Spin's writes a M b as b U (a && b): 2^30 copies of the innermost b.
  CHECK_THROWS_WITH_AS((void)to_string(f, Syntax::kSpin),
                       doctest::Contains("too large to print in Spin's syntax"), UserError);
  // A few levels print.
  CHECK(to_string(pf(a, "a0 M (a1 M (a2 M b))"), Syntax::kSpin).size() < 200);
}
