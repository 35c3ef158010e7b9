// The benchmark's formula sources: the seeded generator and the pattern families.
#include <doctest/doctest.h>

#include <set>

#include "host/ltl/parser.h"
#include "host/ltl/patterns.h"
#include "host/ltl/printer.h"
#include "host/ltl/random.h"

using namespace couplet;

namespace {
std::vector<std::string> texts(std::uint64_t seed, int count) {
  ltl::Arena arena;
  std::vector<std::string> out;
  for (ltl::Formula f : ltl::random_formulas(seed, arena, ltl::numbered_props(5), count, 10, 35))
    out.push_back(ltl::to_string(f));
  return out;
}
}  // namespace

TEST_CASE("a seed gives the same random formulas every time, another seed others") {
  const std::vector<std::string> a = texts(2026, 200);
  CHECK(a.size() == 200);
  CHECK(texts(2026, 200) == a);
  CHECK(texts(2027, 200) != a);
  CHECK(std::set<std::string>(a.begin(), a.end()).size() == a.size());  // no repeats
}

TEST_CASE("random formulas have the requested tree size and use every operator") {
  ltl::SplitMix rng(5);
  ltl::Arena arena;
  const std::vector<std::string> props = ltl::numbered_props(5);
  std::set<ltl::Op> ops;
  std::set<std::string> used;
  for (int i = 0; i < 300; ++i) {
    const int size = 10 + i % 26;
    const ltl::Formula f = ltl::random_formula(rng, arena, props, size);
    // Hash-consing and And/Or flattening only ever shrink the tree.
    CHECK(ltl::subformulas(f).size() <= static_cast<std::size_t>(size));
    for (ltl::Formula s : ltl::subformulas(f)) {
      ops.insert(s.op());
      if (s.is(ltl::Op::kAp)) used.insert(s.name());
    }
  }
  CHECK(ops.size() == 16);  // true, false, propositions and the 13 operators
  CHECK(used == std::set<std::string>(props.begin(), props.end()));
}

TEST_CASE("the pattern families parse, with the published counts") {
  CHECK(ltl::hkrss_patterns().formulas.size() == 55);
  CHECK(ltl::pelanek_patterns().formulas.size() == 20);
  CHECK(ltl::nested_x(2) == "G(!p0 | X(!p0 | X(!p0)))");
  const ltl::FormulaFamily x = ltl::nested_x_family(10);
  REQUIRE(x.formulas.size() == 10);
  CHECK(x.formulas.back() == ltl::nested_x(10));
  for (const ltl::FormulaFamily* fam : {&ltl::hkrss_patterns(), &ltl::pelanek_patterns(), &x})
    for (const std::string& f : fam->formulas) {
      ltl::Arena arena;
      CAPTURE(f);
      const ltl::ParseResult r = ltl::parse(f, arena);
      CHECK(r.ok());
      if (r.ok()) CHECK(r.formula.depth() >= 1);
    }
}
