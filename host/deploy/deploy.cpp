#include "host/deploy/deploy.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "host/build/product.h"
#include "host/util/error.h"
#include "shared/core/capacity.h"
#include "shared/wire/frame.h"

namespace couplet::deploy {

DeploymentKeys generate_keys(std::size_t agents) {
  if (wire::init() != Status::kOk) throw UserError("cannot initialise libsodium for the keys");
  DeploymentKeys k;
  k.host = wire::generate_keypair();
  for (std::size_t i = 0; i < agents; ++i) k.agents.push_back(wire::generate_keypair());
  return k;
}

void assign_keys(std::vector<RecordInput>& records, const DeploymentKeys& keys) {
  for (RecordInput& r : records) {
    if (r.peers.size() != keys.agents.size())
      throw UserError("deploy: " + std::to_string(keys.agents.size()) + " key pairs for " +
                      std::to_string(r.peers.size()) + " agents");
    r.secret_key = keys.agents.at(r.agent_index).secret_key.bytes;
    r.host_public_key = keys.host.public_key.bytes;
    for (std::size_t i = 0; i < r.peers.size(); ++i)
      r.peers[i].public_key = r.peers[i].revoked ? std::array<std::uint8_t, kKeyBytes>{}
                                                 : keys.agents[i].public_key.bytes;
  }
}

std::vector<RecordInput> make_records(const scenario::Scenario& s, const build::BuildResult& m,
                                      const DeployOptions& o, const DeploymentKeys& keys) {
  const std::size_t n = s.agent_count();
  if (n == 0) throw UserError(s.path + ": no agents to deploy");
  if (n > kMaxAgents)
    throw UserError(s.path + ": " + std::to_string(n) + " agents; a deployment holds at most " +
                    std::to_string(kMaxAgents) + " (kMaxAgents)");
  if (!o.ports.empty() && o.ports.size() != n)
    throw UserError("deploy: " + std::to_string(o.ports.size()) + " ports given for " +
                    std::to_string(n) + " agents");
  if (!o.hosts.empty() && o.hosts.size() != n)
    throw UserError("deploy: " + std::to_string(o.hosts.size()) + " hosts given for " +
                    std::to_string(n) + " agents");
  if (o.ports.empty() && o.base_port + n > 65535)
    throw UserError("deploy: base port " + std::to_string(o.base_port) + " leaves no room for " +
                    std::to_string(n) + " agents");
  if (s.groups.size() > kMaxGroups)
    throw UserError(s.path + ": at most " + std::to_string(kMaxGroups) + " groups can be deployed");

  RecordInput base;
  base.control_host = o.control_host;
  base.control_port = o.control_port;
  base.horizon = static_cast<float>(s.run.horizon);
  base.ultimate_time = static_cast<float>(s.run.ultimate_time);
  base.suffix_weight = static_cast<float>(s.run.suffix_weight);
  base.help_weight = static_cast<float>(s.run.help_weight);
  base.tick = static_cast<float>(s.run.tick);
  const std::set<std::string> revoked(o.revoke.begin(), o.revoke.end());
  base.peers.resize(n);
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
      const std::uint32_t i = build::agent_index(s, g, a);
      PeerInput& p = base.peers.at(i);
      p.id = s.groups[g].agents[a].id;
      p.host = o.hosts.empty() ? o.host : o.hosts[i];
      p.port = static_cast<std::uint16_t>(o.ports.empty() ? o.base_port + i : o.ports[i]);
      p.group = static_cast<std::uint8_t>(g);
      p.revoked = revoked.count(p.id) != 0;
    }
  for (const std::string& id : revoked)
    if (std::none_of(base.peers.begin(), base.peers.end(),
                     [&](const PeerInput& p) { return p.id == id; }))
      throw UserError("deploy: --revoke " + id + ": the scenario has no agent '" + id + "'");
  if (revoked.size() == n) throw UserError("deploy: every agent is revoked; nothing to deploy");
  for (const std::string& p : m.global_props)
    base.props.push_back({p, build::provider_groups(s, p)});

  std::vector<RecordInput> out;
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    // Its own group's image first, then the images of the tasks its agents may inherit.
    std::vector<std::size_t> carried = {g};
    for (const std::string& name : s.groups[g].inherits)
      for (std::size_t h = 0; h < s.groups.size(); ++h)
        if (s.groups[h].name == name &&
            std::find(carried.begin(), carried.end(), h) == carried.end())
          carried.push_back(h);
    RecordInput r = base;
    for (std::size_t h = 0; h < s.groups.size(); ++h) {
      GroupInput gi;
      gi.name = s.groups[h].name;
      gi.speed = static_cast<float>(s.groups[h].speed);
      gi.importance = s.groups[h].importance;
      for (const std::string& name : s.groups[h].inherits)
        for (std::size_t k = 0; k < s.groups.size(); ++k)
          if (s.groups[k].name == name) gi.inherits |= 1u << k;
      const auto it = std::find(carried.begin(), carried.end(), h);
      gi.image_index =
          it == carried.end() ? kNoImage : static_cast<std::uint32_t>(it - carried.begin());
      r.groups.push_back(gi);
    }
    for (std::size_t h : carried) r.images.push_back(m.groups[h].image);
    for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
      r.agent_index = static_cast<std::uint16_t>(build::agent_index(s, g, a));
      if (!r.peers[r.agent_index].revoked) out.push_back(r);
    }
  }
  std::sort(out.begin(), out.end(), [](const RecordInput& x, const RecordInput& y) {
    return x.agent_index < y.agent_index;
  });
  assign_keys(out, keys);
  return out;
}

Deployment deploy_scenario(const scenario::Scenario& s, const build::BuildResult& m,
                           const std::string& dir, const DeployOptions& o) {
  Deployment d;
  d.dir = dir;
  const DeploymentKeys keys = generate_keys(s.agent_count());
  d.records = make_records(s, m, o, keys);
  for (const auto& r : d.records) d.ports.push_back(r.peers[r.agent_index].port);
  d.control_port = o.control_port;
  d.host_public = keys.host.public_key;
  const std::string binary = o.agent_binary.empty() ? find_agent_binary() : o.agent_binary;
  d.agents = write_agents(dir, binary, d.records);
  for (const PeerInput& p : d.records.front().peers) {
    if (!p.revoked) continue;
    d.revoked.push_back(p.id);
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(dir) / p.id, ec);
    if (ec) throw UserError(dir + "/" + p.id + ": cannot remove the revoked agent's binary");
  }
  d.host_key_path = write_host_key(dir, keys.host);
  return d;
}

}  // namespace couplet::deploy
