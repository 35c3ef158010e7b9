// Frame and message in one call: what a node sends and what it gets back from a complete frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/status.h"
#include "shared/wire/frame.h"
#include "shared/wire/messages.h"

namespace couplet::wire {

struct Received {
  Header header;
  Message message;
};

// Encodes `message` straight into out[kHeaderSize..] and seals the frame in place; returns the
// frame size. Errors of encode() and seal_frame().
[[nodiscard]] Result<std::size_t> encode_frame(const Key& key, std::uint16_t sender,
                                               std::uint32_t sequence, std::uint32_t tick,
                                               const Message& message, std::span<std::uint8_t> out);

// open_frame() then decode(): every byte string gives a message or one typed error.
[[nodiscard]] Result<Received> decode_frame(const Key& key, std::span<const std::uint8_t> frame);

// The sending side of one node: its id and its sequence counter, shared by all its connections
// (receivers only need each sender's numbers to increase, not to be contiguous).
class FrameEncoder {
 public:
  explicit FrameEncoder(std::uint16_t sender, std::uint32_t first_sequence = 1)
      : sender_(sender), next_(first_sequence) {}

  // As encode_frame with the next sequence number, which is used up only on success.
  // kCapacityExceeded also when the 32-bit sequence is exhausted (reconnect to start afresh).
  [[nodiscard]] Result<std::size_t> encode(const Key& key, std::uint32_t tick,
                                           const Message& message, std::span<std::uint8_t> out);

  [[nodiscard]] std::uint16_t sender() const { return sender_; }
  [[nodiscard]] std::uint32_t next_sequence() const { return next_; }

 private:
  std::uint16_t sender_;
  std::uint32_t next_;
  bool exhausted_ = false;
};

}  // namespace couplet::wire
