#include "shared/wire/codec.h"

#include <algorithm>
#include <utility>

namespace couplet::wire {

Result<std::size_t> encode_frame(const Key& key, std::uint16_t sender, std::uint32_t sequence,
                                 std::uint32_t tick, const Message& message,
                                 std::span<std::uint8_t> out) {
  if (out.size() < kMinFrameSize) return Status::kCapacityExceeded;
  const std::size_t room = std::min(out.size() - kMinFrameSize, kMaxPayload);
  COUPLET_TRY_ASSIGN(const std::size_t n, encode(message, out.subspan(kHeaderSize, room)));
  Header h;
  h.type = static_cast<std::uint8_t>(type_of(message));
  h.sender = sender;
  h.sequence = sequence;
  h.tick = tick;
  return seal_frame(key, h, out.subspan(kHeaderSize, n), out);
}

Result<Received> decode_frame(const Key& key, std::span<const std::uint8_t> frame) {
  COUPLET_TRY_ASSIGN(const FrameView f, open_frame(key, frame));
  COUPLET_TRY_ASSIGN(Message m, decode(f.header.type, f.payload));
  return Received{f.header, std::move(m)};
}

Result<std::size_t> FrameEncoder::encode(const Key& key, std::uint32_t tick, const Message& message,
                                         std::span<std::uint8_t> out) {
  if (exhausted_) return Status::kCapacityExceeded;
  const Result<std::size_t> n = encode_frame(key, sender_, next_, tick, message, out);
  if (n.ok()) {
    ++next_;
    exhausted_ = next_ == 0;
  }
  return n;
}

}  // namespace couplet::wire
