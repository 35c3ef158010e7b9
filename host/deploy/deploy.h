// `couplet deploy`: from a scenario and its built models, one self-contained agent binary per
// agent (its group's image, the images of the tasks it may inherit, its identity and own secret
// key, the peer table with every agent's public key and the host's public key baked in), and the
// host's secret key beside them. Every deploy draws fresh key pairs.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "host/build/pipeline.h"
#include "host/deploy/agents.h"
#include "host/deploy/record_writer.h"
#include "host/scenario/scenario.h"
#include "shared/wire/handshake.h"

namespace couplet::deploy {

struct DeployOptions {
  std::string agent_binary;          // empty: find_agent_binary()
  std::string host = "127.0.0.1";    // every agent's address (one host: loopback)
  std::vector<std::string> hosts;    // per agent (scenario order); empty: `host` for all
  std::vector<std::uint16_t> ports;  // per agent (scenario order); empty: base_port + index
  std::uint16_t base_port = 47100;
  std::string control_host = "127.0.0.1";
  std::uint16_t control_port = 47099;
  // Agent ids left out: no binary, no key in anyone's peer table (every handshake claiming them
  // is refused), and the others' mesh is complete without them.
  std::vector<std::string> revoke;
};

// One X25519 key pair per agent (scenario order) and one for the host.
struct DeploymentKeys {
  wire::KeyPair host;
  std::vector<wire::KeyPair> agents;
};

// Fresh key pairs for `agents` agents and the host. Throws UserError if libsodium cannot start.
[[nodiscard]] DeploymentKeys generate_keys(std::size_t agents);

// Gives every record its own agent's secret key only, every peer entry its agent's public key
// (none for a revoked one) and the host's public key.
void assign_keys(std::vector<RecordInput>& records, const DeploymentKeys& keys);

struct Deployment {
  std::string dir;
  std::vector<AgentBinary> agents;  // scenario order
  std::vector<std::uint16_t> ports;
  std::uint16_t control_port = 0;
  std::string host_key_path;    // dir/host.key
  wire::PublicKey host_public;  // the host's public key (its secret is only in host.key)
  std::vector<std::string> revoked;
  std::vector<RecordInput> records;  // of the agents deployed (the revoked have none)
};

// The records alone (no files): what each deployed agent's binary will hold, keys assigned.
// Throws UserError when a revoked id is not an agent of the scenario, or all are revoked.
[[nodiscard]] std::vector<RecordInput> make_records(const scenario::Scenario& scenario,
                                                    const build::BuildResult& models,
                                                    const DeployOptions& options,
                                                    const DeploymentKeys& keys);

// Writes dir/<agent-id> (0700) for every agent not revoked, removes a revoked agent's binary
// left from an earlier deploy, and writes dir/host.key (0600). Throws UserError on bad input or
// I/O failure.
Deployment deploy_scenario(const scenario::Scenario& scenario, const build::BuildResult& models,
                           const std::string& dir, const DeployOptions& options);

}  // namespace couplet::deploy
