#include "host/ltl/formula.h"

#include <algorithm>
#include <unordered_set>

namespace couplet::ltl {

namespace {

bool all_children(const std::vector<const Node*>& kids, bool Node::*flag) {
  for (const Node* k : kids)
    if (!(k->*flag)) return false;
  return true;
}

// Pure eventualities and purely universal formulas (Etessami-Holzmann; Spot's is_eventual and
// is_universal). Only syntactic sufficient conditions: a false answer means "unknown".
void classify(Node& n) {
  const auto& k = n.children;
  switch (n.op) {
    case Op::kTrue:
    case Op::kFalse:
      n.eventual = n.universal = true;
      break;
    case Op::kAp:
      break;
    case Op::kNot:
      n.eventual = k[0]->universal;
      n.universal = k[0]->eventual;
      break;
    case Op::kNext:
      n.eventual = k[0]->eventual;
      n.universal = k[0]->universal;
      break;
    case Op::kFinally:
      n.eventual = true;
      n.universal = k[0]->universal;
      break;
    case Op::kGlobally:
      n.eventual = k[0]->eventual;
      n.universal = true;
      break;
    case Op::kAnd:
    case Op::kOr:
      n.eventual = all_children(k, &Node::eventual);
      n.universal = all_children(k, &Node::universal);
      break;
    case Op::kImplies:
    case Op::kEquiv:
    case Op::kXor:
      break;
    case Op::kUntil:  // a U b implies F b; if b is eventual the prefix before it is irrelevant
      n.eventual = k[0]->op == Op::kTrue || k[1]->eventual;
      n.universal = k[0]->universal && k[1]->universal;
      break;
    case Op::kRelease:
      n.eventual = k[0]->eventual && k[1]->eventual;
      n.universal = k[0]->op == Op::kFalse || k[1]->universal;
      break;
    case Op::kWeakUntil:
      n.eventual = k[0]->eventual && k[1]->eventual;
      n.universal = k[0]->universal && k[1]->universal;
      break;
    case Op::kStrongRelease:
      n.eventual = k[0]->eventual && k[1]->eventual;
      n.universal = k[0]->universal && k[1]->universal;
      break;
  }
}

}  // namespace

std::size_t Arena::KeyHash::operator()(const Key& k) const {
  std::size_t h = std::hash<std::string_view>()(k.name) ^ (static_cast<std::size_t>(k.op) << 1);
  for (std::uint32_t c : k.children) h = h * 1000003u ^ c;
  return h;
}

Arena::Arena() {
  true_ = intern(Op::kTrue, {}, {});
  false_ = intern(Op::kFalse, {}, {});
}

Formula Arena::intern(Op op, std::string_view name, std::vector<const Node*> children) {
  Key key{op, name, {}};
  key.children.reserve(children.size());
  for (const Node* c : children) key.children.push_back(c->id);
  if (auto it = unique_.find(key); it != unique_.end()) return Formula(it->second);

  Node& n = nodes_.emplace_back();
  n.op = op;
  n.id = static_cast<std::uint32_t>(nodes_.size() - 1);
  n.name = std::string(name);
  n.children = std::move(children);
  n.arena = this;
  for (const Node* c : n.children) n.depth = std::max(n.depth, c->depth + 1);
  classify(n);
  key.name = n.name;  // the stored key must view the node's own copy
  unique_.emplace(std::move(key), &n);
  return Formula(&n);
}

Formula Arena::ap(std::string_view name) {
  return intern(Op::kAp, name, {});
}

Formula Arena::make_not(Formula f) {
  if (f.is_true()) return false_;
  if (f.is_false()) return true_;
  if (f.is(Op::kNot)) return f[0];
  return intern(Op::kNot, {}, {f.node()});
}

Formula Arena::make_nary(Op op, std::vector<Formula> children) {
  const bool is_and = op == Op::kAnd;
  const Formula unit = is_and ? true_ : false_;
  const Formula absorbing = is_and ? false_ : true_;
  std::vector<const Node*> flat;
  flat.reserve(children.size());
  for (Formula c : children) {
    if (c == absorbing) return absorbing;
    if (c == unit) continue;
    if (c.op() == op) {
      for (const Node* g : c.node()->children) flat.push_back(g);
    } else {
      flat.push_back(c.node());
    }
  }
  std::sort(flat.begin(), flat.end(), [](const Node* a, const Node* b) { return a->id < b->id; });
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  if (flat.empty()) return unit;
  if (flat.size() == 1) return Formula(flat[0]);
  return intern(op, {}, std::move(flat));
}

Formula Arena::make_and(std::vector<Formula> children) {
  return make_nary(Op::kAnd, std::move(children));
}

Formula Arena::make_or(std::vector<Formula> children) {
  return make_nary(Op::kOr, std::move(children));
}

Formula Arena::make_unary(Op op, Formula f) {
  if (op == Op::kNot) return make_not(f);
  return intern(op, {}, {f.node()});
}

Formula Arena::make_binary(Op op, Formula a, Formula b) {
  return intern(op, {}, {a.node(), b.node()});
}

Formula Arena::make(Op op, const std::vector<Formula>& children) {
  switch (op) {
    case Op::kTrue:
      return true_;
    case Op::kFalse:
      return false_;
    case Op::kAnd:
      return make_and(children);
    case Op::kOr:
      return make_or(children);
    case Op::kAp:
      return Formula();  // a proposition has a name, not children
    default:
      break;
  }
  if (is_unary(op)) return make_unary(op, children.at(0));
  return make_binary(op, children.at(0), children.at(1));
}

std::vector<Formula> subformulas(Formula f) {
  std::vector<Formula> out;
  std::unordered_set<const Node*> seen;
  std::vector<const Node*> stack{f.node()};
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second) continue;
    out.emplace_back(n);
    for (const Node* c : n->children) stack.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace couplet::ltl
