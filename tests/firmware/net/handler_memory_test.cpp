#include <doctest/doctest.h>

#include <boost/asio/associated_allocator.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>

#include "firmware/net/handler_memory.h"

using namespace couplet::firmware::net;

TEST_CASE("handler memory serves one operation from its block and counts every fallback") {
  HandlerMemory m;
  const auto before = handler_memory_stats().fallbacks;
  void* a = m.allocate(100);
  CHECK(m.in_use());
  void* b = m.allocate(100);  // busy: heap, counted
  CHECK(a != b);
  CHECK(handler_memory_stats().fallbacks == before + 1);
  m.deallocate(b);
  m.deallocate(a);
  CHECK_FALSE(m.in_use());
  void* big = m.allocate(kHandlerBlockBytes + 1);  // too large: heap, counted
  CHECK(handler_memory_stats().fallbacks == before + 2);
  CHECK_FALSE(m.in_use());
  m.deallocate(big);
  void* again = m.allocate(kHandlerBlockBytes);
  CHECK(again == a);
  m.deallocate(again);
}

TEST_CASE("Asio finds the block through the handler and holds it while the operation waits") {
  boost::asio::io_context io;
  boost::asio::steady_timer timer(io);
  HandlerMemory m;
  bool fired = false;
  auto h = bind_memory(m, [&](const boost::system::error_code&) { fired = true; });
  const auto alloc = boost::asio::get_associated_allocator(h);
  CHECK(alloc == HandlerAllocator<int>(m));
  const auto before = handler_memory_stats().fallbacks;
  handler_memory_stats().largest_request = 0;
  timer.expires_after(std::chrono::milliseconds(1));
  timer.async_wait(std::move(h));
  CHECK(m.in_use());  // the pending wait lives in the block
  io.run();
  CHECK(fired);
  CHECK_FALSE(m.in_use());
  CHECK(handler_memory_stats().fallbacks == before);
  CHECK(handler_memory_stats().largest_request > 0);
  CHECK(handler_memory_stats().largest_request <= kHandlerBlockBytes);
}
