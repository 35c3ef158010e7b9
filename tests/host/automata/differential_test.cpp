// The translator against the semantics: random formulas over every operator, random lasso words,
// the automaton's verdict against the direct evaluator's, for the formula and its negation.
#include <doctest/doctest.h>

#include "host/automata/lasso.h"
#include "host/automata/translate.h"
#include "host/ltl/printer.h"
#include "host/ltl/simplify.h"
#include "tests/host/automata/random_formulas.h"

using namespace couplet;

namespace {

struct Outcome {
  int formulas = 0;
  int words = 0;
  int mismatches = 0;
  int monotonicity_violations = 0;
  std::string first_failure;
};

Outcome run_differential(std::uint64_t seed, int formulas, int words_per_formula,
                         const automata::TranslateOptions& options) {
  testing::Rng rng(seed);
  Outcome out;
  for (int i = 0; i < formulas; ++i) {
    ltl::Arena arena;
    const std::size_t k = 2 + rng.below(3);
    std::vector<std::string> props;
    for (std::size_t p = 0; p < k; ++p) props.push_back(testing::cat("p", std::to_string(p)));
    const int depth = 1 + static_cast<int>(rng.below(6));
    const ltl::Formula f = testing::random_formula(rng, arena, props, depth);
    const ltl::Formula nf = arena.make_not(f);
    const automata::Buchi a = automata::translate(f, props, options);
    const automata::Buchi na = automata::translate(nf, props, options);
    ++out.formulas;
    // A proposition only positive in the formula is never negated in a guard.
    const PropSet positive = automata::positive_only(f, props);
    for (const auto& edges : a.edges)
      for (const auto& e : edges)
        for (const Cube& c : e.guard)
          if (c.neg & positive) ++out.monotonicity_violations;
    for (int w = 0; w < words_per_formula; ++w) {
      const ltl::LassoWord word = testing::random_word(rng, k);
      const bool expected = ltl::evaluate(f, word, props);
      const bool got = automata::accepts(a, word);
      const bool got_neg = automata::accepts(na, word);
      ++out.words;
      if (got != expected || got_neg == expected) {
        ++out.mismatches;
        if (out.first_failure.empty())
          out.first_failure =
              testing::cat(ltl::to_string(f), " on ", testing::word_text(word), ": evaluator ",
                           expected ? "true" : "false", ", automaton ", got ? "accepts" : "rejects",
                           ", negation's automaton ", got_neg ? "accepts" : "rejects");
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the automaton of every random formula and of its negation agrees with the evaluator") {
  const Outcome o = run_differential(20240611, 3000, 40, {});
  INFO(o.first_failure);
  CHECK(o.formulas == 3000);
  CHECK(o.words == 3000 * 40);
  CHECK(o.mismatches == 0);
  CHECK(o.monotonicity_violations == 0);
}

TEST_CASE("without simplification and reductions the raw construction agrees as well") {
  automata::TranslateOptions raw;
  raw.simplify = false;
  raw.reduce = false;
  const Outcome o = run_differential(7, 600, 40, raw);
  INFO(o.first_failure);
  CHECK(o.mismatches == 0);
}

TEST_CASE("the simplifier preserves the semantics of random formulas") {
  testing::Rng rng(99);
  int mismatches = 0;
  std::string first;
  for (int i = 0; i < 2000; ++i) {
    ltl::Arena arena;
    const std::vector<std::string> props{"a", "b", "c"};
    const ltl::Formula f =
        testing::random_formula(rng, arena, props, 1 + static_cast<int>(rng.below(6)));
    const ltl::Formula g = ltl::simplify(f);
    for (int w = 0; w < 30; ++w) {
      const ltl::LassoWord word = testing::random_word(rng, props.size());
      if (ltl::evaluate(f, word, props) != ltl::evaluate(g, word, props)) {
        ++mismatches;
        if (first.empty())
          first = testing::cat(ltl::to_string(f), " simplified to ", ltl::to_string(g),
                               " differs on ", testing::word_text(word));
      }
    }
  }
  INFO(first);
  CHECK(mismatches == 0);
}
