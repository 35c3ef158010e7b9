// The parser: every operator spelling, Spot's precedence and associativity, propositions in order
// of first appearance, and errors with their columns and carets.
#include <doctest/doctest.h>

#include <string>

#include "host/ltl/parser.h"
#include "host/ltl/printer.h"

using namespace couplet::ltl;

namespace {

Formula parse_ok(Arena& a, const std::string& text) {
  const ParseResult r = parse(text, a);
  INFO(text);
  REQUIRE(r.ok());
  return r.formula;
}

struct Row {
  const char* text;
  const char* same_as;
};

}  // namespace

TEST_CASE("every operator spelling parses to the same formula as its canonical form") {
  const Row rows[] = {
      {"true", "1"},          {"false", "0"},       {"!a", "~a"},           {"a && b", "a & b"},
      {"a /\\ b", "a & b"},   {"a || b", "a | b"},  {"a \\/ b", "a | b"},   {"a -> b", "a => b"},
      {"a <-> b", "a <=> b"}, {"<> a", "F a"},      {"[] a", "G a"},        {"a V b", "a R b"},
      {"X a", "X(a)"},        {"\"a\"", "a"},       {"a ^ b", "(a) ^ (b)"}, {"a W b", "(a) W (b)"},
      {"a M b", "(a) M (b)"}, {"a U b", "(a)U(b)"}, {"[]<>a", "G F a"},     {"GFa", "G(F(a))"},
      {"Xp0", "X p0"},        {"<>[]!a", "F G !a"}, {"X[]a", "X G a"},      {"((((a))))", "a"},
  };
  for (const Row& r : rows) {
    SUBCASE(r.text) {
      Arena a;
      CHECK(parse_ok(a, r.text) == parse_ok(a, r.same_as));
    }
  }
}

TEST_CASE("precedence and associativity follow Spot") {
  const Row rows[] = {
      {"a | b & c", "a | (b & c)"},
      {"a & b | c & d", "(a & b) | (c & d)"},
      {"a | b ^ c", "a | (b ^ c)"},
      {"a ^ b & c", "a ^ (b & c)"},
      {"a ^ b ^ c", "(a ^ b) ^ c"},
      {"a -> b -> c", "a -> (b -> c)"},
      {"a <-> b <-> c", "a <-> (b <-> c)"},
      {"a -> b <-> c", "a -> (b <-> c)"},
      {"a <-> b -> c", "a <-> (b -> c)"},
      {"a -> b | c", "a -> (b | c)"},
      {"a | b -> c", "(a | b) -> c"},
      {"a U b U c", "a U (b U c)"},
      {"a R b U c", "a R (b U c)"},
      {"a W b M c", "a W (b M c)"},
      {"a U b & c", "(a U b) & c"},
      {"a & b U c", "a & (b U c)"},
      {"!a U b", "(!a) U b"},
      {"X a U b", "(X a) U b"},
      {"F a & b", "(F a) & b"},
      {"G a -> F b", "(G a) -> (F b)"},
      {"!a & b", "(!a) & b"},
      {"! X a", "!(X a)"},
      {"a U !b", "a U (!b)"},
  };
  for (const Row& r : rows) {
    SUBCASE(r.text) {
      Arena a;
      const Formula x = parse_ok(a, r.text);
      CHECK(x == parse_ok(a, r.same_as));
    }
  }
  Arena a;
  CHECK(parse_ok(a, "a -> b -> c").right().is(Op::kImplies));
  CHECK(parse_ok(a, "a ^ b ^ c").left().is(Op::kXor));
  CHECK_FALSE(parse_ok(a, "a | b & c").is(Op::kAnd));
}

TEST_CASE("propositions are listed in order of first appearance, quoted ones by name") {
  Arena a;
  const ParseResult r = parse("b & \"x y\" & a & b | c_1", a);
  REQUIRE(r.ok());
  CHECK(r.props == std::vector<std::string>{"b", "x y", "a", "c_1"});
  const ParseResult keywords = parse("\"true\" & _u9", a);
  REQUIRE(keywords.ok());
  CHECK(keywords.props == std::vector<std::string>{"true", "_u9"});
  CHECK(to_string(keywords.formula) == "\"true\" & _u9");
}

TEST_CASE("syntax errors come back with the column, a message and a caret line") {
  struct Bad {
    const char* text;
    int column;
    const char* fragment;
  };
  const Bad rows[] = {
      {"", 1, "expected a formula"},
      {"a &", 4, "expected a formula"},
      {"a U", 4, "the end of the formula"},
      {"!", 2, "expected a formula"},
      {"a b", 3, "expected a binary operator"},
      {"(a", 3, "missing ')'"},
      {"((a) & (b)", 11, "column 1"},
      {"a)", 2, "unmatched ')'"},
      {"a & @", 5, "unexpected '@'"},
      {"a & B", 5, "unexpected 'B'"},
      {"A & b", 1, "unexpected 'A'"},
      {"2 | a", 1, "numeric constants"},
      {"a & \"bc", 5, "unterminated"},
      {"a & \"\"", 5, "empty"},
      {"a <- b", 3, "unexpected '<'"},
      {"a & (b |)", 9, "found ')'"},
      {"a -> -> b", 6, "found '->'"},
  };
  for (const Bad& b : rows) {
    SUBCASE(b.text) {
      Arena a;
      const ParseResult r = parse(b.text, a);
      REQUIRE_FALSE(r.ok());
      CHECK(r.formula.is_null());
      REQUIRE(r.errors.size() == 1);
      const ParseError& e = r.errors[0];
      CHECK(e.column == b.column);
      CHECK(e.message.find(b.fragment) != std::string::npos);
      CHECK(e.caret == std::string(static_cast<std::size_t>(b.column - 1), ' ') + "^");
    }
  }
}

TEST_CASE("the formatted error shows the formula with the caret under the column") {
  Arena a;
  const std::string text = "G(a -> F b";
  const ParseResult r = parse(text, a);
  REQUIRE_FALSE(r.ok());
  const std::string msg = format_error(r.errors[0], text);
  CHECK(msg == "column 11: missing ')' to close the '(' at column 2\n  G(a -> F b\n            ^");
  // A long formula is cut around the column, and the caret still points at it.
  std::string longer(500, ' ');
  longer += "a &";
  const ParseResult l = parse(longer, a);
  const std::string cut = format_error(l.errors[0], longer);
  const auto nl = cut.find('\n');
  const auto nl2 = cut.find('\n', nl + 1);
  const std::string line = cut.substr(nl + 1, nl2 - nl - 1), caret = cut.substr(nl2 + 1);
  CHECK(line.size() < 100);
  CHECK(caret.size() == line.size() + 1);
  CHECK(caret.back() == '^');
}

TEST_CASE("tabs in the text keep the caret aligned") {
  Arena a;
  const ParseResult r = parse("\ta &", a);
  REQUIRE_FALSE(r.ok());
  CHECK(r.errors[0].caret == "\t   ^");
}

TEST_CASE("deep nesting never overflows the stack") {
  Arena a;
  SUBCASE("10,000 parentheses are fine: they add no operator") {
    std::string text(10000, '(');
    text += 'a';
    text.append(10000, ')');
    const ParseResult r = parse(text, a);
    REQUIRE(r.ok());
    CHECK(r.formula == a.ap("a"));
  }
  SUBCASE("10,000 negations collapse") {
    std::string text(10000, '!');
    text += 'a';
    const ParseResult r = parse(text, a);
    REQUIRE(r.ok());
    CHECK(r.formula == a.ap("a"));
  }
  SUBCASE("10,000 nested X are refused with a clear error") {
    std::string text;
    for (int i = 0; i < 10000; ++i) text += "X(";
    text += 'a';
    text.append(10000, ')');
    const ParseResult r = parse(text, a);
    REQUIRE_FALSE(r.ok());
    CHECK(r.errors[0].message.find("nested too deeply") != std::string::npos);
    CHECK(r.errors[0].message.find(std::to_string(kMaxDepth)) != std::string::npos);
  }
  SUBCASE("a 10,000-deep right-nested until is refused") {
    std::string text;
    for (int i = 0; i < 10000; ++i) text += "a U (";
    text += 'b';
    text.append(10000, ')');
    const ParseResult r = parse(text, a);
    REQUIRE_FALSE(r.ok());
    CHECK(r.errors[0].message.find("nested too deeply") != std::string::npos);
  }
  SUBCASE("a long chain of the same associative operator is one node") {
    std::string text = "a0";
    for (int i = 1; i < 50000; ++i) {
      text += " & a";
      text += std::to_string(i % 60);
    }
    const ParseResult r = parse(text, a);
    REQUIRE(r.ok());
    CHECK(r.formula.is(Op::kAnd));
    CHECK(r.formula.arity() == 60);
  }
  SUBCASE("a chain nested with parentheses is flattened in linear time") {
    std::string text;
    for (int i = 0; i < 20000; ++i) {
      text += 'a';
      text += std::to_string(i % 50);
      text += " | (";
    }
    text += 'b';
    text.append(20000, ')');
    const ParseResult r = parse(text, a);
    REQUIRE(r.ok());
    CHECK(r.formula.arity() == 51);
  }
}

TEST_CASE("at most 64 distinct propositions") {
  Arena a;
  std::string ok = "p0", bad;
  for (int i = 1; i < 64; ++i) {
    ok += " & p";
    ok += std::to_string(i);
  }
  const ParseResult r = parse(ok, a);
  REQUIRE(r.ok());
  CHECK(r.props.size() == 64);
  bad = ok;
  bad += " | p0 | extra";
  const ParseResult e = parse(bad, a);
  REQUIRE_FALSE(e.ok());
  CHECK(e.errors[0].message.find("at most 64") != std::string::npos);
  CHECK(e.errors[0].message.find("'extra'") != std::string::npos);
  CHECK(e.errors[0].column == static_cast<int>(bad.size()) - 4);
}
