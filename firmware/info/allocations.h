// A hook for the heap-allocation counter that the couplet-agent executable installs (its
// operator new and malloc count every call), so the runtime can report allocations after boot.
#pragma once

#include <cstdint>
#include <optional>

namespace couplet::firmware {

using AllocationProbe = std::uint64_t (*)();

void set_allocation_probe(AllocationProbe probe);
// Allocations so far, or nothing when no counter is installed (e.g. inside a test process).
[[nodiscard]] std::optional<std::uint64_t> allocations_so_far();

}  // namespace couplet::firmware
