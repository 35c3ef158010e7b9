// The allocation counter of the couplet-agent executable (see alloc_count.cpp).
#pragma once

#include <cstdint>

namespace couplet::firmware {

// False in sanitizer builds, which keep their own allocator (no counter, no report).
[[nodiscard]] bool allocation_counter_installed();
// Heap allocations (malloc, calloc, realloc, aligned forms; operator new included) so far.
[[nodiscard]] std::uint64_t counted_allocations();

}  // namespace couplet::firmware
