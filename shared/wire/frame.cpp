#include "shared/wire/frame.h"

#include <sodium.h>

#include <cstring>

#include "shared/wire/bytes.h"

namespace couplet::wire {
namespace {

// Domain separation: frame tags have a personalisation of their own, distinct from the
// handshake's tags and key derivations (handshake.cpp), so one can never stand in for another.
constexpr unsigned char kFramePersonal[crypto_generichash_blake2b_PERSONALBYTES] = {
    'c', 'o', 'u', 'p', 'l', 'e', 't', '-', 'f', 'r', 'a', 'm', 'e', '-', 'v', '1'};

static_assert(kTagSize >= crypto_generichash_blake2b_BYTES_MIN &&
              kTagSize <= crypto_generichash_blake2b_BYTES_MAX);
static_assert(kKeySize >= crypto_generichash_blake2b_KEYBYTES_MIN &&
              kKeySize <= crypto_generichash_blake2b_KEYBYTES_MAX);
static_assert(kMaxPayload <= 0xFFFF, "the length field is 16 bits");
static_assert(kTagSize == 16, "the tag is compared with crypto_verify_16");

Status compute_tag(const Key& key, std::span<const std::uint8_t> authenticated,
                   std::span<std::uint8_t, kTagSize> tag) {
  const int rc = crypto_generichash_blake2b_salt_personal(
      tag.data(), tag.size(), authenticated.data(), authenticated.size(), key.bytes.data(),
      key.bytes.size(), nullptr, kFramePersonal);
  return rc == 0 ? Status::kOk : Status::kInternal;
}

}  // namespace

Status init() {
  return sodium_init() < 0 ? Status::kInternal : Status::kOk;
}

Key generate_key() {
  Key k;
  randombytes_buf(k.bytes.data(), k.bytes.size());
  return k;
}

Result<Header> parse_header(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kHeaderSize) return Status::kTruncated;
  Reader r(bytes.first(kHeaderSize));
  std::uint16_t magic = 0;
  std::uint8_t version = 0;
  Header h;
  r.num(magic);
  r.num(version);
  r.num(h.type);
  r.num(h.payload_size);
  r.num(h.sender);
  r.num(h.sequence);
  r.num(h.tick);
  if (magic != kMagic) return Status::kBadMagic;
  if (version != kVersion) return Status::kBadVersion;
  if (h.payload_size > kMaxPayload) return Status::kOversized;
  return h;
}

Result<std::size_t> frame_size_from_header(std::span<const std::uint8_t> bytes) {
  COUPLET_TRY_ASSIGN(const Header h, parse_header(bytes));
  return kHeaderSize + std::size_t{h.payload_size} + kTagSize;
}

Result<std::size_t> seal_frame(const Key& key, const Header& header,
                               std::span<const std::uint8_t> payload, std::span<std::uint8_t> out) {
  if (payload.size() > kMaxPayload) return Status::kOversized;
  const std::size_t total = kHeaderSize + payload.size() + kTagSize;
  if (out.size() < total) return Status::kCapacityExceeded;
  // memmove: the payload may have been encoded in place, right behind the header.
  if (payload.data() != out.data() + kHeaderSize && !payload.empty())
    std::memmove(out.data() + kHeaderSize, payload.data(), payload.size());
  Writer w(out.first(kHeaderSize));
  w.num(kMagic);
  w.num(kVersion);
  w.num(header.type);
  w.num(static_cast<std::uint16_t>(payload.size()));
  w.num(header.sender);
  w.num(header.sequence);
  w.num(header.tick);
  if (w.overflow() || w.size() != kHeaderSize) return Status::kInternal;
  const std::size_t body = kHeaderSize + payload.size();
  COUPLET_TRY(compute_tag(key, out.first(body), out.subspan(body).first<kTagSize>()));
  return total;
}

Result<FrameView> open_frame(const Key& key, std::span<const std::uint8_t> bytes) {
  COUPLET_TRY_ASSIGN(const Header h, parse_header(bytes));
  const std::size_t body = kHeaderSize + std::size_t{h.payload_size};
  if (bytes.size() < body + kTagSize) return Status::kTruncated;
  if (bytes.size() > body + kTagSize) return Status::kCorrupt;
  std::array<std::uint8_t, kTagSize> expected{};
  COUPLET_TRY(compute_tag(key, bytes.first(body), expected));
  if (crypto_verify_16(expected.data(), bytes.data() + body) != 0) return Status::kUnauthenticated;
  return FrameView{h, bytes.subspan(kHeaderSize, h.payload_size)};
}

}  // namespace couplet::wire
