// The oracle on hand-checked lasso words: prefix, loop, fixpoints over the loop.
#include <doctest/doctest.h>

#include "host/ltl/evaluate.h"
#include "host/ltl/parser.h"

using namespace couplet;
using namespace couplet::ltl;

namespace {
constexpr PropSet A = 1, B = 2;  // bit 0 = a, bit 1 = b

bool holds(const char* text, LassoWord w) {
  Arena arena;
  const ParseResult r = parse(text, arena);
  REQUIRE(r.ok());
  const std::vector<std::string> props{"a", "b"};
  return evaluate(r.formula, w, props);
}
}  // namespace

TEST_CASE("evaluation on lasso words") {
  const LassoWord aab = {{A, A}, {B}};         // a a (b)^ω
  const LassoWord alternating = {{}, {A, 0}};  // (a ∅)^ω
  const LassoWord b_then_a = {{B}, {A}};       // b (a)^ω
  const LassoWord ab_both = {{}, {A | B}};     // (ab)^ω
  CHECK(holds("a", aab));
  CHECK_FALSE(holds("b", aab));
  CHECK(holds("X a", aab));
  CHECK(holds("X X b", aab));
  CHECK(holds("a U b", aab));
  CHECK_FALSE(holds("a U b", alternating));
  CHECK(holds("G F a", alternating));
  CHECK_FALSE(holds("F G a", alternating));
  CHECK(holds("F G a", b_then_a));
  CHECK(holds("G(a -> X !a)", alternating));
  CHECK_FALSE(holds("G a", aab));
  CHECK(holds("F G b", aab));
  CHECK(holds("a W b", alternating) == false);
  CHECK(holds("a W b", {{}, {A}}));
  CHECK_FALSE(holds("a M b", {{}, {B}}));
  CHECK(holds("a M b", ab_both));
  CHECK(holds("b R a", {{}, {A}}));  // b never comes: a forever suffices
  CHECK_FALSE(holds("b R a", alternating));
  CHECK(holds("a <-> X X a", alternating));
  CHECK(holds("a ^ X a", alternating));
  CHECK(holds("b -> X G a", b_then_a));
  CHECK(holds("true", alternating));
  CHECK_FALSE(holds("false", alternating));
  CHECK_FALSE(holds("c", ab_both));  // unknown propositions are false
}

TEST_CASE("an empty loop is refused") {
  Arena arena;
  const ParseResult r = parse("a", arena);
  const std::vector<std::string> props{"a"};
  CHECK_THROWS((void)evaluate(r.formula, LassoWord{{A}, {}}, props));
}
