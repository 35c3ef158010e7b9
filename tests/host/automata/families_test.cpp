// The benchmark families beyond the pattern table: every automaton (of the formula and of its
// negation) against the evaluator, the nested-X chain linear in its depth, and per-family size
// ceilings at the values `couplet bench translate` reports.
#include <doctest/doctest.h>

#include "host/automata/lasso.h"
#include "host/automata/translate.h"
#include "host/ltl/parser.h"
#include "host/ltl/patterns.h"
#include "host/ltl/printer.h"
#include "host/ltl/random.h"
#include "tests/support/random_ltl.h"

using namespace couplet;

namespace {

struct Sizes {
  std::size_t formulas = 0;
  std::size_t states = 0;
  std::size_t edges = 0;
  int mismatches = 0;
  std::string first_failure;
};

// Translates each formula and its negation; with `words`, checks both on that many lasso words.
void add(Sizes& s, const std::string& text, testing::Rng& rng, int words, bool negation) {
  ltl::Arena arena;
  const ltl::ParseResult parsed = ltl::parse(text, arena);
  REQUIRE_MESSAGE(parsed.ok(), text);
  const automata::Buchi a = automata::translate(parsed);
  ++s.formulas;
  s.states += a.state_count();
  s.edges += a.edge_count();
  if (words == 0) return;
  const ltl::Formula neg = arena.make_not(parsed.formula);
  const automata::Buchi na = automata::translate(neg, a.props);
  for (int w = 0; w < words; ++w) {
    const ltl::LassoWord word = testing::random_word(rng, a.props.size());
    const bool expected = ltl::evaluate(parsed.formula, word, a.props);
    if (automata::accepts(a, word) != expected || automata::accepts(na, word) == expected) {
      if (s.first_failure.empty())
        s.first_failure = testing::cat(text, " on ", testing::word_text(word));
      ++s.mismatches;
    }
  }
  if (negation) {
    ++s.formulas;
    s.states += na.state_count();
    s.edges += na.edge_count();
  }
}

Sizes family_sizes(const ltl::FormulaFamily& f, int words) {
  testing::Rng rng(31);
  Sizes s;
  for (const std::string& text : f.formulas) add(s, text, rng, words, false);
  return s;
}

// The bench's random set: seed 2026, 500 formulas of tree size 10-35 over p0..p4, each with its
// negation, translated from their text as the bench does.
std::vector<std::string> bench_random_texts() {
  ltl::Arena arena;
  std::vector<std::string> out;
  for (ltl::Formula f : ltl::random_formulas(2026, arena, ltl::numbered_props(5), 500, 10, 35)) {
    out.push_back(ltl::to_string(f));
    out.push_back(ltl::to_string(arena.make_not(f)));
  }
  return out;
}

}  // namespace

TEST_CASE("the automata of Holeček et al.'s, Pelánek's and the nested-X families are correct") {
  for (const ltl::FormulaFamily& f :
       {ltl::hkrss_patterns(), ltl::pelanek_patterns(), ltl::nested_x_family(16)}) {
    CAPTURE(f.name);
    const Sizes s = family_sizes(f, 60);
    INFO(s.first_failure);
    CHECK(s.mismatches == 0);
    CHECK(s.formulas == f.formulas.size());
  }
}

TEST_CASE("the nested-X chain needs one state per depth") {
  for (int d = 1; d <= 24; ++d) {
    const std::string f = ltl::nested_x(d);
    CAPTURE(f);
    const automata::Buchi b = automata::translate(f);
    // At most d consecutive p0 after the first: a counter 0..d, every state accepting.
    CHECK(b.state_count() == static_cast<std::size_t>(d + 1));
    CHECK(b.edge_count() == static_cast<std::size_t>(2 * d + 1));
    CHECK(b.accepting_count() == b.state_count());
  }
}

TEST_CASE("the random benchmark formulas and their negations agree with the evaluator") {
  testing::Rng rng(47);
  const std::vector<std::string> texts = bench_random_texts();
  Sizes s;
  for (std::size_t i = 0; i < texts.size(); i += 10) add(s, texts[i], rng, 30, false);
  INFO(s.first_failure);
  CHECK(s.formulas == 100);
  CHECK(s.mismatches == 0);
}

// Ceilings at the sizes measured with the delayed choice under X, direct and backward simulation
// up to 1000 states and the degeneralization choices of translate.cpp (before: hkrss 736 states
// and 2416 edges, random 18270 and 115533); lower them when a reduction improves on them.
// Sizes do not depend on the build, so the sanitizer builds leave this to the release build
// (it translates 1000 formulas many ways each: 25 s there, ten times that under AddressSanitizer).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif
TEST_CASE("no family grows past its pinned size" * doctest::skip(kSanitizedBuild)) {
  struct Ceiling {
    ltl::FormulaFamily family;
    std::size_t states, edges;
  };
  const Ceiling rows[] = {
      {ltl::hkrss_patterns(), 228, 1130},
      {ltl::pelanek_patterns(), 56, 124},
      {ltl::nested_x_family(10), 65, 120},
  };
  for (const Ceiling& r : rows) {
    CAPTURE(r.family.name);
    const Sizes s = family_sizes(r.family, 0);
    CHECK(s.states <= r.states);
    CHECK(s.edges <= r.edges);
    MESSAGE(r.family.name << ": " << s.states << " states, " << s.edges << " edges");
  }
  testing::Rng rng(1);
  Sizes s;
  for (const std::string& text : bench_random_texts()) add(s, text, rng, 0, false);
  CHECK(s.formulas == 1000);
  CHECK(s.states <= 15220);
  CHECK(s.edges <= 75092);
  MESSAGE("random: " << s.states << " states, " << s.edges << " edges");
}
