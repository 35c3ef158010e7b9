#include "host/run/deployment_info.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <utility>

#include "host/util/error.h"
#include "shared/core/crc32.h"
#include "shared/deploy/deployment.h"

namespace couplet::run {
namespace {

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw UserError(path + ": cannot read the agent binary");
  const std::streamoff size = in.tellg();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size > 0 ? size : 0));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw UserError(path + ": cannot read the agent binary");
  return bytes;
}

// Offset of the record (just after the single marker) in the binary's bytes.
std::size_t record_offset(const std::vector<std::uint8_t>& binary, const std::string& path) {
  std::vector<std::size_t> at;
  for (auto it = binary.begin();;) {
    it = std::search(it, binary.end(), std::begin(deploy::kMarker), std::end(deploy::kMarker));
    if (it == binary.end()) break;
    at.push_back(static_cast<std::size_t>(it - binary.begin()));
    ++it;
  }
  if (at.size() != 1)
    throw UserError(path + ": not a couplet-agent binary (" + std::to_string(at.size()) +
                    " deployment markers, expected 1)");
  if (binary.size() - at[0] < deploy::kBlockBytes)
    throw UserError(path + ": the deployment block is cut short");
  return at[0] + deploy::kMarkerBytes;
}

// The record in 8-byte aligned storage, as DeploymentView wants it.
struct AlignedRecord {
  std::vector<std::uint64_t> words;
  [[nodiscard]] std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(words.data()); }
  [[nodiscard]] std::size_t size() const { return words.size() * 8; }
};

AlignedRecord copy_record(const std::vector<std::uint8_t>& binary, std::size_t offset) {
  AlignedRecord r;
  r.words.resize((deploy::kBlockBytes - deploy::kMarkerBytes) / 8);
  std::memcpy(r.data(), binary.data() + offset, r.size());
  return r;
}

std::string name(const char* field, std::size_t size) {
  return std::string(deploy::name_view(field, size));
}

void put_name(char* field, std::size_t size, const std::string& value) {
  std::memset(field, 0, size);
  std::memcpy(field, value.data(), std::min(value.size(), size - 1));
}

// Every agent's public key, then the host's: equal in every record of one deployment.
std::vector<std::uint8_t> public_keys(const deploy::DeploymentView& d) {
  std::vector<std::uint8_t> out;
  for (std::size_t a = 0; a < d.agent_count(); ++a)
    out.insert(out.end(), d.public_key(a).begin(), d.public_key(a).end());
  out.insert(out.end(), d.host_public_key().begin(), d.host_public_key().end());
  return out;
}

}  // namespace

DeploymentInfo read_deployment(const std::vector<deploy::AgentBinary>& binaries) {
  if (binaries.empty()) throw UserError("no agent binaries to run");
  DeploymentInfo info;
  std::vector<bool> seen;
  std::vector<std::uint8_t> table_keys;  // every agent's public key, then the host's
  for (const auto& b : binaries) {
    const auto bytes = read_bytes(b.path);
    AlignedRecord rec = copy_record(bytes, record_offset(bytes, b.path));
    const auto view = deploy::DeploymentView::from_bytes({rec.data(), rec.size()});
    if (!view.ok())
      throw UserError(b.path +
                      ": embedded deployment record is invalid: " + to_string(view.status()));
    const auto& d = *view;
    const std::vector<std::uint8_t> keys = public_keys(d);
    if (info.agents.empty()) {
      table_keys = keys;
      info.tick = d.header().tick;
      info.control_host = name(d.header().control_host, deploy::kHostBytes);
      info.control_port = d.header().control_port;
      for (std::size_t g = 0; g < d.group_count(); ++g)
        info.groups.push_back(name(d.group(g).name, deploy::kNameBytes));
      info.agents.resize(d.agent_count());
      seen.assign(d.agent_count(), false);
      for (std::uint16_t a = 0; a < d.agent_count(); ++a) {
        const auto& p = d.peer(a);
        DeployedAgent& da = info.agents[a];
        da.id = name(p.id, deploy::kNameBytes);
        da.index = a;
        da.group = p.group;
        da.group_name = info.groups[p.group];
        da.host = name(p.host, deploy::kHostBytes);
        da.port = p.port;
        std::memcpy(da.public_key.bytes.data(), d.public_key(a).data(), deploy::kKeyBytes);
        if (d.revoked(a))
          throw UserError(b.path + ": agent '" + da.id +
                          "' is revoked in this deployment; a run needs every agent");
      }
    } else if (keys != table_keys || d.agent_count() != info.agents.size()) {
      throw UserError(b.path + ": belongs to another deployment (different agent table or keys)");
    }
    const std::uint16_t self = d.self();
    if (seen[self]) throw UserError(b.path + ": agent " + info.agents[self].id + " given twice");
    seen[self] = true;
    info.agents[self].path = b.path;
    if (info.agents[self].id != b.id)
      throw UserError(b.path + ": holds agent '" + info.agents[self].id + "', expected '" + b.id +
                      "'");
  }
  for (std::size_t a = 0; a < seen.size(); ++a)
    if (!seen[a]) throw UserError("no binary for agent '" + info.agents[a].id + "'");
  const std::string dir = std::filesystem::path(binaries.front().path).parent_path().string();
  info.host_identity = deploy::read_host_key(dir.empty() ? "." : dir);
  if (!std::equal(info.host_identity.public_key.bytes.begin(),
                  info.host_identity.public_key.bytes.end(), table_keys.end() - deploy::kKeyBytes))
    throw UserError(dir + "/" + deploy::kHostKeyFile +
                    ": not the host key this deployment's agents expect (deployed again?)");
  return info;
}

namespace {

// The kernel's ephemeral range (ip_local_port_range), where outgoing connections get their
// local ports; [32768, 60999] when it cannot be read.
std::pair<int, int> ephemeral_range() {
  std::ifstream in("/proc/sys/net/ipv4/ip_local_port_range");
  int low = 0, high = 0;
  if (in >> low >> high && low > 0 && low <= high && high <= 65535) return {low, high};
  return {32768, 60999};
}

// A socket bound to 127.0.0.1:port, or -1 when the port is taken.
int bind_loopback(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

std::vector<std::uint16_t> pick_free_ports(std::size_t n) {
  // Below the ephemeral range: the agents' and tests' own outgoing connections (every dial takes
  // an ephemeral local port) can then never take a listening port between this pick and the
  // agent's bind. Where to start in that range is random, so runs side by side rarely meet.
  const int low = ephemeral_range().first;
  const int first = 10000, last = low - 1;
  std::vector<int> fds;
  std::vector<std::uint16_t> ports;
  if (last - first + 1 >= static_cast<int>(4 * n)) {
    const int span = last - first + 1;
    std::random_device seed;
    int at = std::uniform_int_distribution<int>(0, span - 1)(seed);
    for (int tried = 0; tried < span && ports.size() < n; ++tried, at = (at + 1) % span) {
      const auto port = static_cast<std::uint16_t>(first + at);
      const int fd = bind_loopback(port);  // kept open until all are picked: all different
      if (fd < 0) continue;
      fds.push_back(fd);
      ports.push_back(port);
    }
  }
  for (int fd : fds) ::close(fd);
  if (ports.size() != n)
    throw UserError("cannot find " + std::to_string(n) + " free TCP ports on 127.0.0.1 below " +
                    std::to_string(low));
  return ports;
}

void assign_loopback_ports(DeploymentInfo& info, const std::vector<std::uint16_t>& agent_ports,
                           std::uint16_t control_port) {
  if (agent_ports.size() != info.agents.size()) throw UserError("one port per agent expected");
  for (auto& a : info.agents) {
    auto bytes = read_bytes(a.path);
    const std::size_t offset = record_offset(bytes, a.path);
    AlignedRecord rec = copy_record(bytes, offset);
    auto* h = reinterpret_cast<deploy::Header*>(rec.data());
    if (h->total_size > rec.size() || h->agent_count != info.agents.size())
      throw UserError(a.path + ": embedded deployment record is invalid");
    h->control_port = control_port;
    put_name(h->control_host, deploy::kHostBytes, "127.0.0.1");
    auto* peers = reinterpret_cast<deploy::PeerEntry*>(rec.data() + h->peers_offset);
    for (std::size_t i = 0; i < info.agents.size(); ++i) {
      peers[i].port = agent_ports[i];
      put_name(peers[i].host, deploy::kHostBytes, "127.0.0.1");
    }
    h->crc = 0;
    h->crc = crc32(std::span<const std::uint8_t>(rec.data(), h->total_size));
    if (!deploy::DeploymentView::from_bytes({rec.data(), rec.size()}).ok())
      throw UserError(a.path + ": cannot rewrite the deployment record");
    std::fstream out(a.path, std::ios::binary | std::ios::in | std::ios::out);
    out.seekp(static_cast<std::streamoff>(offset));
    out.write(reinterpret_cast<const char*>(rec.data()),
              static_cast<std::streamsize>(h->total_size));
    if (!out) throw UserError(a.path + ": cannot rewrite the deployment record");
  }
  for (std::size_t i = 0; i < info.agents.size(); ++i) {
    info.agents[i].port = agent_ports[i];
    info.agents[i].host = "127.0.0.1";
  }
  info.control_port = control_port;
  info.control_host = "127.0.0.1";
}

}  // namespace couplet::run
