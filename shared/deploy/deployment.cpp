#include "shared/deploy/deployment.h"

#include <cstring>

#include "shared/core/crc32.h"
#include "shared/logic/guard.h"

namespace couplet::deploy {
namespace {

bool range_ok(std::size_t offset, std::size_t count, std::size_t elem, std::size_t total) {
  if (offset > total) return false;
  if (elem != 0 && count > (total - offset) / elem) return false;
  return true;
}

bool aligned(std::uint32_t offset) {
  return offset % 8 == 0;
}

bool name_ok(const char* field, std::size_t size) {
  // Must be NUL-terminated within the field and non-empty.
  return field[0] != '\0' && std::memchr(field, '\0', size) != nullptr;
}

bool all_zero(const std::uint8_t* bytes, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (bytes[i] != 0) return false;
  return true;
}

// Every live peer has a public key, a revoked one none; the agent itself is not revoked.
Status check_keys(const Header& h, const PeerEntry* peers) {
  for (std::size_t i = 0; i < h.agent_count; ++i) {
    const PeerEntry& p = peers[i];
    if ((p.flags & ~kPeerRevoked) != 0) return Status::kCorrupt;
    const bool revoked = (p.flags & kPeerRevoked) != 0;
    if (revoked != all_zero(p.public_key, kKeyBytes)) return Status::kCorrupt;
  }
  if ((peers[h.agent_index].flags & kPeerRevoked) != 0) return Status::kUnauthenticated;
  if (all_zero(h.secret_key, kKeyBytes) || all_zero(h.host_public_key, kKeyBytes))
    return Status::kCorrupt;
  return Status::kOk;
}

}  // namespace

std::optional<CountOverCapacity> first_count_over_capacity(const Header& h) {
  if (h.agent_count > kMaxAgents)
    return CountOverCapacity{"agent_count", h.agent_count, kMaxAgents};
  if (h.group_count > kMaxGroups)
    return CountOverCapacity{"group_count", h.group_count, kMaxGroups};
  constexpr auto kMaxProps = static_cast<std::size_t>(kMaxPropositions);
  if (h.prop_count > kMaxProps) return CountOverCapacity{"prop_count", h.prop_count, kMaxProps};
  if (h.image_count > kMaxImages)
    return CountOverCapacity{"image_count", h.image_count, kMaxImages};
  return std::nullopt;
}

std::string_view name_view(const char* field, std::size_t size) {
  const void* nul = std::memchr(field, '\0', size);
  return {field, nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - field) : size};
}

Result<DeploymentView> DeploymentView::from_bytes(std::span<const std::uint8_t> record) {
  if (record.size() < sizeof(Header)) return Status::kTruncated;
  if (reinterpret_cast<std::uintptr_t>(record.data()) % alignof(Header) != 0)
    return Status::kInvalidArgument;
  const auto* h = reinterpret_cast<const Header*>(record.data());
  if (h->version != kVersion) return Status::kBadVersion;
  if (h->total_size < sizeof(Header) || h->total_size > record.size()) return Status::kTruncated;
  const std::size_t total = h->total_size;

  // CRC over the record with the crc field taken as zero.
  const std::size_t crc_at = offsetof(Header, crc);
  std::uint32_t crc = crc32(record.first(crc_at));
  const std::uint8_t zeros[4] = {0, 0, 0, 0};
  crc = crc32(std::span<const std::uint8_t>(zeros, 4), crc);
  crc = crc32(record.subspan(crc_at + 4, total - crc_at - 4), crc);
  if (crc != h->crc) return Status::kBadChecksum;

  // Capacities first: every table below (and the firmware's per-agent tables) is sized by these.
  if (first_count_over_capacity(*h)) return Status::kCapacityExceeded;
  if (h->agent_count == 0 || h->agent_index >= h->agent_count) return Status::kCorrupt;
  if (h->group_count == 0) return Status::kCorrupt;
  if (!aligned(h->peers_offset) || !aligned(h->props_offset) || !aligned(h->groups_offset) ||
      !aligned(h->images_offset))
    return Status::kCorrupt;
  if (!range_ok(h->peers_offset, h->agent_count, sizeof(PeerEntry), total) ||
      !range_ok(h->props_offset, h->prop_count, sizeof(PropEntry), total) ||
      !range_ok(h->groups_offset, h->group_count, sizeof(GroupEntry), total) ||
      !range_ok(h->images_offset, h->image_count, sizeof(ImageEntry), total))
    return Status::kOutOfRange;
  if (std::memchr(h->control_host, '\0', kHostBytes) == nullptr) return Status::kCorrupt;
  if (!(h->horizon > 0.0f) || !(h->ultimate_time > 0.0f) || !(h->tick > 0.0f) ||
      !(h->suffix_weight >= 0.0f) || !(h->help_weight >= 0.0f))
    return Status::kCorrupt;

  DeploymentView v;
  v.base_ = record.data();
  v.header_ = h;
  v.peers_ = reinterpret_cast<const PeerEntry*>(record.data() + h->peers_offset);
  v.props_ = reinterpret_cast<const PropEntry*>(record.data() + h->props_offset);
  v.groups_ = reinterpret_cast<const GroupEntry*>(record.data() + h->groups_offset);
  v.images_ = reinterpret_cast<const ImageEntry*>(record.data() + h->images_offset);

  for (std::size_t i = 0; i < h->agent_count; ++i) {
    const PeerEntry& p = v.peers_[i];
    if (!name_ok(p.id, kNameBytes) || std::memchr(p.host, '\0', kHostBytes) == nullptr)
      return Status::kCorrupt;
    if (p.group >= h->group_count) return Status::kOutOfRange;
  }
  COUPLET_TRY(check_keys(*h, v.peers_));
  for (std::size_t i = 0; i < h->prop_count; ++i)
    if (!name_ok(v.props_[i].name, kNameBytes)) return Status::kCorrupt;
  for (std::size_t i = 0; i < h->group_count; ++i) {
    const GroupEntry& g = v.groups_[i];
    if (!name_ok(g.name, kNameBytes)) return Status::kCorrupt;
    if (g.image_index != kNoImage && g.image_index >= h->image_count) return Status::kOutOfRange;
    if (!(g.speed > 0.0f)) return Status::kCorrupt;
  }
  for (std::size_t i = 0; i < h->image_count; ++i) {
    const ImageEntry& e = v.images_[i];
    if (!aligned(e.offset) || !range_ok(e.offset, e.size, 1, total) || e.size == 0)
      return Status::kOutOfRange;
  }
  // The agent's own group must have an image.
  if (v.groups_[v.peers_[h->agent_index].group].image_index == kNoImage) return Status::kCorrupt;
  return v;
}

std::span<const std::uint8_t> DeploymentView::image(std::size_t i) const {
  return {base_ + images_[i].offset, images_[i].size};
}

}  // namespace couplet::deploy
