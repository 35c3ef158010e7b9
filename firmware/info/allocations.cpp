#include "firmware/info/allocations.h"

namespace couplet::firmware {
namespace {
AllocationProbe g_probe = nullptr;
}  // namespace

void set_allocation_probe(AllocationProbe probe) {
  g_probe = probe;
}

std::optional<std::uint64_t> allocations_so_far() {
  if (g_probe == nullptr) return std::nullopt;
  return g_probe();
}

}  // namespace couplet::firmware
