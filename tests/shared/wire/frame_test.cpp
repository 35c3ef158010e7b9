#include <doctest/doctest.h>
#include <sodium.h>

#include <array>
#include <cstdint>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/frame.h"
#include "tests/shared/wire/samples.h"

using namespace couplet;
using namespace couplet::wire;
using couplet::wire::testing::key_of;
using couplet::wire::testing::sample_messages;

namespace {

std::vector<std::uint8_t> frame_of(const Key& key, const Message& m, std::uint16_t sender = 3,
                                   std::uint32_t seq = 1, std::uint32_t tick = 9) {
  std::vector<std::uint8_t> buf(kMaxFrameSize);
  const Result<std::size_t> n = encode_frame(key, sender, seq, tick, m, buf);
  REQUIRE(n.ok());
  buf.resize(*n);
  return buf;
}

}  // namespace

TEST_CASE("libsodium starts and init() may be called again") {
  CHECK(couplet::wire::testing::kWireReady);
  CHECK(init() == Status::kOk);
}

TEST_CASE("the header sits at the documented byte offsets and the tag is keyed BLAKE2b-128") {
  const Key key = key_of(1);
  const std::vector<std::uint8_t> f =
      frame_of(key, Tick{0x01020304, 0x0506}, 0xA1B2, 0xC1C2C3C4, 0xD1D2D3D4);
  REQUIRE(f.size() == kHeaderSize + 6 + kTagSize);
  const std::vector<std::uint8_t> header = {0x43, 0x4C, 0x02, 33,   6,    0,    0xB2, 0xA1,
                                            0xC4, 0xC3, 0xC2, 0xC1, 0xD4, 0xD3, 0xD2, 0xD1};
  CHECK(std::vector<std::uint8_t>(f.begin(), f.begin() + 16) == header);
  const std::vector<std::uint8_t> payload = {0x04, 0x03, 0x02, 0x01, 0x06, 0x05};
  CHECK(std::vector<std::uint8_t>(f.begin() + 16, f.begin() + 22) == payload);
  // The tag, recomputed here straight from libsodium.
  const unsigned char personal[16] = {'c', 'o', 'u', 'p', 'l', 'e', 't', '-',
                                      'f', 'r', 'a', 'm', 'e', '-', 'v', '1'};
  std::array<std::uint8_t, 16> tag{};
  REQUIRE(crypto_generichash_blake2b_salt_personal(tag.data(), 16, f.data(), 22, key.bytes.data(),
                                                   32, nullptr, personal) == 0);
  CHECK(std::vector<std::uint8_t>(f.begin() + 22, f.end()) ==
        std::vector<std::uint8_t>(tag.begin(), tag.end()));
}

TEST_CASE("frame_size_from_header announces the whole frame from the first 16 bytes") {
  const std::vector<std::uint8_t> f = frame_of(key_of(1), Request{1, 2, 3, 4, 5, 6, 7, 0});
  const Result<std::size_t> n = frame_size_from_header(std::span(f).first(kHeaderSize));
  REQUIRE(n.ok());
  CHECK(*n == f.size());
  CHECK(frame_size_from_header(std::span(f).first(kHeaderSize - 1)).status() == Status::kTruncated);
  const Result<Header> h = parse_header(f);
  REQUIRE(h.ok());
  CHECK(h->type == static_cast<std::uint8_t>(MessageType::kRequest));
  CHECK(h->sender == 3);
  CHECK(h->sequence == 1);
  CHECK(h->tick == 9);
}

TEST_CASE("every truncation of every valid frame is rejected as truncated") {
  const Key key = key_of(2);
  for (const Message& m : sample_messages()) {
    const std::vector<std::uint8_t> f = frame_of(key, m);
    CAPTURE(to_string(type_of(m)));
    for (std::size_t n = 0; n < f.size(); ++n) {
      CAPTURE(n);
      const Result<Received> r = decode_frame(key, std::span(f).first(n));
      REQUIRE(r.status() == Status::kTruncated);
    }
    CHECK(decode_frame(key, f).ok());
  }
}

TEST_CASE("every single-bit flip of every valid frame is rejected, never accepted") {
  const Key key = key_of(3);
  for (const Message& m : sample_messages()) {
    std::vector<std::uint8_t> f = frame_of(key, m);
    CAPTURE(to_string(type_of(m)));
    for (std::size_t bit = 0; bit < f.size() * 8; ++bit) {
      f[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      const Status s = decode_frame(key, f).status();
      f[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      CAPTURE(bit);
      REQUIRE(s != Status::kOk);
      // Structure errors only come from the header's magic, version and length fields; every
      // other bit is caught by the tag.
      if (bit >= 6 * 8 || (bit >= 3 * 8 && bit < 4 * 8)) REQUIRE(s == Status::kUnauthenticated);
      if (bit < 2 * 8) REQUIRE(s == Status::kBadMagic);
      if (bit >= 2 * 8 && bit < 3 * 8) REQUIRE(s == Status::kBadVersion);
    }
  }
}

TEST_CASE("a frame under another key is unauthenticated") {
  for (const Message& m : sample_messages()) {
    const std::vector<std::uint8_t> f = frame_of(key_of(4), m);
    CHECK(decode_frame(key_of(5), f).status() == Status::kUnauthenticated);
    CHECK(decode_frame(key_of(4), f).ok());
  }
}

TEST_CASE("an oversized length is refused before anything else is read") {
  std::vector<std::uint8_t> f = frame_of(key_of(1), Stop{});
  f[4] = static_cast<std::uint8_t>((kMaxPayload + 1) & 0xFF);
  f[5] = static_cast<std::uint8_t>((kMaxPayload + 1) >> 8);
  CHECK(decode_frame(key_of(1), f).status() == Status::kOversized);
  CHECK(frame_size_from_header(f).status() == Status::kOversized);
  f.resize(kMaxFrameSize + 1);
  CHECK(decode_frame(key_of(1), f).status() == Status::kOversized);

  std::vector<std::uint8_t> big(kMaxPayload + 1, 0);
  std::vector<std::uint8_t> out(kMaxFrameSize + 64);
  Header h;
  CHECK(seal_frame(key_of(1), h, big, out).status() == Status::kOversized);
}

TEST_CASE("a frame with bytes after its tag is corrupt") {
  std::vector<std::uint8_t> f = frame_of(key_of(1), Tick{1, 2});
  f.push_back(0);
  CHECK(decode_frame(key_of(1), f).status() == Status::kCorrupt);
}

TEST_CASE("an unknown type under a valid tag is reported as unknown type") {
  const Key key = key_of(6);
  for (std::uint8_t type : {std::uint8_t{0}, std::uint8_t{12}, std::uint8_t{31}, std::uint8_t{39},
                            std::uint8_t{200}, std::uint8_t{255}}) {
    CAPTURE(int{type});
    REQUIRE_FALSE(is_known_type(type));
    std::array<std::uint8_t, 4> payload = {1, 2, 3, 4};
    std::vector<std::uint8_t> out(kMaxFrameSize);
    Header h;
    h.type = type;
    const Result<std::size_t> n = seal_frame(key, h, payload, out);
    REQUIRE(n.ok());
    out.resize(*n);
    REQUIRE(open_frame(key, out).ok());                              // the tag is fine ...
    CHECK(decode_frame(key, out).status() == Status::kUnknownType);  // ... the type is not
  }
}

TEST_CASE("sealing needs room for the whole frame") {
  std::array<std::uint8_t, 3> payload = {1, 2, 3};
  std::vector<std::uint8_t> out(kHeaderSize + 3 + kTagSize - 1);
  CHECK(seal_frame(key_of(1), Header{}, payload, out).status() == Status::kCapacityExceeded);
  out.resize(kHeaderSize + 3 + kTagSize);
  CHECK(seal_frame(key_of(1), Header{}, payload, out).ok());
  std::vector<std::uint8_t> tiny(kMinFrameSize - 1);
  CHECK(encode_frame(key_of(1), 0, 1, 0, Stop{}, tiny).status() == Status::kCapacityExceeded);
}

TEST_CASE("FrameEncoder numbers frames strictly increasing and keeps the number on failure") {
  FrameEncoder enc(4, 10);
  std::vector<std::uint8_t> buf(kMaxFrameSize);
  REQUIRE(enc.encode(key_of(1), 0, Tick{1, 0}, buf).ok());
  CHECK(parse_header(buf)->sequence == 10);
  std::vector<std::uint8_t> small(kMinFrameSize);
  CHECK_FALSE(enc.encode(key_of(1), 0, Tick{1, 0}, small).ok());
  REQUIRE(enc.encode(key_of(1), 7, Heartbeat{}, buf).ok());
  CHECK(parse_header(buf)->sequence == 11);
  CHECK(parse_header(buf)->sender == 4);
  CHECK(parse_header(buf)->tick == 7);

  FrameEncoder last(1, 0xFFFFFFFF);
  REQUIRE(last.encode(key_of(1), 0, Stop{}, buf).ok());
  CHECK(last.encode(key_of(1), 0, Stop{}, buf).status() == Status::kCapacityExceeded);
}
