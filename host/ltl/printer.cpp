#include "host/ltl/printer.h"

#include <vector>

#include "host/util/error.h"

namespace couplet::ltl {

namespace {

bool is_operator_node(Formula f) {
  return is_nary(f.op()) || is_binary(f.op());
}

// Prints with an explicit stack of pending pieces, so that depth is no concern.
class Printer {
 public:
  explicit Printer(Syntax syntax) : spin_(syntax == Syntax::kSpin) {}

  std::string run(Formula f) {
    todo_.push_back({f, nullptr, false});
    while (!todo_.empty()) {
      const Item it = todo_.back();
      todo_.pop_back();
      if (it.text) {
        out_ += it.text;
      } else if (it.as_operand && is_operator_node(it.f)) {
        // Every binary or n-ary operand is parenthesised: unambiguous under any precedence.
        push_text(")");
        push(it.f, false);
        push_text("(");
      } else {
        expand(it.f);
      }
      if (out_.size() > kMaxPrintedBytes)
        throw UserError(std::string("formula too large to print in ") +
                        (spin_ ? "Spin's syntax (its a M b repeats b)" : "text") + ": more than " +
                        std::to_string(kMaxPrintedBytes >> 20) + " MiB");
    }
    return std::move(out_);
  }

 private:
  struct Item {
    Formula f;
    const char* text;  // a literal piece, or null for a formula
    bool as_operand;
  };

  void push(Formula f, bool as_operand = true) { todo_.push_back({f, nullptr, as_operand}); }
  void push_text(const char* t) { todo_.push_back({Formula(), t, false}); }

  // Pieces are pushed in reverse order.
  void binary(Formula a, const char* op, Formula b) {
    push(b);
    push_text(op);
    push(a);
  }

  void expand(Formula f) {
    switch (f.op()) {
      case Op::kTrue:
        out_ += spin_ ? "true" : "1";
        return;
      case Op::kFalse:
        out_ += spin_ ? "false" : "0";
        return;
      case Op::kAp:
        out_ += quote_proposition(f.name());
        return;
      case Op::kNot:
        out_ += '!';
        push(f[0]);
        return;
      case Op::kNext:
        out_ += spin_ ? "X " : "X";
        push(f[0]);
        return;
      case Op::kFinally:
        out_ += spin_ ? "<>" : "F";
        push(f[0]);
        return;
      case Op::kGlobally:
        out_ += spin_ ? "[]" : "G";
        push(f[0]);
        return;
      case Op::kAnd:
      case Op::kOr: {
        const char* sep = f.is(Op::kAnd) ? (spin_ ? " && " : " & ") : (spin_ ? " || " : " | ");
        for (std::size_t i = f.arity(); i-- > 0;) {
          push(f[i]);
          if (i > 0) push_text(sep);
        }
        return;
      }
      case Op::kXor:
        if (spin_) {  // Spin has no xor
          out_ += "!(";
          push_text(")");
          binary(f[0], " <-> ", f[1]);
          return;
        }
        binary(f[0], " ^ ", f[1]);
        return;
      case Op::kStrongRelease:
        if (spin_) {  // Spin has no M: a M b = b U (a && b)
          push_text(")");
          binary(f[0], " && ", f[1]);
          push_text(" U (");
          push(f[1]);
          return;
        }
        binary(f[0], " M ", f[1]);
        return;
      case Op::kImplies:
        binary(f[0], " -> ", f[1]);
        return;
      case Op::kEquiv:
        binary(f[0], " <-> ", f[1]);
        return;
      case Op::kUntil:
        binary(f[0], " U ", f[1]);
        return;
      case Op::kRelease:
        binary(f[0], spin_ ? " V " : " R ", f[1]);
        return;
      case Op::kWeakUntil:
        binary(f[0], " W ", f[1]);
        return;
    }
  }

  bool spin_;
  std::string out_;
  std::vector<Item> todo_;
};

}  // namespace

std::string quote_proposition(const std::string& name) {
  bool bare = !name.empty() && name != "true" && name != "false" &&
              ((name[0] >= 'a' && name[0] <= 'z') || name[0] == '_');
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || c == '_' || (c >= '0' && c <= '9'))) bare = false;
  return bare ? name : "\"" + name + "\"";
}

std::string to_string(Formula f, Syntax syntax) {
  if (f.is_null()) return "(null)";
  return Printer(syntax).run(f);
}

}  // namespace couplet::ltl
