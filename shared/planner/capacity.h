// Compile-time capacities of the agent runtime (docs/firmware-rules.md). `couplet build`
// refuses a model that exceeds them, naming the limit and the size needed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace couplet {

inline constexpr std::size_t kMaxRegions = 1024;   // regions of one partial workspace
inline constexpr std::size_t kMaxFtsEdges = 8192;  // FTS edges incl. self-loops and borders
inline constexpr std::size_t kMaxBuchiStates = 64;
inline constexpr std::size_t kMaxBuchiEdges = 1024;
inline constexpr std::size_t kMaxCubes = 4096;          // all guard cubes of one automaton
inline constexpr std::size_t kMaxProductStates = 8192;  // own product or union model
inline constexpr std::size_t kMaxProductEdges = 65536;
inline constexpr std::size_t kMaxRequirements = 64;  // distinct couple-edge requirement sets
inline constexpr std::size_t kMaxAgents = 256;       // agents in one deployment
inline constexpr std::size_t kMaxPlanLength = 4096;  // states in prefix + suffix

}  // namespace couplet
