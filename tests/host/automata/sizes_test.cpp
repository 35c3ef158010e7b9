// Automaton sizes pinned against the reference translator ltl2ba (measured): the depot tasks,
// the G F family and every benchmark pattern; the patterns' automata are also checked against
// the evaluator.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "host/automata/lasso.h"
#include "host/automata/translate.h"
#include "host/ltl/parser.h"
#include "tests/support/random_ltl.h"

using namespace couplet;

TEST_CASE("the depot tasks are no larger than ltl2ba's automata") {
  struct Row {
    const char* formula;
    std::size_t ltl2ba;
  };
  const Row rows[] = {
      {"[]<> g && [](g -> <> r) && [] !b", 4},
      {"[]<> t1 && []<> t2 && []<> t3 && []<> t4 && []<> t5 && []<> t6 && [] !b", 7},
      {"[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))", 7},
  };
  for (const Row& r : rows) {
    SUBCASE(r.formula) {
      const automata::Buchi b = automata::translate(r.formula);
      CHECK(b.state_count() <= r.ltl2ba);
      CHECK(b.state_count() >= 2);
    }
  }
}

TEST_CASE("the remote propositions o and o2 of the depot collector are never negated") {
  const automata::Buchi b =
      automata::translate("[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))");
  REQUIRE(b.props == std::vector<std::string>{"g", "r", "b", "d", "o", "o2"});
  const PropSet remote = (PropSet{1} << 4) | (PropSet{1} << 5);
  int cubes = 0, with_remote = 0;
  for (const auto& edges : b.edges)
    for (const auto& e : edges)
      for (const Cube& c : e.guard) {
        ++cubes;
        CHECK((c.neg & remote) == 0);
        if (c.pos & remote) ++with_remote;
      }
  CHECK(cubes > 0);
  CHECK(with_remote > 0);  // the door does need them
}

TEST_CASE("G F p1 & ... & G F pn has at most n + 1 states") {
  for (int n = 1; n <= 8; ++n) {
    std::string f;
    for (int i = 1; i <= n; ++i)
      f += testing::cat(i > 1 ? " && " : "", "[]<> p", std::to_string(i));
    CAPTURE(f);
    const automata::Buchi b = automata::translate(f);
    CHECK(b.state_count() <= static_cast<std::size_t>(n + 1));
    CHECK(b.accepting_count() >= 1);
  }
}

TEST_CASE("no benchmark pattern is larger than ltl2ba's automaton, and each is correct") {
  const std::string path = COUPLET_SOURCE_DIR "/configs/bench/ltl-patterns.tsv";
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "missing " << path);
  std::string line;
  std::getline(in, line);  // header
  int formulas = 0;
  std::size_t total = 0, ltl2ba_total = 0;
  testing::Rng rng(17);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string set, formula, l2b, spot;
    std::getline(ss, set, '\t');
    std::getline(ss, formula, '\t');
    std::getline(ss, l2b, '\t');
    std::getline(ss, spot, '\t');
    ltl::Arena arena;
    const ltl::ParseResult parsed = ltl::parse(formula, arena);
    REQUIRE(parsed.ok());
    const automata::Buchi b = automata::translate(parsed);
    CAPTURE(formula);
    const std::size_t limit = static_cast<std::size_t>(std::stoi(l2b));
    CHECK(b.state_count() <= limit);
    total += b.state_count();
    ltl2ba_total += limit;
    ++formulas;
    for (int w = 0; w < 40; ++w) {
      const ltl::LassoWord word = testing::random_word(rng, b.props.size());
      CHECK(automata::accepts(b, word) == ltl::evaluate(parsed.formula, word, b.props));
    }
  }
  CHECK(formulas == 94);
  CHECK(ltl2ba_total == 625);
  CHECK(total <= 625);
  MESSAGE("total states on the patterns: " << total << " (ltl2ba 625, Spot 340)");
}
