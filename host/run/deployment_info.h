// What the host needs to know about a deployment on disk before it runs it: each binary's
// identity, group, port and public key, read back from the records baked into the binaries, and
// the host's own key pair from the host.key beside them; and, for a run on one machine, fresh
// loopback ports patched into every record.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/deploy/agents.h"
#include "shared/wire/handshake.h"

namespace couplet::run {

struct DeployedAgent {
  std::string id;
  std::string path;
  std::uint16_t index = 0;
  std::uint8_t group = 0;  // index in the record's group table
  std::string group_name;
  std::string host;
  std::uint16_t port = 0;
  wire::PublicKey public_key;  // from the peer table: what its control handshake must prove
};

struct DeploymentInfo {
  std::vector<DeployedAgent> agents;  // by deployment index
  std::vector<std::string> groups;    // the record's group names, by group index
  wire::KeyPair host_identity;        // from host.key; its public key is the one the records name
  float tick = 0.5f;                  // seconds
  std::string control_host;
  std::uint16_t control_port = 0;
};

// Reads and validates the record of every binary, and the host.key in the first binary's folder.
// Throws UserError when a binary has no valid record, the records do not form one deployment
// (different agent tables, public keys or host keys, an index missing or given twice), an agent
// is revoked (a run needs every agent), or host.key is missing, not private or not the key the
// records name.
[[nodiscard]] DeploymentInfo read_deployment(const std::vector<deploy::AgentBinary>& binaries);

// Free TCP ports on 127.0.0.1, all different, below the kernel's ephemeral range (so no outgoing
// connection can take one before the agents bind it), from a random start. Another listener
// could still take one first; the run then fails at boot with a clear message.
[[nodiscard]] std::vector<std::uint16_t> pick_free_ports(std::size_t n);

// Rewrites every binary's record in place: peer i listens on 127.0.0.1:agent_ports[i], the host
// on 127.0.0.1:control_port. Updates `info`. Throws UserError when a binary cannot be rewritten.
void assign_loopback_ports(DeploymentInfo& info, const std::vector<std::uint16_t>& agent_ports,
                           std::uint16_t control_port);

}  // namespace couplet::run
