#include <doctest/doctest.h>

#include <cstring>

#include "host/deploy/record_writer.h"
#include "host/util/error.h"
#include "shared/deploy/deployment.h"

using namespace couplet;
using namespace couplet::deploy;

namespace {

RecordInput sample() {
  RecordInput in;
  in.agent_index = 1;
  in.control_host = "127.0.0.1";
  in.control_port = 7000;
  for (std::size_t i = 0; i < kKeyBytes; ++i) in.key[i] = static_cast<std::uint8_t>(i * 7);
  in.peers = {{"c1", "127.0.0.1", 7101, 0}, {"b1", "127.0.0.1", 7102, 1}};
  in.props = {{"d", 1}, {"o", 2}};
  in.groups = {{"collectors", 1.0f, 3, 0, 0}, {"belt_t", 0.8f, 1, 1, 1}};
  in.images = {std::vector<std::uint8_t>(100, 0xAB), std::vector<std::uint8_t>(37, 0xCD)};
  return in;
}

// The record in 8-byte-aligned storage, as the firmware sees it.
struct Aligned {
  alignas(8) std::uint8_t bytes[4096];
};

}  // namespace

TEST_CASE("a written deployment record validates and reads back every table") {
  const auto rec = write_record(sample());
  static Aligned buf;
  REQUIRE(rec.size() <= sizeof buf.bytes);
  std::memcpy(buf.bytes, rec.data(), rec.size());
  auto v = DeploymentView::from_bytes({buf.bytes, rec.size()});
  REQUIRE(v.ok());
  CHECK(v->self() == 1);
  CHECK(v->agent_count() == 2);
  CHECK(name_view(v->peer(0).id, kNameBytes) == "c1");
  CHECK(v->peer(1).port == 7102);
  CHECK(name_view(v->group(1).name, kNameBytes) == "belt_t");
  CHECK(v->group(1).inherits == 1);
  CHECK(v->prop(1).provider_groups == 2);
  REQUIRE(v->image_count() == 2);
  CHECK(v->image(1).size() == 37);
  CHECK(v->image(1)[0] == 0xCD);
  CHECK(v->key()[3] == 21);
}

TEST_CASE("every single-byte corruption and every truncation of a record is rejected") {
  const auto rec = write_record(sample());
  static Aligned buf;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    std::memcpy(buf.bytes, rec.data(), rec.size());
    buf.bytes[i] ^= 0x01;
    CHECK_FALSE(DeploymentView::from_bytes({buf.bytes, rec.size()}).ok());
  }
  std::memcpy(buf.bytes, rec.data(), rec.size());
  for (std::size_t n = 0; n < rec.size(); ++n)
    CHECK_FALSE(DeploymentView::from_bytes({buf.bytes, n}).ok());
}

TEST_CASE("patching a binary writes the record after its single marker") {
  std::vector<std::uint8_t> binary(1000 + kBlockBytes + 64, 0x90);
  std::memcpy(binary.data() + 1000, kMarker, kMarkerBytes);
  std::memset(binary.data() + 1000 + kMarkerBytes, 0, kBlockBytes - kMarkerBytes);
  const auto rec = write_record(sample());
  patch_binary(binary, rec);
  const auto back = extract_record(binary);
  REQUIRE(back.size() >= rec.size());
  CHECK(std::equal(rec.begin(), rec.end(), back.begin()));

  std::vector<std::uint8_t> none(5000, 0);
  CHECK_THROWS_AS(patch_binary(none, rec), UserError);
  auto twice = binary;
  std::memcpy(twice.data() + 100, kMarker, kMarkerBytes);
  CHECK_THROWS_AS(patch_binary(twice, rec), UserError);
}

TEST_CASE("names longer than their field are refused with the name") {
  auto in = sample();
  in.peers[0].id = std::string(40, 'x');
  try {
    (void)write_record(in);
    FAIL("expected UserError");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()).find("agent id") != std::string::npos);
  }
}
