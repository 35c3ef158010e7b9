// Writes per-agent executables: copies of the built couplet-agent with each agent's deployment
// record patched into its reserved block (docs/design.md §2: couplet deploy).
#pragma once

#include <string>
#include <vector>

#include "host/deploy/record_writer.h"
#include "shared/wire/handshake.h"

namespace couplet::deploy {

struct AgentBinary {
  std::string id;    // agent id = file name in the output directory
  std::string path;  // where it was written
};

// The couplet-agent next to the running couplet binary (same build), or $COUPLET_AGENT.
// Throws UserError when neither exists.
[[nodiscard]] std::string find_agent_binary();

// Writes `dir/<peers[record.agent_index].id>` for every record, mode 0700 (it holds the agent's
// secret key: only its owner may read it, and run it). Throws UserError when the directory
// cannot be created or written.
std::vector<AgentBinary> write_agents(const std::string& dir, const std::string& agent_binary,
                                      const std::vector<RecordInput>& records);

// The host's key file beside the binaries: "couplet-host-key-v1" and the secret key in hex on
// the next line, mode 0600.
inline constexpr const char* kHostKeyFile = "host.key";

// Writes dir/host.key and returns its path. Throws UserError on I/O failure.
std::string write_host_key(const std::string& dir, const wire::KeyPair& host);

// Reads dir/host.key. Throws UserError when it is missing, malformed, or readable by anyone but
// its owner.
[[nodiscard]] wire::KeyPair read_host_key(const std::string& dir);

}  // namespace couplet::deploy
