// A vector with a compile-time capacity and inline storage. A push past the capacity is an error
// value the caller must handle, never a silent drop.
#pragma once

#include <cassert>
#include <cstddef>
#include <new>
#include <span>
#include <type_traits>
#include <utility>

#include "shared/core/status.h"

namespace couplet {

template <class T, std::size_t N>
class FixedVector {
 public:
  static_assert(N > 0, "FixedVector needs a positive capacity");
  FixedVector() = default;
  FixedVector(const FixedVector& o) {
    for (const T& v : o) (void)push_back(v);
  }
  FixedVector& operator=(const FixedVector& o) {
    if (this != &o) {
      clear();
      for (const T& v : o) (void)push_back(v);
    }
    return *this;
  }
  ~FixedVector() { clear(); }

  [[nodiscard]] static constexpr std::size_t capacity() { return N; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] bool full() const { return size_ == N; }

  [[nodiscard]] Status push_back(const T& v) {
    if (size_ == N) return Status::kCapacityExceeded;
    new (slot(size_)) T(v);
    ++size_;
    return Status::kOk;
  }
  template <class... Args>
  [[nodiscard]] Status emplace_back(Args&&... args) {
    if (size_ == N) return Status::kCapacityExceeded;
    new (slot(size_)) T(std::forward<Args>(args)...);
    ++size_;
    return Status::kOk;
  }
  void pop_back() {
    if (size_ == 0) return;
    --size_;
    data()[size_].~T();
  }
  // Removes element i by moving the last one into its place (order not kept).
  void swap_remove(std::size_t i) {
    if (i >= size_) return;
    if (i + 1 != size_) data()[i] = std::move(data()[size_ - 1]);
    pop_back();
  }
  void clear() {
    while (size_ > 0) pop_back();
  }

  T* data() { return std::launder(reinterpret_cast<T*>(storage_)); }
  const T* data() const { return std::launder(reinterpret_cast<const T*>(storage_)); }
  // Unchecked in release builds; a debug build asserts the index (and that back() has an element).
  T& operator[](std::size_t i) {
    assert(i < size_ && "FixedVector index out of range");
    return data()[i];
  }
  const T& operator[](std::size_t i) const {
    assert(i < size_ && "FixedVector index out of range");
    return data()[i];
  }
  T& back() {
    assert(size_ > 0 && "FixedVector::back() on an empty vector");
    return data()[size_ - 1];
  }
  const T& back() const {
    assert(size_ > 0 && "FixedVector::back() on an empty vector");
    return data()[size_ - 1];
  }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  std::span<T> span() { return {data(), size_}; }
  std::span<const T> span() const { return {data(), size_}; }

 private:
  void* slot(std::size_t i) { return storage_ + i * sizeof(T); }
  alignas(T) unsigned char storage_[N * sizeof(T)];
  std::size_t size_ = 0;
};

}  // namespace couplet
