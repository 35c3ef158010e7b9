#include <doctest/doctest.h>

#include <cstring>
#include <string>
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
