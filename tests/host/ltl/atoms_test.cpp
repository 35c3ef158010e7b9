// Occurrences of propositions with their columns and their polarity in negation normal form.
#include <doctest/doctest.h>

#include "host/ltl/atoms.h"

using namespace couplet::ltl;

namespace {
std::string describe(const std::vector<AtomOccurrence>& occ) {
  std::string s;
  for (const AtomOccurrence& o : occ) {
    if (!s.empty()) s += ' ';
    s += o.name;
    s += '@';
    s += std::to_string(o.column);
    s += o.positive ? (o.negative ? "+-" : "+") : (o.negative ? "-" : "?");
  }
  return s;
}

std::string occurrences(const char* text) {
  Arena a;
  return describe(atom_occurrences(parse(text, a)));
}
}  // namespace

TEST_CASE("polarity of every occurrence") {
  struct Row {
    const char* text;
    const char* expected;
  };
  const Row rows[] = {
      {"a & !b", "a@1+ b@6-"},
      {"!(a U b)", "a@3- b@7-"},
      {"!!a", "a@3+"},
      {"a -> b", "a@1- b@6+"},
      {"!(a -> !b)", "a@3+ b@9+"},
      {"a <-> b", "a@1+- b@7+-"},
      {"!(a <=> b)", "a@3+- b@9+-"},
      {"a ^ b", "a@1+- b@5+-"},
      {"(a -> b) -> c", "a@2+ b@7- c@13+"},
      {"G(a R !X b) | F c W d M e", "a@3+ b@10- c@17+ d@21+ e@25+"},
      {"[](!d U (o && o2))", "d@5- o@10+ o2@15+"},
      {"a & a & !a", "a@1+ a@5+ a@10-"},
      {"\"x y\" -> z", "x y@1- z@10+"},
      {"true", ""},
  };
  for (const Row& r : rows) {
    SUBCASE(r.text) {
      CHECK(occurrences(r.text) == r.expected);
    }
  }
}

TEST_CASE("a failed parse has no occurrences") {
  CHECK(occurrences("a & (b") == "");
}

TEST_CASE("deep formulas are walked without recursion") {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "!(";
  text += 'a';
  text.append(10000, ')');
  Arena a;
  const auto occ = atom_occurrences(parse(text, a));
  REQUIRE(occ.size() == 1);
  CHECK(occ[0].column == 20001);
  CHECK(occ[0].positive);  // an even number of negations
  CHECK_FALSE(occ[0].negative);
}
