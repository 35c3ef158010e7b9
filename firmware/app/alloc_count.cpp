// Counts every heap allocation of the couplet-agent process by interposing the C allocator
// (glibc lets the executable replace malloc and friends; operator new goes through malloc), so
// the agent can report how many allocations happened after boot: the memory budget says none.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "firmware/app/alloc_count.h"

// A sanitizer brings its own allocator; replacing malloc under it would bypass its checks.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define COUPLET_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define COUPLET_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef COUPLET_COUNT_ALLOCATIONS
#define COUPLET_COUNT_ALLOCATIONS 1
#endif

#if COUPLET_COUNT_ALLOCATIONS

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* __libc_valloc(std::size_t);
void* __libc_pvalloc(std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<std::uint64_t> g_allocations{0};
inline void note() {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace couplet::firmware {
bool allocation_counter_installed() {
  return true;
}
std::uint64_t counted_allocations() {
  return g_allocations.load(std::memory_order_relaxed);
}
}  // namespace couplet::firmware

extern "C" {

void* malloc(std::size_t n) noexcept {
  note();
  return __libc_malloc(n);
}

void* calloc(std::size_t n, std::size_t size) noexcept {
  note();
  return __libc_calloc(n, size);
}

void* realloc(void* p, std::size_t n) noexcept {
  note();
  return __libc_realloc(p, n);
}

void free(void* p) noexcept {
  __libc_free(p);
}

void* memalign(std::size_t alignment, std::size_t n) noexcept {
  note();
  return __libc_memalign(alignment, n);
}

void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  note();
  return __libc_memalign(alignment, n);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return 22;  // EINVAL
  note();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}

void* valloc(std::size_t n) noexcept {
  note();
  return __libc_valloc(n);
}

void* pvalloc(std::size_t n) noexcept {
  note();
  return __libc_pvalloc(n);
}

}  // extern "C"

#else  // a sanitizer build: no counter

namespace couplet::firmware {
bool allocation_counter_installed() {
  return false;
}
std::uint64_t counted_allocations() {
  return 0;
}
}  // namespace couplet::firmware

#endif
