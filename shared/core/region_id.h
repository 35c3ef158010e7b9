// Global region ids: an index into the whole workspace, as the model store, the agent, the wire
// and the host's crash line hold it. Wide enough for every workspace the scenario loader accepts.
#pragma once

#include <cstddef>
#include <cstdint>

namespace couplet {

using RegionId = std::uint32_t;

// Regions of one whole workspace (the bound of every global region id). The scenario loader
// refuses a larger workspace, the model image validator an image announcing one.
inline constexpr std::size_t kMaxWorkspaceRegions = std::size_t{1} << 20;

}  // namespace couplet
