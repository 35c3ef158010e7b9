#include "host/ltl/parser.h"

#include <algorithm>
#include <optional>
#include <unordered_map>

namespace couplet::ltl {

namespace {

enum class Tok : std::uint8_t {
  kEnd,
  kLParen,
  kRParen,
  kTrue,
  kFalse,
  kAp,
  kUnary,   // op says which
  kBinary,  // op says which
};

struct Token {
  Tok kind = Tok::kEnd;
  Op op = Op::kTrue;
  int column = 0;         // 1-based
  std::string_view text;  // as written, for messages
  std::string_view name;  // kAp: the proposition (without quotes)
};

bool is_ap_start(char c) {
  return (c >= 'a' && c <= 'z') || c == '_';
}
bool is_ap_char(char c) {
  return is_ap_start(c) || (c >= '0' && c <= '9');
}

// Binding strength of binary operators; unary operators bind tighter than all of them.
int precedence(Op op) {
  switch (op) {
    case Op::kImplies:
    case Op::kEquiv:
      return 1;
    case Op::kOr:
      return 2;
    case Op::kXor:
      return 3;
    case Op::kAnd:
      return 4;
    default:
      return 5;  // U R W M
  }
}
constexpr int kUnaryPrecedence = 6;

bool right_associative(Op op) {
  // And/Or are associative; keeping them on the stack lets one n-ary node take a whole chain.
  return op != Op::kXor;
}

std::string describe(const Token& t) {
  if (t.kind == Tok::kEnd) return "the end of the formula";
  std::string s(1, '\'');
  s.append(t.text);
  s += '\'';
  return s;
}

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  // Returns the next token, or an error message (the column is then in error_column()).
  std::optional<Token> next(std::string& error) {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
    Token t;
    t.column = static_cast<int>(pos_) + 1;
    error_column_ = t.column;
    if (pos_ >= text_.size()) {
      t.kind = Tok::kEnd;
      return t;
    }
    const char c = text_[pos_];
    auto take = [&](std::size_t n, Tok kind, Op op = Op::kTrue) {
      t.kind = kind;
      t.op = op;
      t.text = text_.substr(pos_, n);
      pos_ += n;
      return t;
    };
    auto starts = [&](std::string_view s) { return text_.substr(pos_, s.size()) == s; };

    if (c == '(') return take(1, Tok::kLParen);
    if (c == ')') return take(1, Tok::kRParen);
    if (c == '!' || c == '~') return take(1, Tok::kUnary, Op::kNot);
    if (starts("<->")) return take(3, Tok::kBinary, Op::kEquiv);
    if (starts("<=>")) return take(3, Tok::kBinary, Op::kEquiv);
    if (starts("<>")) return take(2, Tok::kUnary, Op::kFinally);
    if (starts("[]")) return take(2, Tok::kUnary, Op::kGlobally);
    if (starts("->")) return take(2, Tok::kBinary, Op::kImplies);
    if (starts("=>")) return take(2, Tok::kBinary, Op::kImplies);
    if (starts("&&")) return take(2, Tok::kBinary, Op::kAnd);
    if (starts("/\\")) return take(2, Tok::kBinary, Op::kAnd);
    if (c == '&') return take(1, Tok::kBinary, Op::kAnd);
    if (starts("||")) return take(2, Tok::kBinary, Op::kOr);
    if (starts("\\/")) return take(2, Tok::kBinary, Op::kOr);
    if (c == '|') return take(1, Tok::kBinary, Op::kOr);
    if (c == '^') return take(1, Tok::kBinary, Op::kXor);
    switch (c) {
      case 'X':
        return take(1, Tok::kUnary, Op::kNext);
      case 'F':
        return take(1, Tok::kUnary, Op::kFinally);
      case 'G':
        return take(1, Tok::kUnary, Op::kGlobally);
      case 'U':
        return take(1, Tok::kBinary, Op::kUntil);
      case 'R':
      case 'V':
        return take(1, Tok::kBinary, Op::kRelease);
      case 'W':
        return take(1, Tok::kBinary, Op::kWeakUntil);
      case 'M':
        return take(1, Tok::kBinary, Op::kStrongRelease);
      default:
        break;
    }
    if (c == '"') {
      const std::size_t close = text_.find('"', pos_ + 1);
      if (close == std::string_view::npos) {
        error = "unterminated quoted proposition (missing closing '\"')";
        return std::nullopt;
      }
      if (close == pos_ + 1) {
        error = "empty quoted proposition name";
        return std::nullopt;
      }
      const std::string_view name = text_.substr(pos_ + 1, close - pos_ - 1);
      if (name.find('\n') != std::string_view::npos) {
        error = "a quoted proposition cannot span lines";
        return std::nullopt;
      }
      t.name = name;
      return take(close - pos_ + 1, Tok::kAp);
    }
    if (is_ap_start(c) || (c >= '0' && c <= '9')) {
      std::size_t end = pos_;
      while (end < text_.size() && is_ap_char(text_[end])) ++end;
      const std::string_view word = text_.substr(pos_, end - pos_);
      if (word == "true" || word == "1") return take(word.size(), Tok::kTrue);
      if (word == "false" || word == "0") return take(word.size(), Tok::kFalse);
      if (!is_ap_start(c)) {
        error = "unexpected '" + std::string(word) +
                "': the only numeric constants are 1 and 0, and a proposition starts with a "
                "lowercase letter or '_'";
        return std::nullopt;
      }
      t.name = word;
      return take(word.size(), Tok::kAp);
    }
    if (c >= 'A' && c <= 'Z') {
      error = std::string("unexpected '") + c +
              "': the temporal operators are X F G U R V W M; propositions are lowercase "
              "([a-z_][a-z0-9_]*) or quoted";
      return std::nullopt;
    }
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
      error = "unexpected byte " + std::to_string(static_cast<unsigned char>(c)) +
              " (not part of the LTL syntax)";
      return std::nullopt;
    }
    error = std::string("unexpected '") + c + "' (not part of the LTL syntax)";
    return std::nullopt;
  }

  [[nodiscard]] int error_column() const { return error_column_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int error_column_ = 1;
};

struct StackOp {
  Tok kind;  // kLParen, kUnary or kBinary
  Op op;
  int column;
  int prec;
};

class Parser {
 public:
  Parser(std::string_view text, Arena& arena, ParseResult& out)
      : lexer_(text), arena_(arena), out_(out) {}

  void run() {
    if (!build_tree()) return;
    build_formula();
  }

 private:
  void fail(std::string message, int column) {
    ParseError e;
    e.message = std::move(message);
    e.column = column;
    for (int i = 1; i < column; ++i) {
      const std::size_t at = static_cast<std::size_t>(i - 1);
      e.caret += (at < out_.text.size() && out_.text[at] == '\t') ? '\t' : ' ';
    }
    e.caret += '^';
    out_.errors.push_back(std::move(e));
  }

  std::uint32_t add_node(Op op, int column, std::vector<std::uint32_t> children,
                         std::uint32_t prop = 0) {
    SyntaxNode n;
    n.op = op;
    n.column = column;
    n.prop = prop;
    n.children = std::move(children);
    out_.syntax.push_back(std::move(n));
    return static_cast<std::uint32_t>(out_.syntax.size() - 1);
  }

  // Pops the operator on top of the stack and applies it; a chain of the same n-ary operator
  // becomes one node.
  void reduce() {
    const StackOp top = ops_.back();
    ops_.pop_back();
    if (top.kind == Tok::kUnary) {
      const std::uint32_t arg = operands_.back();
      operands_.back() = add_node(top.op, top.column, {arg});
      return;
    }
    std::size_t count = 2;
    int column = top.column;
    if (is_nary(top.op)) {
      while (!ops_.empty() && ops_.back().kind == Tok::kBinary && ops_.back().op == top.op) {
        column = ops_.back().column;
        ops_.pop_back();
        ++count;
      }
    }
    std::vector<std::uint32_t> args(operands_.end() - static_cast<std::ptrdiff_t>(count),
                                    operands_.end());
    operands_.resize(operands_.size() - count);
    operands_.push_back(add_node(top.op, column, std::move(args)));
  }

  bool build_tree() {
    bool expect_operand = true;
    std::unordered_map<std::string_view, std::uint32_t> prop_index;
    std::string error;
    for (;;) {
      const std::optional<Token> tok = lexer_.next(error);
      if (!tok) {
        fail(error, lexer_.error_column());
        return false;
      }
      const Token& t = *tok;
      if (expect_operand) {
        switch (t.kind) {
          case Tok::kUnary:
            ops_.push_back({Tok::kUnary, t.op, t.column, kUnaryPrecedence});
            continue;
          case Tok::kLParen:
            ops_.push_back({Tok::kLParen, Op::kTrue, t.column, 0});
            continue;
          case Tok::kTrue:
          case Tok::kFalse:
            operands_.push_back(
                add_node(t.kind == Tok::kTrue ? Op::kTrue : Op::kFalse, t.column, {}));
            expect_operand = false;
            continue;
          case Tok::kAp: {
            auto [it, fresh] =
                prop_index.emplace(t.name, static_cast<std::uint32_t>(out_.props.size()));
            if (fresh) {
              if (out_.props.size() >= static_cast<std::size_t>(kMaxPropositions)) {
                fail("too many atomic propositions: at most " + std::to_string(kMaxPropositions) +
                         " distinct propositions are supported, and '" + std::string(t.name) +
                         "' is the " + std::to_string(kMaxPropositions + 1) + "th",
                     t.column);
                return false;
              }
              out_.props.emplace_back(t.name);
            }
            operands_.push_back(add_node(Op::kAp, t.column, {}, it->second));
            expect_operand = false;
            continue;
          }
          default:
            fail(
                "expected a formula (a proposition, a constant, '(' or a unary operator) but "
                "found " +
                    describe(t),
                t.column);
            return false;
        }
      }
      switch (t.kind) {
        case Tok::kBinary: {
          const int prec = precedence(t.op);
          const bool right = right_associative(t.op);
          while (!ops_.empty() && ops_.back().kind != Tok::kLParen &&
                 (ops_.back().prec > prec || (ops_.back().prec == prec && !right)))
            reduce();
          ops_.push_back({Tok::kBinary, t.op, t.column, prec});
          expect_operand = true;
          continue;
        }
        case Tok::kRParen: {
          while (!ops_.empty() && ops_.back().kind != Tok::kLParen) reduce();
          if (ops_.empty()) {
            fail("unmatched ')'", t.column);
            return false;
          }
          ops_.pop_back();
          continue;
        }
        case Tok::kEnd: {
          while (!ops_.empty() && ops_.back().kind != Tok::kLParen) reduce();
          if (!ops_.empty()) {
            fail("missing ')' to close the '(' at column " + std::to_string(ops_.back().column),
                 t.column);
            return false;
          }
          return true;
        }
        default:
          fail("expected a binary operator or ')' but found " + describe(t), t.column);
          return false;
      }
    }
  }

  void build_formula() {
    const auto& nodes = out_.syntax;
    const std::size_t n = nodes.size();
    // An And/Or node directly under the same operator (written with parentheses) is folded into
    // its parent, so that a long chain is built once instead of once per level.
    std::vector<bool> folded(n, false);
    for (std::size_t i = 0; i < n; ++i)
      if (is_nary(nodes[i].op))
        for (std::uint32_t c : nodes[i].children)
          if (nodes[c].op == nodes[i].op) folded[c] = true;

    std::vector<Formula> built(n);
    std::vector<Formula> args;
    std::vector<std::uint32_t> stack;
    for (std::size_t i = 0; i < n; ++i) {
      const SyntaxNode& s = nodes[i];
      if (folded[i]) continue;
      Formula f;
      switch (s.op) {
        case Op::kTrue:
          f = arena_.tt();
          break;
        case Op::kFalse:
          f = arena_.ff();
          break;
        case Op::kAp:
          f = arena_.ap(out_.props[s.prop]);
          break;
        case Op::kAnd:
        case Op::kOr: {
          args.clear();
          stack.assign(s.children.rbegin(), s.children.rend());
          while (!stack.empty()) {
            const std::uint32_t c = stack.back();
            stack.pop_back();
            if (folded[c]) {
              stack.insert(stack.end(), nodes[c].children.rbegin(), nodes[c].children.rend());
            } else {
              args.push_back(built[c]);
            }
          }
          f = s.op == Op::kAnd ? arena_.make_and(args) : arena_.make_or(args);
          break;
        }
        default:
          if (s.children.size() == 1) {
            f = arena_.make_unary(s.op, built[s.children[0]]);
          } else {
            f = arena_.make_binary(s.op, built[s.children[0]], built[s.children[1]]);
          }
          break;
      }
      if (f.depth() > kMaxDepth) {
        fail("formula nested too deeply: more than " + std::to_string(kMaxDepth) +
                 " nested operators",
             s.column);
        return;
      }
      built[i] = f;
    }
    out_.formula = built[n - 1];
  }

  Lexer lexer_;
  Arena& arena_;
  ParseResult& out_;
  std::vector<StackOp> ops_;
  std::vector<std::uint32_t> operands_;
};

}  // namespace

ParseResult parse(std::string_view text, Arena& arena) {
  ParseResult out;
  out.text = std::string(text);
  Parser(out.text, arena, out).run();
  if (!out.ok()) out.formula = Formula();
  return out;
}

std::string format_error(const ParseError& error, std::string_view text, int indent) {
  constexpr std::size_t kWindow = 70;
  const std::size_t col = static_cast<std::size_t>(std::max(error.column, 1)) - 1;
  // Show the line that holds the column, cut to a window around it.
  std::size_t line_start = text.rfind('\n', col == 0 ? 0 : col - 1);
  line_start = (line_start == std::string_view::npos || col == 0) ? 0 : line_start + 1;
  if (col < line_start) line_start = 0;
  std::size_t line_end = text.find('\n', col);
  if (line_end == std::string_view::npos) line_end = text.size();
  std::size_t from = line_start;
  std::size_t to = line_end;
  std::string prefix;
  std::string suffix;
  if (col > line_start + kWindow) {
    from = col - kWindow / 2;
    prefix = "...";
  }
  if (to > std::max(col, from) + kWindow) {
    to = std::max(col, from) + kWindow;
    suffix = "...";
  }
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string out = "column " + std::to_string(error.column) + ": " + error.message + "\n";
  out += pad + prefix + std::string(text.substr(from, to - from)) + suffix + "\n";
  out += pad + std::string(prefix.size(), ' ');
  for (std::size_t i = from; i < col && i < text.size(); ++i) out += text[i] == '\t' ? '\t' : ' ';
  out += '^';
  return out;
}

}  // namespace couplet::ltl
