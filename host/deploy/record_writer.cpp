#include "host/deploy/record_writer.h"

#include <algorithm>
#include <cstring>

#include "host/util/error.h"
#include "shared/core/crc32.h"
#include "shared/logic/guard.h"

namespace couplet::deploy {
namespace {

void put_name(char* field, std::size_t size, const std::string& value, const char* what) {
  if (value.size() >= size)
    throw UserError(std::string(what) + " '" + value + "' is longer than " +
                    std::to_string(size - 1) + " characters");
  std::memset(field, 0, size);
  std::memcpy(field, value.data(), value.size());
}

std::size_t align8(std::size_t n) {
  return (n + 7) & ~std::size_t{7};
}

template <class T>
void put(std::vector<std::uint8_t>& out, std::size_t at, const T& value) {
  std::memcpy(out.data() + at, &value, sizeof(T));
}

std::vector<std::size_t> find_markers(const std::vector<std::uint8_t>& binary) {
  std::vector<std::size_t> at;
  auto it = binary.begin();
  while (true) {
    it = std::search(it, binary.end(), std::begin(kMarker), std::end(kMarker));
    if (it == binary.end()) break;
    at.push_back(static_cast<std::size_t>(it - binary.begin()));
    ++it;
  }
  return at;
}

}  // namespace

std::vector<std::uint8_t> write_record(const RecordInput& in) {
  if (in.peers.empty() || in.agent_index >= in.peers.size())
    throw UserError("deployment has no agent " + std::to_string(in.agent_index));
  if (in.groups.empty() || in.groups.size() > kMaxGroups)
    throw UserError("a deployment holds 1 to " + std::to_string(kMaxGroups) + " groups, not " +
                    std::to_string(in.groups.size()));
  if (in.images.size() > kMaxImages) throw UserError("too many model images in one deployment");
  if (in.peers.size() > kMaxAgents || in.props.size() > static_cast<std::size_t>(kMaxPropositions))
    throw UserError("a deployment holds at most " + std::to_string(kMaxAgents) + " agents and " +
                    std::to_string(kMaxPropositions) + " propositions");

  std::size_t size = align8(sizeof(Header));
  const std::size_t peers_at = size;
  size = align8(size + in.peers.size() * sizeof(PeerEntry));
  const std::size_t props_at = size;
  size = align8(size + in.props.size() * sizeof(PropEntry));
  const std::size_t groups_at = size;
  size = align8(size + in.groups.size() * sizeof(GroupEntry));
  const std::size_t images_at = size;
  size = align8(size + in.images.size() * sizeof(ImageEntry));
  std::vector<std::size_t> image_at;
  for (const auto& img : in.images) {
    image_at.push_back(size);
    size = align8(size + img.size());
  }
  if (size > kBlockBytes - kMarkerBytes)
    throw UserError("deployment record needs " + std::to_string(size) +
                    " bytes; the agent binary reserves " +
                    std::to_string(kBlockBytes - kMarkerBytes) + " (deploy::kBlockBytes)");

  std::vector<std::uint8_t> out(size, 0);
  Header h{};
  h.version = kVersion;
  h.total_size = static_cast<std::uint32_t>(size);
  h.agent_index = in.agent_index;
  h.agent_count = static_cast<std::uint16_t>(in.peers.size());
  h.group_count = static_cast<std::uint16_t>(in.groups.size());
  h.prop_count = static_cast<std::uint16_t>(in.props.size());
  h.image_count = static_cast<std::uint16_t>(in.images.size());
  h.control_port = in.control_port;
  h.horizon = in.horizon;
  h.ultimate_time = in.ultimate_time;
  h.suffix_weight = in.suffix_weight;
  h.help_weight = in.help_weight;
  h.tick = in.tick;
  put_name(h.control_host, kHostBytes, in.control_host.empty() ? "127.0.0.1" : in.control_host,
           "control host");
  std::memcpy(h.secret_key, in.secret_key.data(), kKeyBytes);
  std::memcpy(h.host_public_key, in.host_public_key.data(), kKeyBytes);
  h.peers_offset = static_cast<std::uint32_t>(peers_at);
  h.props_offset = static_cast<std::uint32_t>(props_at);
  h.groups_offset = static_cast<std::uint32_t>(groups_at);
  h.images_offset = static_cast<std::uint32_t>(images_at);

  for (std::size_t i = 0; i < in.peers.size(); ++i) {
    PeerEntry p{};
    put_name(p.id, kNameBytes, in.peers[i].id, "agent id");
    put_name(p.host, kHostBytes, in.peers[i].host, "host");
    p.port = in.peers[i].port;
    p.group = in.peers[i].group;
    p.flags = in.peers[i].revoked ? kPeerRevoked : 0;
    if (!in.peers[i].revoked) std::memcpy(p.public_key, in.peers[i].public_key.data(), kKeyBytes);
    put(out, peers_at + i * sizeof(PeerEntry), p);
  }
  for (std::size_t i = 0; i < in.props.size(); ++i) {
    PropEntry p{};
    put_name(p.name, kNameBytes, in.props[i].name, "proposition");
    p.provider_groups = in.props[i].provider_groups;
    put(out, props_at + i * sizeof(PropEntry), p);
  }
  for (std::size_t i = 0; i < in.groups.size(); ++i) {
    GroupEntry g{};
    put_name(g.name, kNameBytes, in.groups[i].name, "group name");
    g.speed = in.groups[i].speed;
    g.importance = in.groups[i].importance;
    g.inherits = in.groups[i].inherits;
    g.image_index = in.groups[i].image_index;
    put(out, groups_at + i * sizeof(GroupEntry), g);
  }
  for (std::size_t i = 0; i < in.images.size(); ++i) {
    ImageEntry e{static_cast<std::uint32_t>(image_at[i]),
                 static_cast<std::uint32_t>(in.images[i].size())};
    put(out, images_at + i * sizeof(ImageEntry), e);
    std::memcpy(out.data() + image_at[i], in.images[i].data(), in.images[i].size());
  }
  put(out, 0, h);
  const std::uint32_t crc = crc32(out);  // crc field is still zero here
  std::memcpy(out.data() + offsetof(Header, crc), &crc, sizeof crc);
  return out;
}

void patch_binary(std::vector<std::uint8_t>& binary, const std::vector<std::uint8_t>& record) {
  const auto at = find_markers(binary);
  if (at.empty()) throw UserError("the agent binary has no deployment block (marker not found)");
  if (at.size() > 1)
    throw UserError("the agent binary has " + std::to_string(at.size()) +
                    " deployment markers; expected exactly one");
  if (record.size() > kBlockBytes - kMarkerBytes || at[0] + kBlockBytes > binary.size())
    throw UserError("deployment record of " + std::to_string(record.size()) +
                    " bytes does not fit the agent binary's reserved block");
  std::fill(binary.begin() + static_cast<std::ptrdiff_t>(at[0] + kMarkerBytes),
            binary.begin() + static_cast<std::ptrdiff_t>(at[0] + kBlockBytes), 0);
  std::copy(record.begin(), record.end(),
            binary.begin() + static_cast<std::ptrdiff_t>(at[0] + kMarkerBytes));
}

std::vector<std::uint8_t> extract_record(const std::vector<std::uint8_t>& binary) {
  const auto at = find_markers(binary);
  if (at.size() != 1) throw UserError("not a couplet-agent binary (deployment marker not found)");
  const std::size_t begin = at[0] + kMarkerBytes;
  const std::size_t end = std::min(binary.size(), at[0] + kBlockBytes);
  return {binary.begin() + static_cast<std::ptrdiff_t>(begin),
          binary.begin() + static_cast<std::ptrdiff_t>(end)};
}

}  // namespace couplet::deploy
