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

// Groups of one deployment: the deployment record's group table and every agent's group tables
// (a group's `inherits` is a 32-bit mask, one bit per group).
inline constexpr std::size_t kMaxGroups = 16;
// Groups one scenario may declare. The host checks, plans, verifies and runs the centralized
// planner on more groups than a deployment holds (its proposition providers are a 64-bit mask,
// one bit per group); `couplet deploy` refuses a scenario above kMaxGroups.
inline constexpr std::size_t kMaxScenarioGroups = 64;
static_assert(kMaxGroups <= kMaxScenarioGroups, "every deployable scenario must load");
static_assert(kMaxGroups <= 32 && kMaxScenarioGroups <= 64, "one bit per group in the masks");

}  // namespace couplet
