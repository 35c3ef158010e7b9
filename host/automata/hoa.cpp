#include "host/automata/hoa.h"

#include <cctype>
#include <map>
#include <optional>
#include <vector>

#include "host/logic/bdd.h"
#include "host/util/error.h"

namespace couplet::automata {

namespace {

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

std::string label(const std::vector<Cube>& guard, std::size_t props) {
  if (guard.empty()) return "f";
  std::string out;
  for (std::size_t c = 0; c < guard.size(); ++c) {
    if (c > 0) out += " | ";
    if (guard[c].is_true()) {
      out += 't';
      continue;
    }
    bool first = true;
    for (std::size_t i = 0; i < props && i < 64; ++i) {
      const PropSet bit = PropSet{1} << i;
      if (!((guard[c].pos | guard[c].neg) & bit)) continue;
      if (!first) out += '&';
      first = false;
      if (guard[c].neg & bit) out += '!';
      out += std::to_string(i);
    }
  }
  return out;
}

struct Token {
  enum Kind { kEnd, kWord, kInt, kString, kPunct } kind = kEnd;
  std::string text;
  long long value = 0;
  int line = 0;
};

class Lexer {
 public:
  explicit Lexer(std::string_view t) : t_(t) {}

  Token next() {
    skip();
    Token tok;
    tok.line = line_;
    if (p_ >= t_.size()) return tok;
    const char c = t_[p_];
    if (c == '"') {
      tok.kind = Token::kString;
      ++p_;
      while (p_ < t_.size() && t_[p_] != '"') {
        if (t_[p_] == '\\' && p_ + 1 < t_.size()) ++p_;
        if (t_[p_] == '\n') ++line_;
        tok.text += t_[p_++];
      }
      if (p_ >= t_.size()) fail(tok.line, "unterminated string");
      ++p_;
      return tok;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      tok.kind = Token::kInt;
      while (p_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[p_]))) {
        tok.value = tok.value * 10 + (t_[p_++] - '0');
        if (tok.value > 1'000'000'000) fail(tok.line, "number too large");
      }
      return tok;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
      tok.kind = Token::kWord;
      while (p_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[p_])) || t_[p_] == '_' ||
                                t_[p_] == '-' || t_[p_] == ':'))
        tok.text += t_[p_++];
      return tok;
    }
    tok.kind = Token::kPunct;
    tok.text = std::string(1, c);
    ++p_;
    return tok;
  }

  [[noreturn]] static void fail(int line, const std::string& what) {
    throw UserError("HOA line " + std::to_string(line) + ": " + what);
  }

 private:
  void skip() {
    for (;;) {
      while (p_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[p_]))) {
        if (t_[p_] == '\n') ++line_;
        ++p_;
      }
      if (t_.substr(p_, 2) == "/*") {
        const std::size_t end = t_.find("*/", p_ + 2);
        if (end == std::string_view::npos) fail(line_, "unterminated comment");
        for (std::size_t i = p_; i < end; ++i)
          if (t_[i] == '\n') ++line_;
        p_ = end + 2;
        continue;
      }
      return;
    }
  }

  std::string_view t_;
  std::size_t p_ = 0;
  int line_ = 1;
};

class Reader {
 public:
  explicit Reader(std::string_view text) : lex_(text) { advance(); }

  Buchi run() {
    expect_word("HOA:");
    if (tok_.kind != Token::kWord || tok_.text != "v1") fail("expected version v1");
    advance();
    std::optional<long long> states, start;
    bool all_accepting = false;
    bool acceptance_seen = false;
    bool ap_seen = false;
    while (!(tok_.kind == Token::kWord && tok_.text == "--BODY--")) {
      if (tok_.kind != Token::kWord || tok_.text.empty() || tok_.text.back() != ':')
        fail("expected a header item or --BODY--");
      const std::string item = tok_.text;
      advance();
      if (item == "States:") {
        states = integer();
      } else if (item == "Start:") {
        if (start) fail("only one initial state is supported");
        start = integer();
        if (tok_.kind == Token::kPunct && tok_.text == "&")
          fail("conjunctive initial states are not supported");
      } else if (item == "AP:") {
        if (ap_seen) fail("only one AP: header is allowed");
        ap_seen = true;
        const long long n = integer();
        if (n > 64) fail("at most 64 atomic propositions are supported");
        for (long long i = 0; i < n; ++i) {
          if (tok_.kind != Token::kString) fail("expected a quoted proposition name");
          b_.props.push_back(tok_.text);
          advance();
        }
      } else if (item == "Acceptance:") {
        acceptance_seen = true;
        const long long sets = integer();
        if (sets == 0 && tok_.kind == Token::kWord && tok_.text == "t") {
          all_accepting = true;
          advance();
        } else if (sets == 1 && tok_.kind == Token::kWord && tok_.text == "Inf") {
          advance();
          expect_punct("(");
          if (integer() != 0) fail("expected Inf(0)");
          expect_punct(")");
        } else {
          fail("only Buchi acceptance (1 Inf(0)) or 0 t is supported");
        }
      } else {
        // name:, tool:, acc-name:, properties: and unknown items: skip their values.
        while (!(tok_.kind == Token::kWord && !tok_.text.empty() && tok_.text.back() == ':') &&
               !(tok_.kind == Token::kWord && tok_.text == "--BODY--")) {
          if (tok_.kind == Token::kEnd) fail("expected --BODY--");
          advance();
        }
      }
    }
    advance();
    if (!states) fail("missing States: header");
    if (!start) fail("missing Start: header");
    if (!acceptance_seen) fail("missing Acceptance: header");
    const auto n = static_cast<std::size_t>(*states);
    if (n == 0) fail("an automaton needs at least one state");
    if (n > kMaxHoaStates)
      fail("at most " + std::to_string(kMaxHoaStates) + " states are supported, not " +
           std::to_string(n));
    if (static_cast<std::size_t>(*start) >= n) fail("Start: names no state");
    b_.initial = static_cast<std::uint32_t>(*start);
    b_.accepting.assign(n, all_accepting);
    b_.edges.resize(n);
    logic::BddManager bdd(static_cast<int>(b_.props.size()));
    std::vector<std::map<std::uint32_t, logic::Bdd>> merged(n);
    std::vector<bool> declared(n, false);
    while (!(tok_.kind == Token::kWord && tok_.text == "--END--")) {
      if (!(tok_.kind == Token::kWord && tok_.text == "State:")) fail("expected State: or --END--");
      advance();
      const long long s = integer();
      if (static_cast<std::size_t>(s) >= n) fail("state number out of range");
      if (declared[static_cast<std::size_t>(s)]) fail("state declared twice");
      declared[static_cast<std::size_t>(s)] = true;
      if (tok_.kind == Token::kString) advance();  // state name
      if (tok_.kind == Token::kPunct && tok_.text == "{") {
        advance();
        while (!(tok_.kind == Token::kPunct && tok_.text == "}")) {
          if (integer() != 0) fail("acceptance set out of range");
          b_.accepting[static_cast<std::size_t>(s)] = true;
        }
        advance();
      }
      while (tok_.kind == Token::kPunct && tok_.text == "[") {
        advance();
        const logic::Bdd g = expression(bdd);
        expect_punct("]");
        const long long d = integer();
        if (static_cast<std::size_t>(d) >= n) fail("edge target out of range");
        if (tok_.kind == Token::kPunct && tok_.text == "{")
          fail("transition-based acceptance marks are not supported");
        auto [it, fresh] = merged[static_cast<std::size_t>(s)].emplace(
            static_cast<std::uint32_t>(d), logic::kBddFalse);
        it->second = bdd.bdd_or(it->second, g);
      }
      if (tok_.kind == Token::kInt) fail("implicit labels are not supported");
    }
    for (std::size_t s = 0; s < n; ++s)
      for (const auto& [d, g] : merged[s])
        if (g != logic::kBddFalse) b_.edges[s].push_back({d, bdd.cover(g)});
    return b_;
  }

 private:
  void advance() { tok_ = lex_.next(); }
  [[noreturn]] void fail(const std::string& what) const { Lexer::fail(tok_.line, what); }

  long long integer() {
    if (tok_.kind != Token::kInt) fail("expected a number");
    const long long v = tok_.value;
    advance();
    return v;
  }
  void expect_word(const char* w) {
    if (tok_.kind != Token::kWord || tok_.text != w) fail(std::string("expected ") + w);
    advance();
  }
  void expect_punct(const char* p) {
    if (tok_.kind != Token::kPunct || tok_.text != p) fail(std::string("expected '") + p + "'");
    advance();
  }

  // label := conj ('|' conj)*; conj := atom ('&' atom)*; atom := t | f | INT | !atom | (label)
  logic::Bdd expression(logic::BddManager& bdd) {
    logic::Bdd r = conjunction(bdd);
    while (tok_.kind == Token::kPunct && tok_.text == "|") {
      advance();
      r = bdd.bdd_or(r, conjunction(bdd));
    }
    return r;
  }
  logic::Bdd conjunction(logic::BddManager& bdd) {
    logic::Bdd r = atom(bdd);
    while (tok_.kind == Token::kPunct && tok_.text == "&") {
      advance();
      r = bdd.bdd_and(r, atom(bdd));
    }
    return r;
  }
  logic::Bdd atom(logic::BddManager& bdd) {
    if (++depth_ > 200) fail("label nested too deeply");
    logic::Bdd r;
    if (tok_.kind == Token::kWord && tok_.text == "t") {
      advance();
      r = logic::kBddTrue;
    } else if (tok_.kind == Token::kWord && tok_.text == "f") {
      advance();
      r = logic::kBddFalse;
    } else if (tok_.kind == Token::kInt) {
      const long long v = integer();
      if (static_cast<std::size_t>(v) >= b_.props.size()) fail("proposition index out of range");
      r = bdd.var(static_cast<int>(v));
    } else if (tok_.kind == Token::kPunct && tok_.text == "!") {
      advance();
      r = bdd.bdd_not(atom(bdd));
    } else if (tok_.kind == Token::kPunct && tok_.text == "(") {
      advance();
      r = expression(bdd);
      expect_punct(")");
    } else {
      fail("expected a label (t, f, a proposition number, '!' or '(')");
    }
    --depth_;
    return r;
  }

  Lexer lex_;
  Token tok_;
  Buchi b_;
  int depth_ = 0;
};

}  // namespace

std::string write_hoa(const Buchi& b, std::string_view name) {
  std::string out = "HOA: v1\n";
  if (!name.empty()) {
    out += "name: ";
    out += quoted(name);
    out += '\n';
  }
  out += "States: ";
  out += std::to_string(b.state_count());
  out += "\nStart: ";
  out += std::to_string(b.initial);
  out += "\nAP: ";
  out += std::to_string(b.props.size());
  for (const auto& p : b.props) {
    out += ' ';
    out += quoted(p);
  }
  out += "\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n";
  out += "properties: trans-labels explicit-labels state-acc\n--BODY--\n";
  for (std::size_t s = 0; s < b.state_count(); ++s) {
    out += "State: ";
    out += std::to_string(s);
    if (b.accepting[s]) out += " {0}";
    out += '\n';
    for (const BuchiEdge& e : b.edges[s]) {
      out += '[';
      out += label(e.guard, b.props.size());
      out += "] ";
      out += std::to_string(e.target);
      out += '\n';
    }
  }
  out += "--END--\n";
  return out;
}

Buchi read_hoa(std::string_view text) {
  return Reader(text).run();
}

}  // namespace couplet::automata
