// The BDD package against truth tables over a few variables.
#include <doctest/doctest.h>

#include "host/logic/bdd.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using namespace couplet::logic;

namespace {
constexpr int kVars = 5;
constexpr PropSet kLetters = PropSet{1} << kVars;

// A random function as a BDD together with its truth table.
Bdd random_function(BddManager& m, testing::Rng& rng, std::vector<bool>& table) {
  Bdd f = kBddFalse;
  table.assign(kLetters, false);
  const int cubes = 1 + static_cast<int>(rng.below(4));
  for (int c = 0; c < cubes; ++c) {
    Cube cube;
    for (int v = 0; v < kVars; ++v) {
      const std::uint32_t r = rng.below(3);
      if (r == 1) cube.pos |= PropSet{1} << v;
      if (r == 2) cube.neg |= PropSet{1} << v;
    }
    f = m.bdd_or(f, m.cube(cube));
    for (PropSet l = 0; l < kLetters; ++l)
      if (cube.holds(l)) table[l] = true;
  }
  return f;
}
}  // namespace

TEST_CASE("Boolean operations agree with truth tables") {
  BddManager m(kVars);
  testing::Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    std::vector<bool> tf, tg;
    const Bdd f = random_function(m, rng, tf), g = random_function(m, rng, tg);
    const Bdd conj = m.bdd_and(f, g), disj = m.bdd_or(f, g), neg = m.bdd_not(f);
    bool implies = true;
    for (PropSet l = 0; l < kLetters; ++l) {
      REQUIRE(m.eval(f, l) == tf[l]);
      REQUIRE(m.eval(conj, l) == (tf[l] && tg[l]));
      REQUIRE(m.eval(disj, l) == (tf[l] || tg[l]));
      REQUIRE(m.eval(neg, l) == !tf[l]);
      if (tf[l] && !tg[l]) implies = false;
    }
    CHECK(m.implies(f, g) == implies);
    CHECK(m.bdd_or(m.bdd_and(f, g), m.bdd_and_not(f, g)) == f);  // canonical
  }
}

TEST_CASE(
    "covers are exact, irredundant, and never negate a variable the function is monotone in") {
  BddManager m(kVars);
  testing::Rng rng(2);
  for (int i = 0; i < 300; ++i) {
    std::vector<bool> t;
    const Bdd f = random_function(m, rng, t);
    const std::vector<Cube> cover = m.cover(f);
    CHECK(m.guard(cover) == f);
    for (std::size_t c = 0; c < cover.size(); ++c) {  // no cube is implied by the others
      std::vector<Cube> rest = cover;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(c));
      CHECK(m.guard(rest) != f);
    }
    const Bdd up = m.monotone_closure(f, 0b00101);
    CHECK(m.implies(f, up));
    for (const Cube& c : m.cover(up)) CHECK((c.neg & 0b00101) == 0);
  }
}

TEST_CASE("the monotone closure is the least monotone function above") {
  BddManager m(3);
  const Bdd a = m.var(0), b = m.var(1);
  // !a & b closed in a is b; closing a & !b in b gives a; a function already monotone stays.
  CHECK(m.monotone_closure(m.bdd_and(m.nvar(0), b), 0b001) == b);
  CHECK(m.monotone_closure(m.bdd_and(a, m.nvar(1)), 0b010) == a);
  CHECK(m.monotone_closure(m.bdd_or(a, b), 0b011) == m.bdd_or(a, b));
  CHECK(m.monotone_closure(m.nvar(2), 0b100) == kBddTrue);
}

TEST_CASE("a picked letter satisfies the function") {
  BddManager m(kVars);
  testing::Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    std::vector<bool> t;
    const Bdd f = random_function(m, rng, t);
    if (f == kBddFalse) continue;
    CHECK(m.eval(f, m.pick_letter(f)));
  }
  CHECK(m.pick_letter(m.nvar(0)) == 0);
  CHECK(m.pick_letter(m.var(3)) == 8);
}

TEST_CASE("a manager has at most 64 variables") {
  CHECK_NOTHROW(BddManager(64));
  CHECK_THROWS(BddManager(65));
}
