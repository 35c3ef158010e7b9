// The transmit queue of one connection: a byte ring over caller-owned storage. Whole frames go in
// or nothing does (a full ring is an error value, never a partial frame on the wire); the socket
// drains the contiguous bytes at the front.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/status.h"

namespace couplet::firmware::net {

class ByteRing {
 public:
  explicit ByteRing(std::span<std::uint8_t> storage) : ring_(storage) {}
  ByteRing(const ByteRing&) = delete;
  ByteRing& operator=(const ByteRing&) = delete;

  // Appends all of `bytes` or nothing: kCapacityExceeded when they do not fit.
  [[nodiscard]] Status push(std::span<const std::uint8_t> bytes);
  // The bytes at the front that are contiguous in storage (empty when the ring is empty). They
  // stay put until consume(), whatever is pushed meanwhile, so a pending write can point at them.
  [[nodiscard]] std::span<const std::uint8_t> front() const;
  void consume(std::size_t n);
  void clear() { start_ = size_ = 0; }

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] std::size_t capacity() const { return ring_.size(); }
  [[nodiscard]] std::size_t free_space() const { return ring_.size() - size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }

 private:
  std::span<std::uint8_t> ring_;
  std::size_t start_ = 0;
  std::size_t size_ = 0;
};

template <std::size_t N>
struct ByteRingStorage {
  std::array<std::uint8_t, N> byte_ring_storage_{};
};

// A ByteRing that owns N bytes.
template <std::size_t N>
class ByteRingBuffer : private ByteRingStorage<N>, public ByteRing {
 public:
  ByteRingBuffer() : ByteRing(std::span<std::uint8_t>(this->byte_ring_storage_)) {}
};

}  // namespace couplet::firmware::net
