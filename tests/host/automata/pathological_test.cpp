// Inputs meant to break things: deep nesting, many propositions, a megabyte of formula. Each
// translates or fails with a clear UserError; nothing crashes or runs away.
#include <doctest/doctest.h>
#include <pthread.h>

#include <stdexcept>

#include "host/automata/translate.h"
#include "host/util/deep_stack.h"
#include "host/util/error.h"
#include "tests/support/random_ltl.h"

using namespace couplet;
using couplet::testing::cat;

namespace {
std::string translate_error_of(const std::string& formula) {
  try {
    (void)automata::translate(formula);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string joined(int n, const char* before, const char* after, const char* sep) {
  std::string s;
  for (int i = 0; i < n; ++i) s += cat(i ? sep : "", before, std::to_string(i), after);
  return s;
}
}  // namespace

TEST_CASE("a formula nested 10,000 deep") {
  std::string xs;
  for (int i = 0; i < 10000; ++i) xs += "X(";
  xs += 'a';
  xs.append(10000, ')');
  const std::string e = translate_error_of(xs);
  CHECK(e.find("nested too deeply") != std::string::npos);
  CHECK(e.find("column") != std::string::npos);

  std::string parens(10000, '(');
  parens += "a U b";
  parens.append(10000, ')');
  CHECK(automata::translate(parens).state_count() == 2);

  std::string nots(10001, '!');
  nots += "G a";
  CHECK(automata::translate(nots).state_count() == 2);  // F !a
}

TEST_CASE("a formula built too deep in code is refused, not recursed into") {
  ltl::Arena a;
  ltl::Formula f = a.ap("a");
  for (int i = 0; i < 20000; ++i) f = a.finally(a.next(f));
  const std::vector<std::string> props{"a"};
  CHECK_THROWS_AS((void)automata::translate(f, props), UserError);
}

TEST_CASE(
    "the translator brings its own stack: a formula at the nesting bound translates on a "
    "thread with a 128 KiB stack") {
  std::string f;
  for (std::uint32_t i = 0; i + 2 < ltl::kMaxDepth; ++i) f += i % 2 ? "X " : "F ";
  f += "(a & X b)";
  struct Job {
    const std::string* formula = nullptr;
    std::size_t states = 0;
    std::string error{};
  } job;
  job.formula = &f;
  pthread_attr_t attr;
  REQUIRE(pthread_attr_init(&attr) == 0);
  REQUIRE(pthread_attr_setstacksize(&attr, std::size_t{128} << 10) == 0);
  pthread_t thread;
  REQUIRE(pthread_create(
              &thread, &attr,
              [](void* p) -> void* {
                Job& j = *static_cast<Job*>(p);
                try {
                  j.states = automata::translate(*j.formula).state_count();
                } catch (const std::exception& e) {
                  j.error = e.what();
                }
                return nullptr;
              },
              &job) == 0);
  pthread_attr_destroy(&attr);
  REQUIRE(pthread_join(thread, nullptr) == 0);
  INFO(job.error);
  CHECK(job.error.empty());
  CHECK(job.states >= 3);
}

TEST_CASE(
    "on_deep_stack returns the work's value, rethrows its exception, and gives it the stack") {
  CHECK(on_deep_stack([] { return std::string("done"); }) == "done");
  CHECK_THROWS_WITH_AS(on_deep_stack([]() -> int { throw UserError("bad input"); }), "bad input",
                       UserError);
  // 32 MiB of frames: four times the main thread's usual stack.
  struct Deep {
    static std::size_t down(std::size_t n) {
      volatile char frame[4096];
      frame[0] = static_cast<char>(n);
      return n == 0 ? 0 : 1 + down(n - 1) + static_cast<std::size_t>(frame[0] & 0);
    }
  };
  CHECK(on_deep_stack([] { return Deep::down(8192); }) == 8192);
  int ran = 0;
  on_deep_stack([&] { ++ran; });
  CHECK(ran == 1);
}

TEST_CASE("60 distinct propositions") {
  CHECK(automata::translate(joined(60, "p", "", " & ")).state_count() == 2);
  CHECK(automata::translate(cat("G(", joined(60, "p", "", " | "), ")")).state_count() == 1);
  CHECK(automata::translate(cat("(", joined(60, "p", "", " | "), ") U q")).state_count() == 2);
  // Needs 2^60 combinations: refused, quickly and clearly.
  const std::string e = translate_error_of(joined(60, "F p", "", " & "));
  CHECK(e.find("too large to translate") != std::string::npos);
}

TEST_CASE("more than 64 propositions is refused with the limit") {
  const std::string e = translate_error_of(joined(65, "p", "", " | "));
  CHECK(e.find("at most 64") != std::string::npos);
  CHECK(e.find("p64") != std::string::npos);
}

TEST_CASE("a 1 MB formula") {
  SUBCASE("repetitive: collapses and translates") {
    std::string f;
    while (f.size() < 1'000'000) f += "(p0 U (p1 | X p2)) & G F p3 & ";
    f += "true";
    const automata::Buchi b = automata::translate(f);
    CHECK(b.state_count() >= 2);
    CHECK(b.state_count() <= 6);
  }
  SUBCASE("many distinct obligations: refused as too large") {
    std::string f;
    for (int i = 0; f.size() < 1'000'000; ++i)
      f += cat("(p", std::to_string(i % 60), " U p", std::to_string((i * 7 + 1) % 60), ") & ");
    f += "true";
    const std::string e = translate_error_of(f);
    CHECK(e.find("too large to translate") != std::string::npos);
  }
  SUBCASE("long X chains within the depth limit translate") {
    std::string f;
    for (int i = 0; f.size() < 1'000'000; ++i) {
      std::string chain;
      for (int k = 0; k < 900; ++k) chain += "X ";
      f += cat(chain, "p", std::to_string(i % 3), " | ");
    }
    f += "false";
    const automata::Buchi b = automata::translate(f);
    CHECK(b.state_count() >= 2);
  }
}

TEST_CASE("random bytes never crash the translator") {
  testing::Rng rng(123);
  const char alphabet[] = "ab()!&|-<>[]XFGURWMV^~\"01 ";
  int ok = 0, refused = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string f;
    const std::uint32_t n = 1 + rng.below(24);
    for (std::uint32_t k = 0; k < n; ++k) f += alphabet[rng.below(sizeof alphabet - 1)];
    try {
      (void)automata::translate(f);
      ++ok;
    } catch (const UserError&) {
      ++refused;
    }
  }
  CHECK(ok + refused == 2000);
  CHECK(ok > 0);
  CHECK(refused > 0);
}
