// `couplet translate` and `couplet bench translate` as a user runs them.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "host/automata/hoa.h"
#include "tests/support/process.h"

using couplet::testing::run;
using couplet::testing::temp_file;

namespace {
couplet::testing::ProcessResult cli(const std::string& args) {
  return couplet::testing::couplet(args);
}
}  // namespace

TEST_CASE("the default output is HOA that reads back") {
  const auto r = cli("translate '[]<> g && [](g -> <> r) && [] !b'");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("HOA: v1\n", 0) == 0);
  const couplet::automata::Buchi b = couplet::automata::read_hoa(r.out);
  CHECK(b.props == std::vector<std::string>{"g", "r", "b"});
  CHECK(b.state_count() <= 4);
  CHECK(cli("translate --hoa 'a U b'").out == cli("translate 'a U b'").out);
}

TEST_CASE("DOT, JSON and one line of sizes") {
  const auto dot = cli("translate --dot 'F a'");
  CHECK(dot.exit_code == 0);
  CHECK(dot.out.rfind("digraph", 0) == 0);
  const auto json = cli("translate --json 'F a'");
  REQUIRE(json.exit_code == 0);
  const auto j = nlohmann::json::parse(json.out);
  CHECK(j["states"].size() == 2);
  CHECK(j["formula"] == "F a");
  const auto stats = cli("translate --stats 'G F a && G F b'");
  REQUIRE(stats.exit_code == 0);
  CHECK(stats.out.rfind("states=3 edges=", 0) == 0);
  CHECK(stats.out.find(" accepting=1 props=2 time_ms=") != std::string::npos);
  CHECK(std::count(stats.out.begin(), stats.out.end(), '\n') == 1);
}

TEST_CASE("a syntax error prints the message and a caret, exit 2") {
  const auto r = cli("translate 'G(a -> F b'");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("column 11: missing ')'") != std::string::npos);
  CHECK(r.err.find("\n  G(a -> F b\n            ^") != std::string::npos);
}

TEST_CASE("usage errors exit 2") {
  CHECK(cli("translate").exit_code == 2);
  CHECK(cli("translate 'a' -F x").exit_code == 2);
  CHECK(cli("translate --dot --json 'a'").exit_code == 2);
  CHECK(cli("translate -F /nonexistent/formulas.txt").exit_code == 2);
  CHECK(cli("translate --help").exit_code == 0);
}

TEST_CASE("batch mode: one formula per line, comments and blank lines skipped") {
  const std::string file =
      temp_file("# the depot\n\nG F a\n   \n  # indented comment\na U b\n", ".ltl");
  const auto r = cli("translate --stats -F " + file);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("line=3\n") != std::string::npos);
  CHECK(r.out.find("line=6\n") != std::string::npos);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 2);
  const auto hoa = cli("translate -F " + file);
  CHECK(hoa.exit_code == 0);
  std::size_t automata = 0;
  for (std::size_t p = hoa.out.find("HOA: v1"); p != std::string::npos;
       p = hoa.out.find("HOA: v1", p + 1))
    ++automata;
  CHECK(automata == 2);
  const auto json = cli("translate --json -F " + file);
  REQUIRE(json.exit_code == 0);
  std::istringstream lines(json.out);
  int objects = 0;
  for (std::string line; std::getline(lines, line); ++objects)
    CHECK(nlohmann::json::parse(line).contains("states"));
  CHECK(objects == 2);
}

TEST_CASE("batch mode reads stdin and reports bad lines with file, line and column") {
  const auto r =
      run("sh -c \"printf 'G a\\na &&\\nF b\\n' | " COUPLET_CLI " translate --stats -F -\"");
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 2);  // the good lines still print
  CHECK(r.err.find("<stdin>:2: invalid formula: column 5: expected a formula") !=
        std::string::npos);
}

TEST_CASE("a formula too large to translate is a clear error") {
  std::string f;
  for (int i = 0; i < 60; ++i) f += (i ? " & F p" : "F p") + std::to_string(i);
  const auto r = cli("translate '" + f + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("too large to translate") != std::string::npos);
}

TEST_CASE("the translation benchmark prints its table, and names a missing pattern file") {
  const auto missing = cli("bench translate --patterns /nonexistent.tsv");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("cannot read the pattern file '/nonexistent.tsv'") != std::string::npos);
  const auto r = run("cd " COUPLET_SOURCE_DIR " && " COUPLET_CLI " bench translate --budget-ms 0");
  REQUIRE(r.exit_code == 0);
  for (const char* row : {"\ndac ", "\neh ", "\nsb ", "\npatterns ", "\ndepot ", "\ngf "})
    CHECK(r.out.find(row) != std::string::npos);
  CHECK(r.out.find("formulas  states   edges  >ltl2ba  >spot") != std::string::npos);
  CHECK(r.out.find("depot tasks:") != std::string::npos);
}
