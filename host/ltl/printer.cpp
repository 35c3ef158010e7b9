#include "host/ltl/printer.h"

namespace couplet::ltl {

namespace {

bool is_operator_node(Formula f) {
  return is_nary(f.op()) || is_binary(f.op());
}

class Printer {
 public:
  explicit Printer(Syntax syntax) : spin_(syntax == Syntax::kSpin) {}

  void print(Formula f) {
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
        child(f[0]);
        return;
      case Op::kNext:
        out_ += spin_ ? "X " : "X";
        child(f[0]);
        return;
      case Op::kFinally:
        out_ += spin_ ? "<>" : "F";
        child(f[0]);
        return;
      case Op::kGlobally:
        out_ += spin_ ? "[]" : "G";
        child(f[0]);
        return;
      case Op::kAnd:
      case Op::kOr: {
        const char* sep = f.is(Op::kAnd) ? (spin_ ? " && " : " & ") : (spin_ ? " || " : " | ");
        for (std::size_t i = 0; i < f.arity(); ++i) {
          if (i > 0) out_ += sep;
          child(f[i]);
        }
        return;
      }
      case Op::kXor:
        if (spin_) {  // Spin has no xor
          out_ += "!(";
          binary(f, " <-> ");
          out_ += ')';
          return;
        }
        binary(f, " ^ ");
        return;
      case Op::kStrongRelease:
        if (spin_) {  // Spin has no M: a M b = b U (a && b)
          child(f[1]);
          out_ += " U (";
          child(f[0]);
          out_ += " && ";
          child(f[1]);
          out_ += ')';
          return;
        }
        binary(f, " M ");
        return;
      case Op::kImplies:
        binary(f, " -> ");
        return;
      case Op::kEquiv:
        binary(f, " <-> ");
        return;
      case Op::kUntil:
        binary(f, " U ");
        return;
      case Op::kRelease:
        binary(f, spin_ ? " V " : " R ");
        return;
      case Op::kWeakUntil:
        binary(f, " W ");
        return;
    }
  }

  std::string take() { return std::move(out_); }

 private:
  void binary(Formula f, const char* op) {
    child(f[0]);
    out_ += op;
    child(f[1]);
  }
  // Every binary or n-ary operand is parenthesised: unambiguous under any precedence table.
  void child(Formula f) {
    if (is_operator_node(f)) {
      out_ += '(';
      print(f);
      out_ += ')';
    } else {
      print(f);
    }
  }

  bool spin_;
  std::string out_;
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
  Printer p(syntax);
  p.print(f);
  return p.take();
}

}  // namespace couplet::ltl
