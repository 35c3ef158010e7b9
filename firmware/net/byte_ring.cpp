#include "firmware/net/byte_ring.h"

#include <algorithm>
#include <cstring>

namespace couplet::firmware::net {

Status ByteRing::push(std::span<const std::uint8_t> bytes) {
  if (bytes.size() > free_space()) return Status::kCapacityExceeded;
  std::size_t tail = start_ + size_;
  if (tail >= ring_.size()) tail -= ring_.size();
  const std::size_t first = std::min(bytes.size(), ring_.size() - tail);
  if (first > 0) std::memcpy(ring_.data() + tail, bytes.data(), first);
  if (bytes.size() > first) std::memcpy(ring_.data(), bytes.data() + first, bytes.size() - first);
  size_ += bytes.size();
  return Status::kOk;
}

std::span<const std::uint8_t> ByteRing::front() const {
  return {ring_.data() + start_, std::min(size_, ring_.size() - start_)};
}

void ByteRing::consume(std::size_t n) {
  n = std::min(n, size_);
  size_ -= n;
  start_ = size_ == 0 ? 0 : (start_ + n) % ring_.size();
}

}  // namespace couplet::firmware::net
