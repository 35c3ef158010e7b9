// Builds the deployment record (shared/deploy/deployment.h) for one agent and patches it into a
// copy of the couplet-agent binary at the marker.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/deploy/deployment.h"

namespace couplet::deploy {

struct PeerInput {
  std::string id;
  std::string host;
  std::uint16_t port = 0;
  std::uint8_t group = 0;
  std::array<std::uint8_t, kKeyBytes> public_key{};  // all zero exactly when revoked
  bool revoked = false;
};

struct PropInput {
  std::string name;
  std::uint64_t provider_groups = 0;
};

struct GroupInput {
  std::string name;
  float speed = 1.0f;
  std::int32_t importance = 0;
  std::uint32_t inherits = 0;
  std::uint32_t image_index = kNoImage;
};

struct RecordInput {
  std::uint16_t agent_index = 0;
  std::string control_host;
  std::uint16_t control_port = 0;
  float horizon = 30.0f;
  float ultimate_time = 60.0f;
  float suffix_weight = 1.0f;
  float help_weight = 1.0f;
  float tick = 0.5f;
  std::array<std::uint8_t, kKeyBytes> secret_key{};       // this agent's own, nobody else's
  std::array<std::uint8_t, kKeyBytes> host_public_key{};  // the control host's
  std::vector<PeerInput> peers;
  std::vector<PropInput> props;
  std::vector<GroupInput> groups;
  std::vector<std::vector<std::uint8_t>> images;
};

// Throws couplet::UserError when a name is too long or the record does not fit the block.
[[nodiscard]] std::vector<std::uint8_t> write_record(const RecordInput& input);

// Finds the single marker in `binary` and writes `record` after it. Throws UserError when the
// binary has no marker, more than one, or the record does not fit the reserved block.
void patch_binary(std::vector<std::uint8_t>& binary, const std::vector<std::uint8_t>& record);

// Returns the record bytes embedded in `binary` (after the marker), or throws UserError.
[[nodiscard]] std::vector<std::uint8_t> extract_record(const std::vector<std::uint8_t>& binary);

}  // namespace couplet::deploy
