// Writes per-agent executables: copies of the built couplet-agent with each agent's deployment
// record patched into its reserved block (docs/design.md §2: couplet deploy).
#pragma once

#include <string>
#include <vector>

#include "host/deploy/record_writer.h"

namespace couplet::deploy {

struct AgentBinary {
  std::string id;    // agent id = file name in the output directory
  std::string path;  // where it was written
};

// The couplet-agent next to the running couplet binary (same build), or $COUPLET_AGENT.
// Throws UserError when neither exists.
[[nodiscard]] std::string find_agent_binary();

// Writes `dir/<peers[record.agent_index].id>` for every record, mode 0755. Throws UserError when
// the directory cannot be created or written.
std::vector<AgentBinary> write_agents(const std::string& dir, const std::string& agent_binary,
                                      const std::vector<RecordInput>& records);

}  // namespace couplet::deploy
