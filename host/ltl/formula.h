// LTL formulas as immutable, hash-consed nodes owned by an Arena: equal subformulas are one node,
// so equality is pointer equality and every algorithm can memoise on a node's id.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace couplet::ltl {

enum class Op : std::uint8_t {
  kTrue,
  kFalse,
  kAp,        // atomic proposition
  kNot,       // unary
  kNext,      // X
  kFinally,   // F
  kGlobally,  // G
  kAnd,       // n-ary, children sorted by id, no duplicates, no nested And
  kOr,        // n-ary, likewise
  kImplies,   // binary from here on: children[0] op children[1]
  kEquiv,
  kXor,
  kUntil,          // U
  kRelease,        // R (V)
  kWeakUntil,      // W
  kStrongRelease,  // M
};

[[nodiscard]] constexpr bool is_binary(Op op) {
  return op >= Op::kImplies;
}
[[nodiscard]] constexpr bool is_unary(Op op) {
  return op >= Op::kNot && op <= Op::kGlobally;
}
[[nodiscard]] constexpr bool is_nary(Op op) {
  return op == Op::kAnd || op == Op::kOr;
}

class Arena;

struct Node {
  Op op = Op::kTrue;
  std::uint32_t id = 0;     // creation order: a child's id is always smaller than its parent's
  std::uint32_t depth = 0;  // operator nesting; 0 for constants and propositions
  bool eventual = false;    // pure eventuality: equivalent to F of itself (Etessami-Holzmann)
  bool universal = false;   // purely universal: equivalent to G of itself
  std::string name;         // kAp only
  std::vector<const Node*> children;
  Arena* arena = nullptr;
};

// A cheap handle on a node; null by default. Valid while its Arena lives.
class Formula {
 public:
  Formula() = default;
  explicit Formula(const Node* node) : node_(node) {}

  [[nodiscard]] bool is_null() const { return node_ == nullptr; }
  explicit operator bool() const { return node_ != nullptr; }
  [[nodiscard]] Op op() const { return node_->op; }
  [[nodiscard]] std::uint32_t id() const { return node_->id; }
  [[nodiscard]] std::uint32_t depth() const { return node_->depth; }
  [[nodiscard]] const std::string& name() const { return node_->name; }
  [[nodiscard]] std::size_t arity() const { return node_->children.size(); }
  [[nodiscard]] Formula operator[](std::size_t i) const { return Formula(node_->children[i]); }
  [[nodiscard]] Formula left() const { return Formula(node_->children[0]); }
  [[nodiscard]] Formula right() const { return Formula(node_->children[1]); }
  [[nodiscard]] Arena& arena() const { return *node_->arena; }
  [[nodiscard]] const Node* node() const { return node_; }

  [[nodiscard]] bool is(Op o) const { return node_->op == o; }
  [[nodiscard]] bool is_true() const { return node_->op == Op::kTrue; }
  [[nodiscard]] bool is_false() const { return node_->op == Op::kFalse; }
  [[nodiscard]] bool is_constant() const { return is_true() || is_false(); }
  // A proposition or a negated proposition.
  [[nodiscard]] bool is_literal() const {
    return node_->op == Op::kAp || (node_->op == Op::kNot && node_->children[0]->op == Op::kAp);
  }
  [[nodiscard]] bool is_eventual() const { return node_->eventual; }
  [[nodiscard]] bool is_universal() const { return node_->universal; }
  // Both: the truth value does not depend on any finite prefix (e.g. G F a).
  [[nodiscard]] bool is_suffix_independent() const { return node_->eventual && node_->universal; }

  bool operator==(const Formula& o) const { return node_ == o.node_; }
  bool operator!=(const Formula& o) const { return node_ != o.node_; }
  // Orders by id, i.e. by creation; gives And/Or their canonical child order.
  bool operator<(const Formula& o) const { return node_->id < o.node_->id; }

 private:
  const Node* node_ = nullptr;
};

struct FormulaHash {
  std::size_t operator()(const Formula& f) const { return std::hash<const void*>()(f.node()); }
};

// Owns every node. The constructors apply only the identities that make the representation
// canonical (flattening, sorting and deduplicating And/Or, absorbing constants in And/Or, double
// negation); every other rewrite belongs to the simplifier.
class Arena {
 public:
  Arena();
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  [[nodiscard]] Formula tt() const { return true_; }
  [[nodiscard]] Formula ff() const { return false_; }
  [[nodiscard]] Formula constant(bool value) const { return value ? true_ : false_; }
  Formula ap(std::string_view name);

  Formula make_not(Formula f);
  Formula make_and(std::vector<Formula> children);
  Formula make_or(std::vector<Formula> children);
  Formula make_and(Formula a, Formula b) { return make_and(std::vector<Formula>{a, b}); }
  Formula make_or(Formula a, Formula b) { return make_or(std::vector<Formula>{a, b}); }
  // X, F, G or Not.
  Formula make_unary(Op op, Formula f);
  // ->, <->, xor, U, R, W, M.
  Formula make_binary(Op op, Formula a, Formula b);
  // Any operator from its children (n-ary for And/Or, as many as the operator takes otherwise).
  Formula make(Op op, const std::vector<Formula>& children);

  Formula next(Formula f) { return make_unary(Op::kNext, f); }
  Formula finally(Formula f) { return make_unary(Op::kFinally, f); }
  Formula globally(Formula f) { return make_unary(Op::kGlobally, f); }
  Formula until(Formula a, Formula b) { return make_binary(Op::kUntil, a, b); }
  Formula release(Formula a, Formula b) { return make_binary(Op::kRelease, a, b); }

  [[nodiscard]] std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Key {
    Op op;
    std::string_view name;
    std::vector<std::uint32_t> children;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };

  Formula intern(Op op, std::string_view name, std::vector<const Node*> children);
  Formula make_nary(Op op, std::vector<Formula> children);

  std::deque<Node> nodes_;
  std::unordered_map<Key, const Node*, KeyHash> unique_;
  Formula true_;
  Formula false_;
};

// Every distinct subformula of f (f included), children before parents.
[[nodiscard]] std::vector<Formula> subformulas(Formula f);

}  // namespace couplet::ltl
