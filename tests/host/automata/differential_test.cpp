// The translator against the semantics: random formulas over every operator, random lasso words,
// the automaton's verdict against the direct evaluator's, for the formula and its negation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>

#include "host/automata/lasso.h"
#include "host/automata/translate.h"
#include "host/ltl/printer.h"
#include "host/ltl/simplify.h"
#include "tests/support/random_ltl.h"

using namespace couplet;

namespace {

// The shape every translation must have: one initial state 0, one edge per (source, target),
// no edge without a letter.
bool well_formed(const automata::Buchi& b) {
  if (b.state_count() == 0 || b.initial != 0 || b.edges.size() != b.accepting.size()) return false;
  for (const auto& edges : b.edges) {
    std::vector<std::uint32_t> targets;
    for (const auto& e : edges) {
      if (e.target >= b.state_count() || e.guard.empty()) return false;
      for (const Cube& c : e.guard)
        if (c.is_false()) return false;
      targets.push_back(e.target);
    }
    std::sort(targets.begin(), targets.end());
    if (std::adjacent_find(targets.begin(), targets.end()) != targets.end()) return false;
  }
  return true;
}

struct Outcome {
  int formulas = 0;
  int malformed = 0;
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
    if (!well_formed(a) || !well_formed(na)) ++out.malformed;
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

// COUPLET_TEST_SEED and COUPLET_TEST_FORMULAS override the fixed seed and the count, for longer
// runs with other cases (nightly-style); the default run is always the same.
std::uint64_t seed_or(std::uint64_t fallback) {
  const char* s = std::getenv("COUPLET_TEST_SEED");
  return s ? std::strtoull(s, nullptr, 10) : fallback;
}
int count_or(int fallback) {
  const char* s = std::getenv("COUPLET_TEST_FORMULAS");
  return s ? std::max(fallback, std::atoi(s)) : fallback;
}

TEST_CASE("the automaton of every random formula and of its negation agrees with the evaluator") {
  const int n = count_or(3000);
  const Outcome o = run_differential(seed_or(20240611), n, 40, {});
  INFO(o.first_failure);
  CHECK(o.formulas == n);
  CHECK(o.words == n * 40);
  CHECK(o.mismatches == 0);
  CHECK(o.monotonicity_violations == 0);
  CHECK(o.malformed == 0);
}

TEST_CASE("without simplification and reductions the raw construction agrees as well") {
  automata::TranslateOptions raw;
  raw.simplify = false;
  raw.reduce = false;
  const Outcome o = run_differential(7, 600, 40, raw);
  INFO(o.first_failure);
  CHECK(o.mismatches == 0);
}

TEST_CASE("the classic construction, guessing a disjunction under X a step early, agrees") {
  for (const bool raw : {false, true}) {
    automata::TranslateOptions classic;
    classic.delay_choice = false;
    classic.simplify = classic.reduce = !raw;
    CAPTURE(raw);
    const Outcome o = run_differential(raw ? 10 : 9, 600, 40, classic);
    INFO(o.first_failure);
    CHECK(o.mismatches == 0);
    CHECK(o.malformed == 0);
  }
}

TEST_CASE("the reductions alone, on unsimplified formulas, agree as well") {
  automata::TranslateOptions o;
  o.simplify = false;
  const Outcome out = run_differential(8, 600, 40, o);
  INFO(out.first_failure);
  CHECK(out.mismatches == 0);
  CHECK(out.monotonicity_violations == 0);
  CHECK(out.malformed == 0);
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
