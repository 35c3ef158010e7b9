// `couplet deploy`: from a scenario and its built models, one self-contained agent binary per
// agent (its group's image, the images of the tasks it may inherit, identity, peer table and the
// deployment key baked in).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "host/build/pipeline.h"
#include "host/deploy/agents.h"
#include "host/deploy/record_writer.h"
#include "host/scenario/scenario.h"

namespace couplet::deploy {

struct DeployOptions {
  std::string agent_binary;          // empty: find_agent_binary()
  std::string host = "127.0.0.1";    // every agent's address (one host: loopback)
  std::vector<std::uint16_t> ports;  // per agent (scenario order); empty: base_port + index
  std::uint16_t base_port = 47100;
  std::string control_host = "127.0.0.1";
  std::uint16_t control_port = 47099;
  bool random_key = true;  // false: use `key`
  std::array<std::uint8_t, kKeyBytes> key{};
};

struct Deployment {
  std::string dir;
  std::vector<AgentBinary> agents;  // scenario order
  std::vector<std::uint16_t> ports;
  std::uint16_t control_port = 0;
  std::array<std::uint8_t, kKeyBytes> key{};
  std::vector<RecordInput> records;
};

// The records alone (no files): what each agent's binary will hold.
[[nodiscard]] std::vector<RecordInput> make_records(const scenario::Scenario& scenario,
                                                    const build::BuildResult& models,
                                                    const DeployOptions& options,
                                                    const std::array<std::uint8_t, kKeyBytes>& key);

// Writes dir/<agent-id> for every agent. Throws UserError on bad input or I/O failure.
Deployment deploy_scenario(const scenario::Scenario& scenario, const build::BuildResult& models,
                           const std::string& dir, const DeployOptions& options);

}  // namespace couplet::deploy
