// Loads a scenario file (format: docs/scenario-format.md, configs/schema.json) into the plain
// types of scenario.h, resolving every reference to an index and checking it. Every problem is a
// UserError naming the file and the JSON path (or line:column) and what was expected.
#pragma once

#include <cstddef>
#include <string>

#include "host/scenario/scenario.h"
#include "shared/core/capacity.h"

namespace couplet::scenario {

// Bounds on values, so that no accepted scenario overflows later arithmetic (distances, times).
inline constexpr double kMaxCoordinate = 1e9;  // metres, |x| and |y|
inline constexpr double kMaxWeight = 1e12;     // metres
inline constexpr double kMinSpeed = 1e-6;      // m/s
inline constexpr double kMaxSpeed = 1e6;       // m/s
inline constexpr double kMaxTime = 1e9;        // seconds
inline constexpr double kMaxFactor = 1e6;      // α, β
inline constexpr double kMaxCellSize = 1e4;    // metres
inline constexpr int kMaxImportance = 1'000'000;
inline constexpr std::size_t kMaxLabelsPerRegion = 64;
inline constexpr std::size_t kMaxTagsPerRegion = 64;

// Whether `s` may name a region or an agent: one or more of A-Z a-z 0-9 _ . -
[[nodiscard]] bool is_region_id(const std::string& s);

// Reads and checks `path`; a grid map is resolved relative to the file's directory.
[[nodiscard]] Scenario load_scenario(const std::string& path);

// The same from text: `path_for_messages` names the file in messages and in Scenario::path;
// a relative map path resolves against `base_dir`.
[[nodiscard]] Scenario load_scenario_from_string(const std::string& text,
                                                 const std::string& path_for_messages,
                                                 const std::string& base_dir);

}  // namespace couplet::scenario
