// The HOA reader on generalized and transition-based Büchi input: the automaton it degeneralizes
// accepts exactly the lasso words the LTL it was written for holds on, and what it cannot read
// (other acceptance conditions, implicit labels, alternation) is refused at a line and column.
#include <doctest/doctest.h>

#include <string>

#include "host/automata/hoa.h"
#include "host/automata/lasso.h"
#include "host/ltl/parser.h"
#include "host/util/error.h"
#include "tests/support/process.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::automata;

namespace {

std::string generalized_error_of(const std::string& text) {
  try {
    (void)read_hoa_automaton(text, "t.hoa");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

// Random lasso words (bit i = props[i]), with bits in `rare` cleared in most words so that
// safety conjuncts hold often enough; the automaton must agree with the formula on each, and
// (unless told otherwise) both verdicts must occur.
void same_language(const HoaAutomaton& a, const std::string& formula, PropSet rare,
                   bool both_verdicts = true) {
  ltl::Arena arena;
  const ltl::ParseResult parsed = ltl::parse(formula, arena);
  REQUIRE(parsed.ok());
  testing::Rng rng(7);
  int accepted = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    ltl::LassoWord w = testing::random_word(rng, a.buchi.props.size());
    if (rng.below(8) != 0) {
      for (auto& l : w.prefix) l &= ~rare;
      for (auto& l : w.loop) l &= ~rare;
    }
    const bool expected = ltl::evaluate(parsed.formula, w, a.buchi.props);
    INFO("word " << testing::word_text(w));
    REQUIRE(accepts(a.buchi, w) == expected);
    (expected ? accepted : rejected)++;
  }
  if (!both_verdicts) return;
  CHECK(accepted > 50);
  CHECK(rejected > 50);
}

}  // namespace

TEST_CASE("two acceptance sets on transitions: GF g and G(g -> F r)") {
  const std::string text =
      "HOA: v1\nStates: 2\nStart: 0\nAP: 2 \"g\" \"r\"\nacc-name: generalized-Buchi 2\n"
      "Acceptance: 2 Inf(0)&Inf(1)\n--BODY--\n"
      "State: 0\n[0&1] 0 {0 1}\n[!0] 0 {1}\n[0&!1] 1 {0}\n"
      "State: 1\n[1&0] 0 {0 1}\n[1&!0] 0 {1}\n[!1&0] 1 {0}\n[!1&!0] 1\n--END--\n";
  const HoaAutomaton a = read_hoa_automaton(text);
  CHECK(a.degeneralized);
  CHECK(a.acceptance_sets == 2);
  CHECK(a.buchi.initial == 0);
  CHECK(a.buchi.accepting_count() >= 1);
  same_language(a, "[]<> g && [](g -> <> r)", 0);
  // The sets in the other order name the same condition.
  std::string swapped = text;
  swapped.replace(swapped.find("Inf(0)&Inf(1)"), 13, "Inf(1)&Inf(0)");
  same_language(read_hoa_automaton(swapped), "[]<> g && [](g -> <> r)", 0);
}

TEST_CASE("state marks of a generalized automaton count for every edge leaving the state") {
  // Set 0 on state 1 (a was read), set 1 on the edge that reads b.
  const std::string text =
      "HOA: v1\nStates: 2\nStart: 0\nAP: 2 \"a\" \"b\"\nAcceptance: 2 Inf(0)&Inf(1)\n--BODY--\n"
      "State: 0\n[0&1] 1 {1}\n[0&!1] 1\n[!0&1] 0 {1}\n[!0&!1] 0\n"
      "State: 1 {0}\n[0&1] 1 {1}\n[0&!1] 1\n[!0&1] 0 {1}\n[!0&!1] 0\n--END--\n";
  same_language(read_hoa_automaton(text), "[]<> a && []<> b", 0);
}

TEST_CASE("one set on transitions is degeneralized too") {
  const std::string text =
      "HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\n"
      "State: 0\n[0] 0 {0}\n[!0] 0\n--END--\n";
  const HoaAutomaton a = read_hoa_automaton(text);
  CHECK(a.degeneralized);
  same_language(a, "[]<> a", 0);
}

TEST_CASE("the hand-written depot collectors' automaton is their LTL task") {
  const HoaAutomaton a = read_hoa_automaton(
      testing::read_file(std::string(COUPLET_SOURCE_DIR) + "/tests/data/hoa/collectors_tgba.hoa"));
  CHECK(a.acceptance_sets == 3);
  CHECK(a.buchi.props == std::vector<std::string>{"g", "r", "b", "d", "o", "o2"});
  CHECK_FALSE(a.negated_at[4].has_value());
  CHECK_FALSE(a.negated_at[5].has_value());
  REQUIRE(a.negated_at[2].has_value());
  CHECK(a.negated_at[2]->line == 14);
  CHECK(a.negated_at[2]->column == 3);
  same_language(a, "[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))",
                PropSet{1} << 2 | PropSet{1} << 3);
}

TEST_CASE("all-accepting and rejecting conditions") {
  const std::string body = "--BODY--\nState: 0\n[0] 0\n--END--\n";
  const std::string head = "HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\n";
  same_language(read_hoa_automaton(head + "Acceptance: 0 t\n" + body), "[] a", 0);
  same_language(read_hoa_automaton(head + "Acceptance: 0 f\n" + body), "false", 0, false);
}

TEST_CASE("what the reader refuses, at the line and column") {
  const std::string head = "HOA: v1\nStates: 2\nStart: 0\nAP: 1 \"a\"\n";
  const std::string body = "--BODY--\nState: 0\n[0] 0\n--END--\n";
  struct Row {
    std::string text;
    std::string error;
  };
  const Row rows[] = {
      {head + "Acceptance: 1 Fin(0)\n" + body, "t.hoa:5:15: unsupported acceptance condition"},
      {head + "acc-name: Rabin 1\nAcceptance: 2 Fin(0)&Inf(1)\n" + body,
       "t.hoa:6:15: unsupported acceptance condition at 'Fin'"},
      {head + "Acceptance: 3 Inf(0) | Inf(1)&Inf(2)\n" + body, "t.hoa:5:22: unsupported"},
      {head + "Acceptance: 2 Inf(0)\n" + body,
       "t.hoa:6:1: generalized Büchi acceptance names "
       "every set: Inf(0)&...&Inf(1)"},
      {head + "Acceptance: 2 Inf(0)&Inf(0)\n" + body, "t.hoa:5:26: Inf(0) named twice"},
      {head + "Acceptance: 1 Inf(1)\n" + body, "t.hoa:5:19: acceptance set 1 out of range"},
      {head + "Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0] 1 {1}\n--END--\n",
       "t.hoa:8:8: acceptance set out of range"},
      {head + "Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0] 0&1\n--END--\n",
       "t.hoa:8:6: universal branching"},
      {head + "Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n1\n--END--\n",
       "t.hoa:8:1: implicit labels are not supported"},
      {head + "Acceptance: 1 Inf(0)\n--BODY--\nState: [0] 0\n0\n--END--\n",
       "t.hoa:7:8: state labels are not supported"},
      {head + "Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[@a] 0\n--END--\n",
       "t.hoa:8:2: aliases (@name) are not supported"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 2 \"a\" \"a\"\nAcceptance: 0 t\n" + body,
       "t.hoa:4:11: proposition \"a\" is named twice"},
      {head + "Start: 1\nAcceptance: 0 t\n" + body, "t.hoa:5:8: only one initial state"},
  };
  for (const Row& row : rows) {
    CAPTURE(row.text);
    CHECK(generalized_error_of(row.text).find(row.error) != std::string::npos);
  }
}
