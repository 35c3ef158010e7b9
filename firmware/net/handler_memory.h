// Fixed memory for Asio's per-operation state (the op object that carries a handler while a
// read, write, connect, accept or wait is pending), so a running agent never reaches the heap.
// Each operation kind of each connection owns one block; Asio frees the block before it calls
// the handler, so the handler can start the next operation of its kind in the same block.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>

namespace couplet::firmware::net {

// Operations that did not fit their block (busy, or larger than kHandlerBlockBytes). They get
// heap memory so the agent survives, and the memory-budget test counts them as failures.
struct HandlerMemoryStats {
  std::uint32_t fallbacks = 0;
  std::uint32_t largest_request = 0;  // bytes of the largest op seen (to size the blocks)
};
[[nodiscard]] HandlerMemoryStats& handler_memory_stats();

inline constexpr std::size_t kHandlerBlockBytes = 256;

class HandlerMemory {
 public:
  HandlerMemory() = default;
  HandlerMemory(const HandlerMemory&) = delete;
  HandlerMemory& operator=(const HandlerMemory&) = delete;

  [[nodiscard]] void* allocate(std::size_t n) {
    HandlerMemoryStats& s = handler_memory_stats();
    if (n > s.largest_request) s.largest_request = static_cast<std::uint32_t>(n);
    if (!in_use_ && n <= sizeof storage_) {
      in_use_ = true;
      return storage_;
    }
    ++s.fallbacks;
    return ::operator new(n);
  }
  void deallocate(void* p) noexcept {
    if (p == storage_)
      in_use_ = false;
    else
      ::operator delete(p);
  }
  [[nodiscard]] bool in_use() const { return in_use_; }

 private:
  alignas(std::max_align_t) unsigned char storage_[kHandlerBlockBytes];
  bool in_use_ = false;
};

// The allocator Asio finds through a handler's allocator_type / get_allocator().
template <class T>
class HandlerAllocator {
 public:
  using value_type = T;

  explicit HandlerAllocator(HandlerMemory& memory) noexcept : memory_(&memory) {}
  template <class U>
  HandlerAllocator(const HandlerAllocator<U>& other) noexcept  // NOLINT: rebinding
      : memory_(other.memory_) {}

  [[nodiscard]] T* allocate(std::size_t n) {
    return static_cast<T*>(memory_->allocate(sizeof(T) * n));
  }
  void deallocate(T* p, std::size_t) noexcept { memory_->deallocate(p); }

  template <class U>
  bool operator==(const HandlerAllocator<U>& o) const noexcept {
    return memory_ == o.memory_;
  }
  template <class U>
  bool operator!=(const HandlerAllocator<U>& o) const noexcept {
    return memory_ != o.memory_;
  }

 private:
  template <class>
  friend class HandlerAllocator;
  HandlerMemory* memory_;
};

// A completion handler tied to a memory block.
template <class Handler>
class BoundHandler {
 public:
  using allocator_type = HandlerAllocator<Handler>;

  BoundHandler(HandlerMemory& memory, Handler h) : memory_(&memory), handler_(std::move(h)) {}

  [[nodiscard]] allocator_type get_allocator() const noexcept { return allocator_type(*memory_); }

  template <class... Args>
  void operator()(Args&&... args) {
    handler_(std::forward<Args>(args)...);
  }

 private:
  HandlerMemory* memory_;
  Handler handler_;
};

template <class Handler>
[[nodiscard]] BoundHandler<std::decay_t<Handler>> bind_memory(HandlerMemory& memory, Handler&& h) {
  return BoundHandler<std::decay_t<Handler>>(memory, std::forward<Handler>(h));
}

}  // namespace couplet::firmware::net
