// The deployment block reserved in the agent binary: `couplet deploy` writes the record into
// this array in a copy of the binary; at boot the firmware validates it in place.
#pragma once

#include <cstdint>
#include <span>

#include "shared/core/status.h"
#include "shared/deploy/deployment.h"

namespace couplet::firmware {

// The record bytes after the marker (all zero in an undeployed binary).
[[nodiscard]] std::span<const std::uint8_t> embedded_record();

// Validates the embedded record; kNotFound when the binary was never deployed.
[[nodiscard]] Result<deploy::DeploymentView> load_embedded();

}  // namespace couplet::firmware
