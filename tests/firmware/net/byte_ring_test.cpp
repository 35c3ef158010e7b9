#include <doctest/doctest.h>

#include <deque>
#include <random>
#include <vector>

#include "firmware/net/byte_ring.h"

using namespace couplet;
using namespace couplet::firmware::net;

TEST_CASE("a byte ring takes whole frames or nothing and gives them back in order") {
  ByteRingBuffer<16> ring;
  const std::vector<std::uint8_t> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK(ring.push(a) == Status::kOk);
  CHECK(ring.size() == 10);
  CHECK(ring.push(std::vector<std::uint8_t>(7, 0)) == Status::kCapacityExceeded);
  CHECK(ring.size() == 10);  // nothing of the refused frame went in
  CHECK(ring.front().size() == 10);
  ring.consume(8);
  CHECK(ring.push(std::vector<std::uint8_t>{11, 12, 13, 14, 15, 16, 17, 18}) == Status::kOk);
  // Wrapped: the front is the contiguous part up to the end of storage.
  CHECK(ring.front().size() == 8);
  CHECK(ring.front()[0] == 9);
  ring.consume(ring.front().size());
  REQUIRE(ring.front().size() == 2);
  CHECK(ring.front()[0] == 17);
  ring.consume(2);
  CHECK(ring.empty());
}

TEST_CASE("a byte ring matches a deque under random pushes and partial drains") {
  ByteRingBuffer<97> ring;
  std::deque<std::uint8_t> model;
  std::mt19937 rng(11);
  std::uint8_t next = 0;
  for (int step = 0; step < 20000; ++step) {
    if (rng() % 2 == 0) {
      std::vector<std::uint8_t> f(rng() % 40);
      for (auto& b : f) b = next++;
      const bool fits = f.size() <= 97 - model.size();
      CHECK((ring.push(f) == Status::kOk) == fits);
      if (fits) model.insert(model.end(), f.begin(), f.end());
    } else {
      const auto front = ring.front();
      REQUIRE(front.size() <= model.size());
      CHECK((front.empty() == model.empty()));
      const std::size_t n = front.empty() ? 0 : rng() % (front.size() + 1);
      for (std::size_t i = 0; i < n; ++i) {
        CHECK(front[i] == model.front());
        model.pop_front();
      }
      ring.consume(n);
    }
    REQUIRE(ring.size() == model.size());
  }
}
