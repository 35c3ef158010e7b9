// Test helper: replaces every global operator new/delete with a version that counts allocations
// while counting is on (it is on from the start). The replacements are ordinary definitions, so
// include this header in exactly one source file of a test executable — a folder of its own, as
// the hook applies to every test linked with it.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace couplet::testing {

inline std::atomic<long> g_allocations{0};
inline std::atomic<bool> g_counting{true};

inline void note_allocation() {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
}

inline void* counted_new(std::size_t n) {
  note_allocation();
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

inline void* counted_new_aligned(std::size_t n, std::align_val_t al) {
  note_allocation();
  const auto a = static_cast<std::size_t>(al);
  const std::size_t rounded = (n + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded)) return p;
  throw std::bad_alloc();
}

}  // namespace couplet::testing

void* operator new(std::size_t n) {
  return couplet::testing::counted_new(n);
}
void* operator new[](std::size_t n) {
  return couplet::testing::counted_new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  couplet::testing::note_allocation();
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  couplet::testing::note_allocation();
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return couplet::testing::counted_new_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return couplet::testing::counted_new_aligned(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
