#include <doctest/doctest.h>

#include <cstddef>
#include <cstring>
#include <string>

#include "host/deploy/record_writer.h"
#include "host/util/error.h"
#include "shared/core/crc32.h"
#include "shared/deploy/deployment.h"
#include "shared/logic/guard.h"

using namespace couplet;
using namespace couplet::deploy;

namespace {

RecordInput sample() {
  RecordInput in;
  in.agent_index = 1;
  in.control_host = "127.0.0.1";
  in.control_port = 7000;
  for (std::size_t i = 0; i < kKeyBytes; ++i) {
    in.secret_key[i] = static_cast<std::uint8_t>(i * 7);
    in.host_public_key[i] = static_cast<std::uint8_t>(i + 100);
  }
  in.peers = {{"c1", "127.0.0.1", 7101, 0, {}, false}, {"b1", "127.0.0.1", 7102, 1, {}, false}};
  in.peers[0].public_key.fill(0x11);
  in.peers[1].public_key.fill(0x22);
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
  CHECK(v->secret_key()[3] == 21);
  CHECK(v->host_public_key()[3] == 103);
  CHECK(v->public_key(0)[5] == 0x11);
  CHECK(v->public_key(1)[5] == 0x22);
  CHECK_FALSE(v->revoked(0));
}

// Rewrites one header field of a written record and fixes the CRC up, as an attacker would.
template <class T>
Result<DeploymentView> with_header_field(const std::vector<std::uint8_t>& rec, std::size_t at,
                                         T value, Aligned& buf) {
  std::memcpy(buf.bytes, rec.data(), rec.size());
  std::memcpy(buf.bytes + at, &value, sizeof value);
  Header h;
  std::memcpy(&h, buf.bytes, sizeof h);
  std::memset(buf.bytes + offsetof(Header, crc), 0, sizeof h.crc);
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(buf.bytes, h.total_size));
  std::memcpy(buf.bytes + offsetof(Header, crc), &crc, sizeof crc);
  return DeploymentView::from_bytes({buf.bytes, rec.size()});
}

TEST_CASE("every count of the record is checked against its capacity, CRC or not") {
  const auto rec = write_record(sample());
  static Aligned buf;
  REQUIRE(with_header_field(rec, offsetof(Header, agent_index), std::uint16_t{1}, buf).ok());
  struct Row {
    const char* field;
    std::size_t at;
    std::uint16_t over;
  };
  const Row rows[] = {
      {"agent_count", offsetof(Header, agent_count), kMaxAgents + 1},
      {"agent_count", offsetof(Header, agent_count), 3000},
      {"group_count", offsetof(Header, group_count), kMaxGroups + 1},
      {"prop_count", offsetof(Header, prop_count), kMaxPropositions + 1},
      {"image_count", offsetof(Header, image_count), kMaxImages + 1},
  };
  for (const Row& r : rows) {
    CAPTURE(r.field);
    CAPTURE(r.over);
    const auto v = with_header_field(rec, r.at, r.over, buf);
    CHECK(v.status() == Status::kCapacityExceeded);
    Header h;
    std::memcpy(&h, buf.bytes, sizeof h);
    const auto over = first_count_over_capacity(h);
    REQUIRE(over.has_value());
    CHECK(std::string(over->field) == r.field);
    CHECK(over->value == r.over);
  }
}

TEST_CASE("keys in the peer table: a revoked entry has none, a live one must have one") {
  RecordInput in = sample();
  in.peers[0].revoked = true;
  const auto rec = write_record(in);
  static Aligned buf;
  std::memcpy(buf.bytes, rec.data(), rec.size());
  const auto v = DeploymentView::from_bytes({buf.bytes, rec.size()});
  REQUIRE(v.ok());
  CHECK(v->revoked(0));
  for (std::size_t i = 0; i < kKeyBytes; ++i) CHECK(v->public_key(0)[i] == 0);

  in.agent_index = 0;  // the revoked agent's own record: refused
  const auto own = write_record(in);
  std::memcpy(buf.bytes, own.data(), own.size());
  CHECK_FALSE(DeploymentView::from_bytes({buf.bytes, own.size()}).ok());

  RecordInput keyless = sample();
  keyless.peers[0].public_key.fill(0);  // live, but no key
  const auto k = write_record(keyless);
  std::memcpy(buf.bytes, k.data(), k.size());
  CHECK(DeploymentView::from_bytes({buf.bytes, k.size()}).status() == Status::kCorrupt);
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
