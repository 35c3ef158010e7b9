#include "host/automata/hoa.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <vector>

#include "host/automata/degeneralize.h"
#include "host/automata/tgba.h"
#include "host/logic/bdd.h"
#include "host/util/error.h"

namespace couplet::automata {

namespace {
// `s` as an HOA string: in double quotes, a backslash before every `"` and `\`.
// `s` as an HOA string: in double quotes, with `"` and `\\` escaped.
std::string hoa_string(std::string_view s) {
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
  HoaPosition at;
};

// "SOURCE:LINE:COLUMN: what" when the text has a name, "HOA line L, column C: what" otherwise.
[[noreturn]] void fail_at(std::string_view source, HoaPosition at, const std::string& what) {
  if (source.empty())
    throw UserError("HOA line " + std::to_string(at.line) + ", column " +
                    std::to_string(at.column) + ": " + what);
  throw UserError(std::string(source) + ":" + std::to_string(at.line) + ":" +
                  std::to_string(at.column) + ": " + what);
}

class Lexer {
 public:
  Lexer(std::string_view t, std::string_view source) : t_(t), source_(source) {}

  Token next() {
    skip();
    Token tok;
    tok.at = here();
    if (p_ >= t_.size()) return tok;
    const char c = t_[p_];
    if (c == '"') {
      tok.kind = Token::kString;
      ++p_;
      while (p_ < t_.size() && t_[p_] != '"') {
        if (t_[p_] == '\\' && p_ + 1 < t_.size()) ++p_;
        if (t_[p_] == '\n') newline(p_);
        tok.text += t_[p_++];
      }
      if (p_ >= t_.size()) fail(tok.at, "unterminated string");
      ++p_;
      return tok;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      tok.kind = Token::kInt;
      while (p_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[p_]))) {
        tok.value = tok.value * 10 + (t_[p_++] - '0');
        if (tok.value > 1'000'000'000) fail(tok.at, "number too large");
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

  [[noreturn]] void fail(HoaPosition at, const std::string& what) const {
    fail_at(source_, at, what);
  }
  [[nodiscard]] std::string_view source() const { return source_; }

 private:
  [[nodiscard]] HoaPosition here() const { return {line_, static_cast<int>(p_ - line_start_) + 1}; }
  void newline(std::size_t at) {
    ++line_;
    line_start_ = at + 1;
  }
  void skip() {
    for (;;) {
      while (p_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[p_]))) {
        if (t_[p_] == '\n') newline(p_);
        ++p_;
      }
      if (t_.substr(p_, 2) == "/*") {
        const std::size_t end = t_.find("*/", p_ + 2);
        if (end == std::string_view::npos) fail(here(), "unterminated comment");
        for (std::size_t i = p_; i < end; ++i)
          if (t_[i] == '\n') newline(i);
        p_ = end + 2;
        continue;
      }
      return;
    }
  }

  std::string_view t_;
  std::string_view source_;
  std::size_t p_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

// An edge as read: guard over the AP: list, acceptance marks of the edge and its source state.
struct RawEdge {
  std::uint32_t dst = 0;
  logic::Bdd guard = logic::kBddFalse;
  Marks marks = 0;
};

enum class Condition { kSets, kAll, kNone };  // Inf of every set, `t`, `f`

class Reader {
 public:
  Reader(std::string_view text, std::string_view source) : lex_(text, source) { advance(); }

  HoaAutomaton run() {
    header();
    logic::BddManager bdd(static_cast<int>(out_.buchi.props.size()));
    body(bdd);
    if (condition_ == Condition::kSets && (sets_ > 1 || edge_marks_)) {
      general(bdd);
    } else {
      state_based(bdd);
    }
    return std::move(out_);
  }

 private:
  void header() {
    expect_word("HOA:");
    if (tok_.kind != Token::kWord || tok_.text != "v1") fail("expected version v1");
    advance();
    std::optional<long long> states, start;
    bool acceptance_seen = false, ap_seen = false;
    while (!is_word("--BODY--")) {
      if (tok_.kind != Token::kWord || tok_.text.empty() || tok_.text.back() != ':')
        fail("expected a header item or --BODY--");
      const std::string item = tok_.text;
      advance();
      if (item == "States:") {
        states = integer();
      } else if (item == "Start:") {
        if (start) fail("only one initial state is supported (a second Start: header)");
        start = integer();
        if (is_punct("&")) fail("conjunctive initial states (alternation) are not supported");
      } else if (item == "AP:") {
        if (ap_seen) fail("only one AP: header is allowed");
        ap_seen = true;
        propositions();
      } else if (item == "Acceptance:") {
        if (acceptance_seen) fail("only one Acceptance: header is allowed");
        acceptance_seen = true;
        acceptance();
      } else {
        // name:, tool:, acc-name:, properties: and unknown items: skip their values.
        while (!(tok_.kind == Token::kWord && !tok_.text.empty() && tok_.text.back() == ':') &&
               !is_word("--BODY--")) {
          if (tok_.kind == Token::kEnd) fail("expected --BODY--");
          advance();
        }
      }
    }
    if (!states) fail("missing States: header");
    if (!start) fail("missing Start: header");
    if (!acceptance_seen) fail("missing Acceptance: header");
    n_ = static_cast<std::size_t>(*states);
    if (n_ == 0) fail("an automaton needs at least one state");
    if (n_ > kMaxHoaStates)
      fail("at most " + std::to_string(kMaxHoaStates) + " states are supported, not " +
           std::to_string(n_));
    if (static_cast<std::size_t>(*start) >= n_) fail("Start: names no state");
    advance();
    out_.buchi.initial = static_cast<std::uint32_t>(*start);
  }

  void propositions() {
    const long long n = integer();
    if (n > 64) fail("at most 64 atomic propositions are supported");
    auto& props = out_.buchi.props;
    for (long long i = 0; i < n; ++i) {
      if (tok_.kind != Token::kString) fail("expected a quoted proposition name");
      if (std::find(props.begin(), props.end(), tok_.text) != props.end())
        fail("proposition \"" + tok_.text + "\" is named twice in AP:");
      props.push_back(tok_.text);
      out_.ap_at.push_back(tok_.at);
      advance();
    }
    out_.negated_at.assign(props.size(), std::nullopt);
  }

  // Acceptance: n t | n f | n Inf(i)&Inf(j)&... naming every set below n once.
  void acceptance() {
    const long long sets = integer();
    if (sets > kMaxAcceptanceSets)
      fail("at most " + std::to_string(kMaxAcceptanceSets) + " acceptance sets are supported");
    sets_ = static_cast<int>(sets);
    out_.acceptance_sets = sets_;
    if (is_word("t") || is_word("f")) {
      condition_ = tok_.text == "t" ? Condition::kAll : Condition::kNone;
      advance();
      return;
    }
    Marks seen = 0;
    for (;;) {
      if (!is_word("Inf")) unsupported_acceptance();
      advance();
      expect_punct("(");
      const HoaPosition at = tok_.at;
      const long long i = integer();
      if (i >= sets) lex_.fail(at, "acceptance set " + std::to_string(i) + " out of range");
      if ((seen >> i) & 1u) lex_.fail(at, "Inf(" + std::to_string(i) + ") named twice");
      seen |= Marks{1} << i;
      expect_punct(")");
      if (!is_punct("&")) break;
      advance();
    }
    if (is_punct("|")) unsupported_acceptance();
    const Marks all = sets >= 64 ? ~Marks{0} : (Marks{1} << sets) - 1;
    if (seen != all)
      fail("generalized Büchi acceptance names every set: Inf(0)&...&Inf(" +
           std::to_string(sets - 1) + ")");
  }

  [[noreturn]] void unsupported_acceptance() const {
    fail("unsupported acceptance condition at '" + tok_.text +
         "': couplet reads Büchi (1 Inf(0)) and generalized Büchi (n Inf(0)&...&Inf(n-1)) "
         "automata, not co-Büchi, Rabin, Streett, parity or others with Fin or '|' (convert the "
         "automaton first, e.g. with Spot's autfilt --ba)");
  }

  void body(logic::BddManager& bdd) {
    state_marks_.assign(n_, 0);
    edges_.resize(n_);
    std::vector<bool> declared(n_, false);
    while (!is_word("--END--")) {
      if (is_word("--ABORT--")) fail("the automaton was aborted (--ABORT--)");
      if (!is_word("State:")) fail("expected State: or --END--");
      advance();
      if (is_punct("[")) fail("state labels are not supported: label each edge instead");
      const HoaPosition at = tok_.at;
      const auto s = static_cast<std::size_t>(integer());
      if (s >= n_) lex_.fail(at, "state number out of range");
      if (declared[s]) lex_.fail(at, "state declared twice");
      declared[s] = true;
      if (tok_.kind == Token::kString) advance();  // state name
      if (is_punct("{")) state_marks_[s] = marks();
      while (is_punct("[")) {
        advance();
        const logic::Bdd g = expression(bdd, false);
        expect_punct("]");
        const HoaPosition dat = tok_.at;
        const long long d = integer();
        if (static_cast<std::size_t>(d) >= n_) lex_.fail(dat, "edge target out of range");
        if (is_punct("&")) fail("universal branching (alternating automata) is not supported");
        Marks m = 0;
        if (is_punct("{")) {
          m = marks();
          edge_marks_ = true;
        }
        edges_[s].push_back({static_cast<std::uint32_t>(d), g, m});
      }
      if (tok_.kind == Token::kInt)
        fail("implicit labels are not supported: write each edge's label, e.g. [0&!1] 2");
    }
  }

  Marks marks() {
    advance();  // '{'
    Marks m = 0;
    while (!is_punct("}")) {
      const HoaPosition at = tok_.at;
      const long long i = integer();
      if (i >= std::max(sets_, 0)) lex_.fail(at, "acceptance set out of range");
      m |= Marks{1} << i;
    }
    advance();
    return m;
  }

  // Büchi with marks on states (or no marks at all): kept as written, edges to one target merged.
  void state_based(logic::BddManager& bdd) {
    Buchi& b = out_.buchi;
    b.accepting.assign(n_, condition_ == Condition::kAll);
    b.edges.resize(n_);
    for (std::size_t s = 0; s < n_; ++s) {
      if (condition_ == Condition::kSets && state_marks_[s] != 0) b.accepting[s] = true;
      std::map<std::uint32_t, logic::Bdd> merged;
      for (const RawEdge& e : edges_[s]) {
        auto [it, fresh] = merged.emplace(e.dst, logic::kBddFalse);
        it->second = bdd.bdd_or(it->second, e.guard);
      }
      for (const auto& [d, g] : merged)
        if (g != logic::kBddFalse) b.edges[s].push_back({d, bdd.cover(g)});
    }
  }

  // Marks on transitions or several sets: degeneralized to state-based Büchi.
  void general(logic::BddManager& bdd) {
    Tgba a;
    a.bdd = &bdd;
    a.initial = out_.buchi.initial;
    a.num_sets = sets_;
    a.out.resize(n_);
    for (std::size_t s = 0; s < n_; ++s)
      for (const RawEdge& e : edges_[s])
        if (e.guard != logic::kBddFalse)
          a.out[s].push_back({e.dst, e.guard, (e.marks | state_marks_[s]) & a.all_sets()});
    DegeneralizeOptions options;
    options.max_states = kMaxHoaStates;
    Tgba d;
    try {
      d = degeneralize(a, options);
    } catch (const UserError&) {
      fail_at(lex_.source(), {1, 1},
              "degeneralizing needs more than " + std::to_string(kMaxHoaStates) + " states");
    }
    std::vector<std::string> props = std::move(out_.buchi.props);
    out_.buchi = to_buchi(d, std::move(props));
    out_.degeneralized = true;
  }

  void advance() { tok_ = lex_.next(); }
  [[noreturn]] void fail(const std::string& what) const { lex_.fail(tok_.at, what); }
  [[nodiscard]] bool is_word(const char* w) const {
    return tok_.kind == Token::kWord && tok_.text == w;
  }
  [[nodiscard]] bool is_punct(const char* p) const {
    return tok_.kind == Token::kPunct && tok_.text == p;
  }

  long long integer() {
    if (tok_.kind != Token::kInt) fail("expected a number");
    const long long v = tok_.value;
    advance();
    return v;
  }
  void expect_word(const char* w) {
    if (!is_word(w)) fail(std::string("expected ") + w);
    advance();
  }
  void expect_punct(const char* p) {
    if (!is_punct(p)) fail(std::string("expected '") + p + "'");
    advance();
  }

  // label := conj ('|' conj)*; conj := atom ('&' atom)*; atom := t | f | INT | !atom | (label).
  // `negated`: under an odd number of '!', for the polarity of each proposition.
  logic::Bdd expression(logic::BddManager& bdd, bool negated) {
    logic::Bdd r = conjunction(bdd, negated);
    while (is_punct("|")) {
      advance();
      r = bdd.bdd_or(r, conjunction(bdd, negated));
    }
    return r;
  }
  logic::Bdd conjunction(logic::BddManager& bdd, bool negated) {
    logic::Bdd r = atom(bdd, negated);
    while (is_punct("&")) {
      advance();
      r = bdd.bdd_and(r, atom(bdd, negated));
    }
    return r;
  }
  logic::Bdd atom(logic::BddManager& bdd, bool negated) {
    if (++depth_ > 200) fail("label nested too deeply");
    logic::Bdd r;
    if (is_word("t")) {
      advance();
      r = logic::kBddTrue;
    } else if (is_word("f")) {
      advance();
      r = logic::kBddFalse;
    } else if (tok_.kind == Token::kInt) {
      const HoaPosition at = tok_.at;
      const long long v = integer();
      if (static_cast<std::size_t>(v) >= out_.buchi.props.size())
        lex_.fail(at, "proposition index out of range");
      auto& first = out_.negated_at[static_cast<std::size_t>(v)];
      if (negated && !first) first = at;
      r = bdd.var(static_cast<int>(v));
    } else if (is_punct("!")) {
      advance();
      r = bdd.bdd_not(atom(bdd, !negated));
    } else if (is_punct("(")) {
      advance();
      r = expression(bdd, negated);
      expect_punct(")");
    } else if (is_punct("@")) {
      fail("aliases (@name) are not supported in labels");
    } else {
      fail("expected a label (t, f, a proposition number, '!' or '(')");
    }
    --depth_;
    return r;
  }

  Lexer lex_;
  Token tok_;
  HoaAutomaton out_;
  std::size_t n_ = 0;
  int sets_ = 0;
  Condition condition_ = Condition::kSets;
  bool edge_marks_ = false;
  std::vector<Marks> state_marks_;
  std::vector<std::vector<RawEdge>> edges_;
  int depth_ = 0;
};

}  // namespace

std::string write_hoa(const Buchi& b, std::string_view name) {
  std::string out = "HOA: v1\n";
  if (!name.empty()) {
    out += "name: ";
    out += hoa_string(name);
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
    out += hoa_string(p);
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

HoaAutomaton read_hoa_automaton(std::string_view text, std::string_view source) {
  return Reader(text, source).run();
}

Buchi read_hoa(std::string_view text) {
  return read_hoa_automaton(text).buchi;
}

}  // namespace couplet::automata
