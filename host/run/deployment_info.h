// What the host needs to know about a deployment on disk before it runs it: each binary's
// identity, group, port and the shared key, read back from the records baked into the binaries;
// and, for a run on one machine, fresh loopback ports patched into every record.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/deploy/agents.h"
#include "shared/wire/frame.h"

namespace couplet::run {

struct DeployedAgent {
  std::string id;
  std::string path;
  std::uint16_t index = 0;
  std::uint8_t group = 0;  // index in the record's group table
  std::string group_name;
  std::string host;
  std::uint16_t port = 0;
};

struct DeploymentInfo {
  std::vector<DeployedAgent> agents;  // by deployment index
  std::vector<std::string> groups;    // the record's group names, by group index
  wire::Key key;
  float tick = 0.5f;  // seconds
  std::string control_host;
  std::uint16_t control_port = 0;
};

// Reads and validates the record of every binary. Throws UserError when a binary has no valid
// record, or the records do not form one deployment (different keys or agent tables, an index
// missing or given twice).
[[nodiscard]] DeploymentInfo read_deployment(const std::vector<deploy::AgentBinary>& binaries);

// Free TCP ports on 127.0.0.1 (bound to port 0, read back, closed), all different. Another process
// could take one before the agents bind it; the run then fails at boot with a clear message.
[[nodiscard]] std::vector<std::uint16_t> pick_free_ports(std::size_t n);

// Rewrites every binary's record in place: peer i listens on 127.0.0.1:agent_ports[i], the host
// on 127.0.0.1:control_port. Updates `info`. Throws UserError when a binary cannot be rewritten.
void assign_loopback_ports(DeploymentInfo& info, const std::vector<std::uint16_t>& agent_ports,
                           std::uint16_t control_port);

}  // namespace couplet::run
