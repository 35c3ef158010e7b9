#include "firmware/net/handler_memory.h"

namespace couplet::firmware::net {

HandlerMemoryStats& handler_memory_stats() {
  static HandlerMemoryStats stats;
  return stats;
}

}  // namespace couplet::firmware::net
