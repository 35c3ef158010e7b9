// `couplet translate --spin` against Spin itself: Spin compiles a model holding the printed
// claim and finds an acceptance cycle exactly when the formula is satisfiable, and, read back,
// the printed claim and the one `spin -f` prints accept the same lasso words as the formula.
// Exits 77 (skipped) when spin is not installed.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "host/automata/buchi.h"
#include "host/automata/lasso.h"
#include "host/ltl/parser.h"
#include "tests/support/process.h"
#include "tests/support/random_ltl.h"

using namespace couplet;

namespace {

const std::vector<std::string> kProps = {"p", "q", "r"};

void require_spin() {
  if (testing::run("command -v spin").exit_code != 0) {
    MESSAGE("spin is not installed: skipped");
    std::exit(77);
  }
}

std::string claim_of(const std::string& formula) {
  const auto r = testing::couplet("translate --spin '" + formula + "'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return r.out;
}

// A guard of a claim (ours or Spin's: && || ! parentheses, names, 1 0 true false) on a letter.
class Guard {
 public:
  Guard(std::string text, PropSet letter) : t_(std::move(text)), letter_(letter) {}
  bool value() {
    const bool v = disjunction();
    skip();
    REQUIRE_MESSAGE(p_ == t_.size(), "cannot read guard " << t_);
    return v;
  }

 private:
  bool disjunction() {
    bool v = conjunction();
    while (eat("||")) v = conjunction() || v;
    return v;
  }
  bool conjunction() {
    bool v = unary();
    while (eat("&&")) v = unary() && v;
    return v;
  }
  bool unary() {
    if (eat("!")) return !unary();
    if (eat("(")) {
      const bool v = disjunction();
      REQUIRE(eat(")"));
      return v;
    }
    skip();
    std::string name;
    while (p_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[p_])) || t_[p_] == '_'))
      name += t_[p_++];
    if (name == "1" || name == "true") return true;
    if (name == "0" || name == "false") return false;
    for (std::size_t i = 0; i < kProps.size(); ++i)
      if (name == kProps[i]) return (letter_ >> i) & 1u;
    FAIL("unknown name '" << name << "' in guard " << t_);
    return false;
  }
  void skip() {
    while (p_ < t_.size() && t_[p_] == ' ') ++p_;
  }
  bool eat(const char* s) {
    skip();
    if (t_.compare(p_, std::string(s).size(), s) != 0) return false;
    p_ += std::string(s).size();
    return true;
  }
  std::string t_;
  PropSet letter_;
  std::size_t p_ = 0;
};

// A never claim as Spin and ltl2ba print it, as a Büchi automaton over kProps: labels before a
// body name one state (accepting when one starts with "accept"), `:: (g) -> goto L` is an edge,
// `:: atomic { (g) -> assert(...) }` an edge to accept_all, `skip` a true self-loop.
automata::Buchi read_claim(const std::string& text) {
  struct Option {
    std::size_t from;
    std::string guard, target;
  };
  std::map<std::string, std::size_t> id;
  std::vector<bool> accepting, skips;
  std::vector<Option> options;
  bool new_state = true;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    line = line.substr(b);
    if (line.rfind("never", 0) == 0 || line == "}" || line == "do" || line == "if" ||
        line == "od;" || line == "fi;")
      continue;
    if (line == "false;") {  // a state without edges
      new_state = true;
      continue;
    }
    if (line.back() == ':') {
      const std::string label = line.substr(0, line.size() - 1);
      if (new_state) {
        accepting.push_back(false);
        skips.push_back(false);
      }
      new_state = false;
      id[label] = accepting.size() - 1;
      if (label.rfind("accept", 0) == 0) accepting.back() = true;
      continue;
    }
    new_state = true;
    if (line == "skip") {
      skips.back() = true;
      continue;
    }
    REQUIRE_MESSAGE(line.rfind(":: ", 0) == 0, "cannot read claim line: " << line);
    line = line.substr(3);
    if (line.rfind("atomic { ", 0) == 0) {
      const std::size_t arrow = line.find(" -> assert(");
      REQUIRE(arrow != std::string::npos);
      options.push_back({accepting.size() - 1, line.substr(9, arrow - 9), "accept_all"});
    } else {
      const std::size_t arrow = line.find(" -> goto ");
      REQUIRE(arrow != std::string::npos);
      options.push_back({accepting.size() - 1, line.substr(0, arrow), line.substr(arrow + 9)});
    }
  }
  automata::Buchi a;
  a.props = kProps;
  a.accepting = accepting;
  a.edges.resize(accepting.size());
  a.initial = static_cast<std::uint32_t>(id.at("T0_init"));
  const PropSet all = (PropSet{1} << kProps.size()) - 1;
  auto add = [&](std::size_t from, std::size_t to, PropSet letter) {
    for (auto& e : a.edges[from])
      if (e.target == to) return e.guard.push_back({letter, all & ~letter});
    a.edges[from].push_back({static_cast<std::uint32_t>(to), {{letter, all & ~letter}}});
  };
  for (const Option& o : options) {
    REQUIRE_MESSAGE(id.count(o.target), "goto names no label: " << o.target);
    for (PropSet l = 0; l <= all; ++l)
      if (Guard(o.guard, l).value()) add(o.from, id.at(o.target), l);
  }
  for (std::size_t s = 0; s < skips.size(); ++s)
    if (skips[s])
      for (PropSet l = 0; l <= all; ++l) add(s, s, l);
  return a;
}

// Our claims name their initial state T0_init or accept_init; Spin's always carry T0_init.
std::string with_t0_init(std::string claim) {
  const std::size_t at = claim.find("\naccept_init:\n");
  if (at != std::string::npos) claim.insert(at + 14, "T0_init:\n");
  return claim;
}

}  // namespace

TEST_CASE("the claim is laid out as ltl2ba prints it") {
  require_spin();
  const std::string gf = claim_of("[]<> p");
  CHECK(gf.rfind("never { /* []<> p */\naccept_init:\n\tif\n", 0) == 0);
  CHECK(gf.find(":: (p) -> goto accept_init\n") != std::string::npos);
  CHECK(gf.find(":: (1) -> goto T0_S1\n\tfi;\nT0_S1:\n\tif\n") != std::string::npos);
  CHECK(claim_of("[]<> p && !p").rfind("never { /* []<> p && !p */\nT0_init:\n", 0) == 0);
  CHECK(gf.substr(gf.size() - 2) == "}\n");
  const std::string f = claim_of("<> (p && !q)");
  CHECK(f.find(":: (p && !q) -> goto accept_all\n") != std::string::npos);
  CHECK(f.find("accept_all:\n\tskip\n}\n") != std::string::npos);
  CHECK(claim_of("false").find("T0_init:\n\tfalse;\n") != std::string::npos);
  CHECK(testing::couplet("translate --spin '\"a b\" U c'").exit_code == 2);
}

TEST_CASE("Spin compiles a model with the claim and finds a run exactly when one exists") {
  require_spin();
  const auto dir =
      std::filesystem::temp_directory_path() / ("couplet-spin-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  // Every step picks any valuation of p, q and r (one option each: d_step resolves choices
  // inside it deterministically), so the model has every word that starts with all false.
  std::string model = "bool p, q, r;\nactive proctype any() {\n  do\n";
  for (int v = 0; v < 8; ++v)
    model += "  :: d_step { p = " + std::to_string(v & 1) + "; q = " + std::to_string(v >> 1 & 1) +
             "; r = " + std::to_string(v >> 2 & 1) + " }\n";
  model += "  od\n}\n";
  const struct {
    const char* formula;
    bool satisfiable;
  } rows[] = {{"[]<> p && []<> !p", true},
              {"[](p -> <> q) && <>[] !q && []<> p", false},
              {"<>[] (p && !r)", true}};
  for (const auto& row : rows) {
    CAPTURE(row.formula);
    std::ofstream(dir / "model.pml") << model << claim_of(row.formula);
    const std::string cd = "cd '" + dir.string() + "' && ";
    const auto spin = testing::run(cd + "spin -a model.pml");
    REQUIRE_MESSAGE(spin.exit_code == 0, spin.out << spin.err);
    const auto cc = testing::run(cd + "cc -O0 -w -DNOREDUCE -o pan pan.c");
    REQUIRE_MESSAGE(cc.exit_code == 0, cc.err);
    const auto pan = testing::run(cd + "./pan -a");
    CHECK(pan.out.find(row.satisfiable ? "errors: 1" : "errors: 0") != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("our claim and spin -f's accept the same lasso words as the formula") {
  require_spin();
  const char* const formulas[] = {"!([]<> p)",
                                  "!(p U q)",
                                  "!([](p -> <> q))",
                                  "!(<>[] p || []<> q)",
                                  "!(p V (q || r))",
                                  "!([]<> p && []<> q)",
                                  "!((p U q) U r)",
                                  "!(<> p -> (!q U r))",
                                  "true",
                                  "false",
                                  "!([] (p -> (q U r)))",
                                  "!(<>[] p && [] (q -> <> r))"};
  testing::Rng rng(11);
  for (const char* formula : formulas) {
    CAPTURE(formula);
    const automata::Buchi ours = read_claim(with_t0_init(claim_of(formula)));
    const auto spin = testing::run(std::string("spin -f '") + formula + "'");
    REQUIRE(spin.exit_code == 0);
    const automata::Buchi theirs = read_claim(spin.out);
    ltl::Arena arena;
    const ltl::ParseResult parsed = ltl::parse(formula, arena);
    REQUIRE(parsed.ok());
    for (int i = 0; i < 300; ++i) {
      const ltl::LassoWord w = testing::random_word(rng, kProps.size());
      CAPTURE(testing::word_text(w));
      const bool expected = ltl::evaluate(parsed.formula, w, kProps);
      CHECK(automata::accepts(ours, w) == expected);
      CHECK(automata::accepts(theirs, w) == expected);
    }
  }
}
