// HOA output, and the round trip through the reader; the reader's errors.
#include <doctest/doctest.h>

#include "host/automata/dot.h"
#include "host/automata/hoa.h"
#include "host/automata/json.h"
#include "host/automata/lasso.h"
#include "host/automata/translate.h"
#include "host/util/error.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::automata;

namespace {
void check_same(const Buchi& a, const Buchi& b) {
  REQUIRE(a.state_count() == b.state_count());
  CHECK(a.props == b.props);
  CHECK(a.initial == b.initial);
  CHECK(a.accepting == b.accepting);
  for (std::size_t s = 0; s < a.state_count(); ++s) {
    REQUIRE(a.edges[s].size() == b.edges[s].size());
    for (std::size_t e = 0; e < a.edges[s].size(); ++e) {
      CHECK(a.edges[s][e].target == b.edges[s][e].target);
      CHECK(a.edges[s][e].guard == b.edges[s][e].guard);
    }
  }
}
}  // namespace

TEST_CASE("the HOA header and body") {
  const Buchi b = translate("G F a");
  const std::string hoa = write_hoa(b, "G F a");
  CHECK(hoa.rfind("HOA: v1\nname: \"G F a\"\nStates: 2\nStart: 0\nAP: 1 \"a\"\n", 0) == 0);
  CHECK(hoa.find("acc-name: Buchi\nAcceptance: 1 Inf(0)\n") != std::string::npos);
  CHECK(hoa.find("properties: trans-labels explicit-labels state-acc\n--BODY--\n") !=
        std::string::npos);
  CHECK(hoa.find("{0}") != std::string::npos);
  CHECK(hoa.find("[0] ") != std::string::npos);
  CHECK(hoa.size() > 20);
  CHECK(hoa.substr(hoa.size() - 8) == "--END--\n");
}

TEST_CASE("translations round-trip through the HOA reader") {
  for (const char* f : {"[]<> g && [](g -> <> r) && [] !b",
                        "[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))", "true", "false",
                        "a U \"quoted name\"", "G(a -> X(b R c))"}) {
    SUBCASE(f) {
      const Buchi b = translate(f);
      check_same(read_hoa(write_hoa(b, f)), b);
    }
  }
  testing::Rng rng(8);
  for (int i = 0; i < 300; ++i) {
    ltl::Arena arena;
    const std::vector<std::string> props{"a", "b", "c"};
    const ltl::Formula f = testing::random_formula(rng, arena, props, 4);
    const Buchi b = translate(f, props);
    check_same(read_hoa(write_hoa(b)), b);
  }
}

TEST_CASE("the reader takes general labels, comments and all-accepting automata") {
  const std::string text =
      "HOA: v1 /* a comment */\n"
      "tool: \"hand\" \"1\"\n"
      "States: 2\nStart: 1\nAP: 2 \"p\" \"q\"\n"
      "Acceptance: 0 t\nproperties: trans-labels\n--BODY--\n"
      "State: 0 \"first\"\n[!(0 | 1)] 0\n[t] 1\n"
      "State: 1\n[0 & !1] 0\n[1] 0\n[f] 1\n--END--\n";
  const Buchi b = read_hoa(text);
  CHECK(b.state_count() == 2);
  CHECK(b.initial == 1);
  CHECK(b.accepting == std::vector<bool>{true, true});
  CHECK(b.props == std::vector<std::string>{"p", "q"});
  REQUIRE(b.edges[1].size() == 1);  // two labels to state 0 merged, [f] dropped
  CHECK(b.edges[1][0].target == 0);
  CHECK(guard_holds(b.edges[1][0].guard, 0b01));
  CHECK(guard_holds(b.edges[1][0].guard, 0b10));
  CHECK_FALSE(guard_holds(b.edges[1][0].guard, 0b00));
  REQUIRE(b.edges[0].size() == 2);
  CHECK(accepts(b, {{0b01}, {0b00}}));
  CHECK_FALSE(accepts(b, {{}, {0b00}}));
}

TEST_CASE("malformed HOA is a UserError naming the line and column") {
  struct Bad {
    const char* text;
    const char* fragment;
  };
  const Bad rows[] = {
      {"HOA: v2\n", "line 1, column 6: expected version v1"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 0\n--BODY--\n", "missing Acceptance"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 0\nAcceptance: 2 Inf(0)|Inf(1)\n",
       "unsupported acceptance"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[1] "
       "0\n--END--",
       "line 8, column 2: proposition index out of range"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 0\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[t] "
       "3\n--END--",
       "edge target out of range"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 0\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n0\n--END--",
       "implicit labels"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 0\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[t 0\n",
       "expected ']'"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\nAcceptance: 1 Inf(0)\n", "unterminated string"},
  };
  for (const Bad& b : rows) {
    SUBCASE(b.fragment) {
      try {
        (void)read_hoa(b.text);
        FAIL("no error");
      } catch (const UserError& e) {
        CHECK(std::string(e.what()).find(b.fragment) != std::string::npos);
        CHECK(std::string(e.what()).rfind("HOA line ", 0) == 0);
      }
    }
  }
}

TEST_CASE("DOT and JSON describe the same automaton") {
  const Buchi b = translate("a U b");
  const std::string dot = write_dot(b, "a U b");
  CHECK(dot.rfind("digraph \"a U b\" {", 0) == 0);
  CHECK(dot.find("shape=doublecircle") != std::string::npos);
  CHECK(dot.find("init -> 0") != std::string::npos);
  const nlohmann::json j = to_json(b, "a U b");
  CHECK(j["formula"] == "a U b");
  CHECK(j["props"] == nlohmann::json::array({"a", "b"}));
  REQUIRE(j["states"].size() == b.state_count());
  std::size_t edges = 0;
  for (const auto& s : j["states"]) edges += s["edges"].size();
  CHECK(edges == b.edge_count());
  CHECK(j["states"][0]["edges"][0].contains("cubes"));
}
