#include "host/logic/bdd.h"

#include <stdexcept>

namespace couplet::logic {

BddManager::BddManager(int num_vars) : num_vars_(num_vars), cache_(kCacheSize) {
  if (num_vars < 0 || num_vars > kMaxPropositions)
    throw std::invalid_argument("a BDD manager takes 0 to 64 variables");
  nodes_.push_back({num_vars, kBddFalse, kBddFalse});  // terminals sit below every variable
  nodes_.push_back({num_vars, kBddTrue, kBddTrue});
}

Bdd BddManager::make(int v, Bdd lo, Bdd hi) {
  if (lo == hi) return lo;
  if (lo >= (1u << 28) || hi >= (1u << 28)) throw std::length_error("BDD too large");
  const std::uint64_t key = (static_cast<std::uint64_t>(v) << 56) |
                            (static_cast<std::uint64_t>(lo) << 28) | static_cast<std::uint64_t>(hi);
  if (auto it = unique_.find(key); it != unique_.end()) return it->second;
  const Bdd id = static_cast<Bdd>(nodes_.size());
  nodes_.push_back({v, lo, hi});
  unique_.emplace(key, id);
  return id;
}

bool BddManager::cache_get(OpCode op, Bdd a, Bdd b, Bdd& r) const {
  const std::size_t h = (static_cast<std::size_t>(a) * 12582917u ^
                         static_cast<std::size_t>(b) * 4256249u ^ static_cast<std::size_t>(op)) &
                        (kCacheSize - 1);
  const CacheEntry& e = cache_[h];
  if (e.op == static_cast<std::uint32_t>(op) && e.a == a && e.b == b) {
    r = e.r;
    return true;
  }
  return false;
}

void BddManager::cache_put(OpCode op, Bdd a, Bdd b, Bdd r) {
  const std::size_t h = (static_cast<std::size_t>(a) * 12582917u ^
                         static_cast<std::size_t>(b) * 4256249u ^ static_cast<std::size_t>(op)) &
                        (kCacheSize - 1);
  cache_[h] = {static_cast<std::uint32_t>(op), a, b, r};
}

Bdd BddManager::bdd_and(Bdd a, Bdd b) {
  if (a == kBddFalse || b == kBddFalse) return kBddFalse;
  if (a == kBddTrue) return b;
  if (b == kBddTrue || a == b) return a;
  if (a > b) std::swap(a, b);
  Bdd r;
  if (cache_get(OpCode::kAnd, a, b, r)) return r;
  const int v = std::min(top(a), top(b));
  const Node na = nodes_[a], nb = nodes_[b];
  const Bdd lo = bdd_and(na.var == v ? na.lo : a, nb.var == v ? nb.lo : b);
  const Bdd hi = bdd_and(na.var == v ? na.hi : a, nb.var == v ? nb.hi : b);
  r = make(v, lo, hi);
  cache_put(OpCode::kAnd, a, b, r);
  return r;
}

Bdd BddManager::bdd_or(Bdd a, Bdd b) {
  if (a == kBddTrue || b == kBddTrue) return kBddTrue;
  if (a == kBddFalse) return b;
  if (b == kBddFalse || a == b) return a;
  if (a > b) std::swap(a, b);
  Bdd r;
  if (cache_get(OpCode::kOr, a, b, r)) return r;
  const int v = std::min(top(a), top(b));
  const Node na = nodes_[a], nb = nodes_[b];
  const Bdd lo = bdd_or(na.var == v ? na.lo : a, nb.var == v ? nb.lo : b);
  const Bdd hi = bdd_or(na.var == v ? na.hi : a, nb.var == v ? nb.hi : b);
  r = make(v, lo, hi);
  cache_put(OpCode::kOr, a, b, r);
  return r;
}

Bdd BddManager::bdd_not(Bdd a) {
  if (a == kBddFalse) return kBddTrue;
  if (a == kBddTrue) return kBddFalse;
  Bdd r;
  if (cache_get(OpCode::kNot, a, 0, r)) return r;
  const Node n = nodes_[a];
  r = make(n.var, bdd_not(n.lo), bdd_not(n.hi));
  cache_put(OpCode::kNot, a, 0, r);
  return r;
}

bool BddManager::implies(Bdd a, Bdd b) {
  if (a == kBddFalse || b == kBddTrue || a == b) return true;
  if (a == kBddTrue || b == kBddFalse) return false;
  Bdd r;
  if (cache_get(OpCode::kImplies, a, b, r)) return r != 0;
  const int v = std::min(top(a), top(b));
  const Node na = nodes_[a], nb = nodes_[b];
  const bool ok = implies(na.var == v ? na.lo : a, nb.var == v ? nb.lo : b) &&
                  implies(na.var == v ? na.hi : a, nb.var == v ? nb.hi : b);
  cache_put(OpCode::kImplies, a, b, ok ? 1 : 0);
  return ok;
}

Bdd BddManager::cube(const Cube& c) {
  if (c.is_false()) return kBddFalse;
  Bdd r = kBddTrue;
  for (int v = num_vars_ - 1; v >= 0; --v) {  // bottom-up keeps every step one node
    const PropSet bit = PropSet{1} << v;
    if (c.pos & bit) r = make(v, kBddFalse, r);
    if (c.neg & bit) r = make(v, r, kBddFalse);
  }
  return r;
}

Bdd BddManager::guard(std::span<const Cube> cubes) {
  Bdd r = kBddFalse;
  for (const Cube& c : cubes) r = bdd_or(r, cube(c));
  return r;
}

// Minato-Morreale: an irredundant cover of some function between lower and upper. Cubes with
// the top variable negated are only made for minterms that need it (lower & !upper|v=1), so a
// variable in which upper is monotone is never negated.
Bdd BddManager::isop(Bdd lower, Bdd upper, std::vector<Cube>& out) {
  if (lower == kBddFalse) return kBddFalse;
  if (upper == kBddTrue) {
    out.push_back({});
    return kBddTrue;
  }
  const int v = std::min(top(lower), top(upper));
  const Node nl = nodes_[lower], nu = nodes_[upper];
  const Bdd l0 = nl.var == v ? nl.lo : lower, l1 = nl.var == v ? nl.hi : lower;
  const Bdd u0 = nu.var == v ? nu.lo : upper, u1 = nu.var == v ? nu.hi : upper;
  const PropSet bit = PropSet{1} << v;

  const std::size_t start0 = out.size();
  const Bdd r0 = isop(bdd_and_not(l0, u1), u0, out);
  for (std::size_t i = start0; i < out.size(); ++i) out[i].neg |= bit;
  const std::size_t start1 = out.size();
  const Bdd r1 = isop(bdd_and_not(l1, u0), u1, out);
  for (std::size_t i = start1; i < out.size(); ++i) out[i].pos |= bit;
  const Bdd rest_lower = bdd_or(bdd_and_not(l0, r0), bdd_and_not(l1, r1));
  const Bdd rs = isop(rest_lower, bdd_and(u0, u1), out);
  return bdd_or(bdd_or(make(v, r0, kBddFalse), make(v, kBddFalse, r1)), rs);
}

std::vector<Cube> BddManager::cover(Bdd f) {
  std::vector<Cube> out;
  isop(f, f, out);
  return out;
}

Bdd BddManager::monotone_closure(Bdd f, PropSet vars) {
  std::unordered_map<Bdd, Bdd> memo;
  auto rec = [&](auto&& self, Bdd g) -> Bdd {
    if (g <= kBddTrue) return g;
    if (auto it = memo.find(g); it != memo.end()) return it->second;
    const Node n = nodes_[g];
    const Bdd lo = self(self, n.lo);
    const Bdd hi = self(self, n.hi);
    const bool mono = (vars >> n.var) & 1u;
    const Bdd r = make(n.var, lo, mono ? bdd_or(lo, hi) : hi);
    memo.emplace(g, r);
    return r;
  };
  return rec(rec, f);
}

bool BddManager::eval(Bdd f, PropSet letter) const {
  while (f > kBddTrue) {
    const Node& n = nodes_[f];
    f = ((letter >> n.var) & 1u) ? n.hi : n.lo;
  }
  return f == kBddTrue;
}

}  // namespace couplet::logic
