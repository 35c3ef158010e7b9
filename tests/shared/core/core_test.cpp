#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "shared/core/crc32.h"
#include "shared/core/fixed_vector.h"
#include "shared/logic/guard.h"

using namespace couplet;

TEST_CASE("FixedVector reports a full container instead of dropping the push") {
  FixedVector<int, 3> v;
  CHECK(v.push_back(1) == Status::kOk);
  CHECK(v.push_back(2) == Status::kOk);
  CHECK(v.push_back(3) == Status::kOk);
  CHECK(v.push_back(4) == Status::kCapacityExceeded);
  CHECK(v.size() == 3);
  CHECK(v[2] == 3);
  v.swap_remove(0);
  CHECK(v.size() == 2);
  CHECK(v[0] == 3);
}

#ifndef NDEBUG
namespace {
// Runs `f` in a child process; true when the child died of SIGABRT (a failed assert).
template <class F>
bool aborts(F f) {
  const pid_t pid = fork();
  if (pid == 0) {
    f();
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT;
}
}  // namespace

TEST_CASE("a debug build asserts FixedVector indices and back() on an empty vector") {
  FixedVector<int, 4> v;
  REQUIRE(v.push_back(7) == Status::kOk);
  CHECK_FALSE(aborts([&] { (void)v[0]; }));
  CHECK(aborts([&] { (void)v[1]; }));
  CHECK(aborts([&] { (void)std::as_const(v)[3]; }));
  v.pop_back();
  CHECK(aborts([&] { (void)v.back(); }));
}
#endif

TEST_CASE("crc32 matches the IEEE check value and continues across chunks") {
  const char* text = "123456789";
  std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text), 9);
  CHECK(crc32(bytes) == 0xCBF43926u);
  CHECK(crc32(bytes.subspan(4), crc32(bytes.first(4))) == 0xCBF43926u);
}

TEST_CASE("Result carries a value or a status") {
  Result<std::string> ok = std::string("x");
  Result<std::string> bad = Status::kNotFound;
  CHECK(ok.ok());
  CHECK(*ok == "x");
  CHECK_FALSE(bad.ok());
  CHECK(bad.status() == Status::kNotFound);
}

namespace {
Result<int> half(int n) {
  if (n % 2 != 0) return Status::kInvalidArgument;
  return n / 2;
}
Result<int> quarter(int n, int& steps) {
  COUPLET_TRY_ASSIGN(const int h, half(n));
  ++steps;
  int q = 0;
  COUPLET_TRY_ASSIGN(q, half(h));
  ++steps;
  return q;
}
Status check_quarter(int n) {
  COUPLET_TRY(n > 0 ? Status::kOk : Status::kOutOfRange);
  int steps = 0;
  COUPLET_TRY(quarter(n, steps));
  return Status::kOk;
}
}  // namespace

TEST_CASE("COUPLET_TRY_ASSIGN assigns the value or returns the first failing status") {
  int steps = 0;
  const Result<int> ok = quarter(12, steps);
  REQUIRE(ok.ok());
  CHECK(*ok == 3);
  CHECK(steps == 2);
  steps = 0;
  const Result<int> second = quarter(6, steps);  // 6 / 2 = 3 is odd: the second step fails
  CHECK(second.status() == Status::kInvalidArgument);
  CHECK(steps == 1);
  steps = 0;
  CHECK(quarter(5, steps).status() == Status::kInvalidArgument);
  CHECK(steps == 0);
}

TEST_CASE("COUPLET_TRY returns a failing Status or a failing Result's status") {
  CHECK(check_quarter(8) == Status::kOk);
  CHECK(check_quarter(-4) == Status::kOutOfRange);
  CHECK(check_quarter(6) == Status::kInvalidArgument);
}

TEST_CASE("smallest_requirement picks the fewest remote propositions") {
  // props: d=bit0, o=bit1, o2=bit2; guard: (!d) | (o & o2)
  const std::vector<Cube> guard = {{0, 1}, {0b110, 0}};
  const PropSet remote = 0b110;
  CHECK(guard_holds(guard, 0));
  CHECK_FALSE(guard_holds(guard, 1));
  auto r = smallest_requirement(guard, /*label=*/1, remote);
  CHECK(r.possible);
  CHECK(r.props == 0b110);
  auto none = smallest_requirement(std::vector<Cube>{{0b1000, 0}}, 1, remote);
  CHECK_FALSE(none.possible);
}
