// Wire frames: a fixed 16-byte header, a bounded payload and a 16-byte authentication tag (keyed
// BLAKE2b from libsodium) over header and payload. The same bytes travel on TCP: the header's
// length field delimits the frame, so no extra length prefix is needed.
//
//   offset size field
//        0    2 magic       0x4C43 (bytes 'C' 'L' on the wire), little-endian like every field
//        2    1 version     kVersion
//        3    1 type        MessageType (messages.h); checked only after the tag
//        4    2 length      payload bytes, <= kMaxPayload
//        6    2 sender      agent index, kHostSender for the host
//        8    4 sequence    per sender, strictly increasing on a connection
//       12    4 tick        lockstep: the tick the message belongs to; realtime: sender's clock, ms
//       16    n payload
//     16+n   16 tag         BLAKE2b-128(key, personal "couplet-frame-v1", bytes [0, 16+n))
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/status.h"

namespace couplet::wire {

inline constexpr std::uint16_t kMagic = 0x4C43;
inline constexpr std::uint8_t kVersion = 2;  // 2: the key-pair handshake, 32-bit region ids
inline constexpr std::size_t kHeaderSize = 16;
inline constexpr std::size_t kTagSize = 16;
inline constexpr std::size_t kKeySize = 32;
inline constexpr std::size_t kMaxPayload = 1200;
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kTagSize;
inline constexpr std::size_t kMinFrameSize = kHeaderSize + kTagSize;
inline constexpr std::uint16_t kHostSender = 0xFFFF;

// A symmetric frame key: a per-connection session key, or the public handshake frame key
// (handshake.h).
struct Key {
  std::array<std::uint8_t, kKeySize> bytes{};
  bool operator==(const Key&) const = default;
};

struct Header {
  std::uint8_t type = 0;
  std::uint16_t payload_size = 0;
  std::uint16_t sender = 0;
  std::uint32_t sequence = 0;
  std::uint32_t tick = 0;
  bool operator==(const Header&) const = default;
};

// An authenticated frame; `payload` points into the bytes given to open_frame.
struct FrameView {
  Header header;
  std::span<const std::uint8_t> payload;
};

// Initialises libsodium (CPU feature selection, random source). Call once at boot, before any
// other function here; calling it again is harmless. kInternal if libsodium cannot start.
[[nodiscard]] Status init();

// A fresh random symmetric key. Requires init().
[[nodiscard]] Key generate_key();

// Parses the fixed header without authenticating it (stream reassembly, logging).
// kTruncated (< kHeaderSize bytes), kBadMagic, kBadVersion, kOversized (length > kMaxPayload).
[[nodiscard]] Result<Header> parse_header(std::span<const std::uint8_t> bytes);

// Size of the whole frame (header, payload, tag) announced by its first kHeaderSize bytes, for
// reading the rest of it from a stream. Same errors as parse_header.
[[nodiscard]] Result<std::size_t> frame_size_from_header(std::span<const std::uint8_t> bytes);

// Writes header, payload and tag into `out` and returns the frame size. header.payload_size is
// ignored (taken from `payload`); `payload` may already sit at out[kHeaderSize] (encode in place).
// kOversized (payload > kMaxPayload), kCapacityExceeded (out too small).
[[nodiscard]] Result<std::size_t> seal_frame(const Key& key, const Header& header,
                                             std::span<const std::uint8_t> payload,
                                             std::span<std::uint8_t> out);

// Checks one complete frame: structure first, then the tag (constant-time compare). The type is
// not checked here: an unknown type with a valid tag is the message decoder's kUnknownType.
// kTruncated, kBadMagic, kBadVersion, kOversized, kCorrupt (bytes after the frame's end),
// kUnauthenticated (tag mismatch: wrong key or changed bytes).
[[nodiscard]] Result<FrameView> open_frame(const Key& key, std::span<const std::uint8_t> bytes);

}  // namespace couplet::wire
