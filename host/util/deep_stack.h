// Runs work whose recursion is deep on a thread with a stack sized for it.
//
// The translator recurses over a formula's syntax tree, and the parser bounds its nesting
// (ltl::kMaxDepth). Whether that bound fits depends on the frames, not on the caller: a worker
// thread or an interpreter's thread may have far less than the main thread's 8 MiB, and an
// instrumented build (AddressSanitizer gives every scoped temporary its own guarded slot) has
// frames ten times larger. on_deep_stack() gives the work a stack of its own, so the bound holds
// wherever it is called from. The stack is reserved address space; only what the recursion
// touches is backed by memory.
#pragma once

#include <pthread.h>

#include <cstddef>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace couplet {

// Room for the translator at the parser's nesting bound in every build the project makes.
inline constexpr std::size_t kDeepStackBytes = std::size_t{256} << 20;

// Calls `f()` on a new thread with a `bytes` stack and waits for it: returns what f returns,
// or rethrows what it threw. Throws std::runtime_error when no such thread can be made.
template <class F>
auto on_deep_stack(F&& f, std::size_t bytes = kDeepStackBytes) -> std::invoke_result_t<F&> {
  using R = std::invoke_result_t<F&>;
  struct Job {
    F* f = nullptr;
    std::conditional_t<std::is_void_v<R>, bool, std::optional<R>> result{};
    std::exception_ptr error{};
  } job;
  job.f = &f;
  const auto body = [](void* p) -> void* {
    Job& j = *static_cast<Job*>(p);
    try {
      if constexpr (std::is_void_v<R>)
        (*j.f)();
      else
        j.result.emplace((*j.f)());
    } catch (...) {
      j.error = std::current_exception();
    }
    return nullptr;
  };
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) throw std::runtime_error("cannot set up a worker thread");
  pthread_t thread;
  int rc = pthread_attr_setstacksize(&attr, bytes);
  if (rc == 0) rc = pthread_create(&thread, &attr, body, &job);
  pthread_attr_destroy(&attr);
  if (rc != 0)
    throw std::runtime_error("cannot start a worker thread with a " + std::to_string(bytes >> 20) +
                             " MiB stack (error " + std::to_string(rc) + ")");
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
  if constexpr (!std::is_void_v<R>) return std::move(*job.result);
}

}  // namespace couplet
