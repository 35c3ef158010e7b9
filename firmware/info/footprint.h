// Static memory footprint of the agent runtime, reported by `couplet-agent --info`.
#pragma once

#include <cstddef>

namespace couplet::firmware {

struct FootprintEntry {
  const char* name;
  std::size_t bytes;
};

// Adds a static storage block to the report (called once per block at boot; no allocation).
void register_footprint(const char* name, std::size_t bytes);
// Sum of all registered blocks.
[[nodiscard]] std::size_t total_footprint();
[[nodiscard]] std::size_t footprint_count();
[[nodiscard]] FootprintEntry footprint_entry(std::size_t i);

}  // namespace couplet::firmware
