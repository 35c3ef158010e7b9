// Static memory footprint of the agent runtime, reported by `couplet-agent --info`.
#pragma once

#include <cstddef>

namespace couplet::firmware {

// The static memory an agent may use (docs/runtime.md): the deployment block, one model store at
// the firmware's capacities, the planner's search storage, the collaboration core, a link per
// possible peer and the inbox. --info reports the total; a test holds it under this budget.
inline constexpr std::size_t kFootprintBudget = 6 * 1024 * 1024;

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
