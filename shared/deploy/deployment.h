// The deployment record `couplet deploy` bakes into every agent binary: the agent's identity and
// its own X25519 secret key (no other agent's), the peer table with every agent's public key, the
// host's public key, the global proposition table, the group table and the model images the agent
// may run. It sits in a reserved, fixed-size block of the binary found by a marker; the firmware
// reads it in place at boot, without allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "shared/core/capacity.h"
#include "shared/core/status.h"

namespace couplet::deploy {

inline constexpr std::size_t kBlockBytes = 512 * 1024;  // reserved in every couplet-agent binary
inline constexpr std::size_t kMarkerBytes = 16;
inline constexpr std::size_t kKeyBytes = 32;
inline constexpr std::size_t kNameBytes = 24;  // NUL-padded ids and names
inline constexpr std::size_t kHostBytes = 40;  // NUL-padded host name or address
inline constexpr std::size_t kMaxImages = kMaxGroups;
inline constexpr std::uint32_t kVersion = 2;

// The marker bytes in the binary; the record follows it. The firmware never needs the marker
// (it reads the block it owns), so it appears exactly once in an agent binary.
inline constexpr unsigned char kMarker[kMarkerBytes] = {'C', 'O', 'U', 'P', 'L', 'E', 'T',  '-',
                                                        'D', 'E', 'P', 'L', 'O', 'Y', 0x01, 0x7e};

inline constexpr std::uint8_t kPeerRevoked = 0x01;  // left out by `couplet deploy --revoke`

struct PeerEntry {
  char id[kNameBytes];
  char host[kHostBytes];
  std::uint16_t port;
  std::uint8_t group;
  std::uint8_t flags;  // kPeerRevoked
  std::uint32_t reserved;
  std::uint8_t public_key[kKeyBytes];  // X25519; all zero exactly when revoked
};
static_assert(sizeof(PeerEntry) == 104);

struct PropEntry {
  char name[kNameBytes];
  std::uint64_t provider_groups;  // bit g: group g's partial workspace has a region labelled so
};
static_assert(sizeof(PropEntry) == 32);

struct GroupEntry {
  char name[kNameBytes];
  float speed;
  std::int32_t importance;
  std::uint32_t inherits;     // bit g: agents of this group may take over group g's task
  std::uint32_t image_index;  // index into the images of this record, or kNoImage
};
static_assert(sizeof(GroupEntry) == 40);
inline constexpr std::uint32_t kNoImage = 0xFFFFFFFFu;

struct ImageEntry {
  std::uint32_t offset;  // from the start of the record
  std::uint32_t size;
};

// Fixed part of the record; tables follow at the offsets it gives.
struct Header {
  std::uint32_t version;
  std::uint32_t total_size;  // bytes of the record, header included
  std::uint32_t crc;         // CRC-32 of the record with this field zeroed
  std::uint16_t agent_index;
  std::uint16_t agent_count;
  std::uint16_t group_count;
  std::uint16_t prop_count;
  std::uint16_t image_count;
  std::uint16_t control_port;  // host control/trace port (0 = none)
  // Run parameters of the scenario (seconds, except the two weights).
  float horizon;        // T_H
  float ultimate_time;  // T_u
  float suffix_weight;  // α
  float help_weight;    // β
  float tick;           // lockstep tick length
  char control_host[kHostBytes];
  std::uint8_t secret_key[kKeyBytes];       // this agent's own X25519 secret key
  std::uint8_t host_public_key[kKeyBytes];  // the control host's X25519 public key
  std::uint32_t peers_offset;               // agent_count PeerEntry
  std::uint32_t props_offset;               // prop_count PropEntry
  std::uint32_t groups_offset;              // group_count GroupEntry
  std::uint32_t images_offset;              // image_count ImageEntry
};

// A validated, read-only view of a record inside a block.
class DeploymentView {
 public:
  // Validates `record` (everything after the marker): version, sizes, CRC, every count within
  // its capacity (before anything is sized by it), every table and image range within the
  // record, indices in range, the agent itself not revoked and every live peer with a key.
  // kCapacityExceeded for a count above its capacity (first_count_over_capacity names it).
  [[nodiscard]] static Result<DeploymentView> from_bytes(std::span<const std::uint8_t> record);

  [[nodiscard]] const Header& header() const { return *header_; }
  [[nodiscard]] std::uint16_t self() const { return header_->agent_index; }
  [[nodiscard]] std::uint16_t agent_count() const { return header_->agent_count; }
  [[nodiscard]] const PeerEntry& peer(std::size_t i) const { return peers_[i]; }
  [[nodiscard]] std::size_t prop_count() const { return header_->prop_count; }
  [[nodiscard]] const PropEntry& prop(std::size_t i) const { return props_[i]; }
  [[nodiscard]] std::size_t group_count() const { return header_->group_count; }
  [[nodiscard]] const GroupEntry& group(std::size_t i) const { return groups_[i]; }
  [[nodiscard]] std::size_t image_count() const { return header_->image_count; }
  [[nodiscard]] std::span<const std::uint8_t> image(std::size_t i) const;
  [[nodiscard]] std::span<const std::uint8_t, kKeyBytes> secret_key() const {
    return std::span<const std::uint8_t, kKeyBytes>(header_->secret_key, kKeyBytes);
  }
  [[nodiscard]] std::span<const std::uint8_t, kKeyBytes> host_public_key() const {
    return std::span<const std::uint8_t, kKeyBytes>(header_->host_public_key, kKeyBytes);
  }
  [[nodiscard]] std::span<const std::uint8_t, kKeyBytes> public_key(std::size_t i) const {
    return std::span<const std::uint8_t, kKeyBytes>(peers_[i].public_key, kKeyBytes);
  }
  [[nodiscard]] bool revoked(std::size_t i) const { return (peers_[i].flags & kPeerRevoked) != 0; }

 private:
  const std::uint8_t* base_ = nullptr;
  const Header* header_ = nullptr;
  const PeerEntry* peers_ = nullptr;
  const PropEntry* props_ = nullptr;
  const GroupEntry* groups_ = nullptr;
  const ImageEntry* images_ = nullptr;
};

// A count of the record and the capacity it exceeds.
struct CountOverCapacity {
  const char* field;  // e.g. "agent_count"
  std::size_t value;
  std::size_t capacity;
};

// The first of the header's counts (agent_count, group_count, prop_count, image_count) above its
// capacity (kMaxAgents, kMaxGroups, kMaxPropositions, kMaxImages), if any.
[[nodiscard]] std::optional<CountOverCapacity> first_count_over_capacity(const Header& header);

// The NUL-padded name as a view (up to the first NUL or the field's size).
[[nodiscard]] std::string_view name_view(const char* field, std::size_t size);

}  // namespace couplet::deploy
