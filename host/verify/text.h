// How the verifier's messages spell times, product states, letters and guards.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/scenario/scenario.h"
#include "host/util/text.h"  // numbered, format_seconds
#include "shared/logic/guard.h"

namespace couplet::verify {

// "region:q3".
[[nodiscard]] std::string state_text(const scenario::Scenario& s, scenario::RegionId r,
                                     std::uint32_t q);
// "{d, o2}" over the named bits.
[[nodiscard]] std::string props_text(PropSet set, const std::vector<std::string>& names);
// "o & o2 | !d"; "true" for an empty cube, "false" for no cube.
[[nodiscard]] std::string guard_text(const std::vector<Cube>& guard,
                                     const std::vector<std::string>& names);

}  // namespace couplet::verify
