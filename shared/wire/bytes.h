// Little-endian field readers and writers over caller buffers, for the wire codec. A reader that
// runs past its input and a writer that runs past its output remember it instead of touching
// memory out of bounds; the caller turns that into a Status once, at the end.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

#include "shared/core/status.h"

namespace couplet::wire {

template <class T>
using WireInt =
    std::conditional_t<std::is_enum_v<T>, std::underlying_type<T>, std::type_identity<T>>;

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}

  template <class T>
  void num(const T& value) {
    using U = std::make_unsigned_t<typename WireInt<T>::type>;
    const U v = static_cast<U>(value);
    if (!room(sizeof(U))) return;
    for (std::size_t i = 0; i < sizeof(U); ++i)
      out_[pos_ + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
    pos_ += sizeof(U);
  }
  template <std::size_t N>
  void raw(const std::array<std::uint8_t, N>& bytes) {
    if (!room(N)) return;
    std::memcpy(out_.data() + pos_, bytes.data(), N);
    pos_ += N;
  }

  [[nodiscard]] std::size_t size() const { return pos_; }
  [[nodiscard]] bool overflow() const { return overflow_; }

 private:
  bool room(std::size_t n) {
    if (overflow_ || out_.size() - pos_ < n) {
      overflow_ = true;
      return false;
    }
    return true;
  }
  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
  bool overflow_ = false;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}

  // Reads into `value`; past the end it stores 0 and marks the reader truncated.
  template <class T>
  void num(T& value) {
    using U = std::make_unsigned_t<typename WireInt<T>::type>;
    U v = 0;
    if (room(sizeof(U))) {
      for (std::size_t i = 0; i < sizeof(U); ++i)
        v = static_cast<U>(v | (U{in_[pos_ + i]} << (8 * i)));
      pos_ += sizeof(U);
    }
    value = static_cast<T>(v);
  }
  template <std::size_t N>
  void raw(std::array<std::uint8_t, N>& bytes) {
    if (!room(N)) {
      bytes.fill(0);
      return;
    }
    std::memcpy(bytes.data(), in_.data() + pos_, N);
    pos_ += N;
  }

  [[nodiscard]] bool truncated() const { return truncated_; }
  // kTruncated when the input ended early, kCorrupt when bytes are left over (a message has one
  // encoding, so trailing bytes are not padding but damage).
  [[nodiscard]] Status finish() const {
    if (truncated_) return Status::kTruncated;
    if (pos_ != in_.size()) return Status::kCorrupt;
    return Status::kOk;
  }

 private:
  bool room(std::size_t n) {
    if (truncated_ || in_.size() - pos_ < n) {
      truncated_ = true;
      return false;
    }
    return true;
  }
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool truncated_ = false;
};

}  // namespace couplet::wire
