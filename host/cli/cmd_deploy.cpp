// `couplet deploy SCENARIO -o DIR`: one executable per agent with its model baked in.
#include <iostream>

#include "host/build/pipeline.h"
#include "host/cli/command.h"
#include "host/deploy/deploy.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"

namespace couplet::cli {
namespace {

std::uint16_t port_arg(int value, const char* what) {
  if (value < 1 || value > 65535)
    throw UserError(std::string(what) + " must be a TCP port (1-65535), not " +
                    std::to_string(value));
  return static_cast<std::uint16_t>(value);
}

int run_deploy(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "output,o", po::value<std::string>()->required(), "directory for the agent executables")(
      "host", po::value<std::string>()->default_value("127.0.0.1"),
      "address every agent listens on")("base-port", po::value<int>()->default_value(47100),
                                        "agent i listens on BASE+i")(
      "control", po::value<std::string>()->default_value("127.0.0.1:47099"),
      "host:port of the observing host (clock and traces)")(
      "revoke", po::value<std::vector<std::string>>()->composing(),
      "leave agent ID out (repeatable): no binary, and no other agent accepts its key");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(
      "couplet deploy SCENARIO -o DIR [--host ADDR] [--base-port N] [--control HOST:PORT] "
      "[--revoke ID]...",
      "Builds the models and writes DIR/<agent-id> (mode 0700) for every agent: a copy of "
      "couplet-agent with its group's model image, the images of the tasks it may inherit, its "
      "identity and its own fresh secret key, the peer table with every agent's public key and "
      "the host's public key baked in; and DIR/host.key (mode 0600), the host's secret key. "
      "DIR/<agent-id> --info describes one.",
      options, positional, args);
  if (!vm) return kExitOk;
  const auto s = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  const auto models = build::build_models(s);
  deploy::DeployOptions o;
  o.host = (*vm)["host"].as<std::string>();
  o.base_port = port_arg((*vm)["base-port"].as<int>(), "--base-port");
  const std::string control = (*vm)["control"].as<std::string>();
  const auto colon = control.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw UserError("--control must be HOST:PORT, not '" + control + "'");
  o.control_host = control.substr(0, colon);
  int cport = 0;
  try {
    cport = std::stoi(control.substr(colon + 1));
  } catch (const std::exception&) {
    throw UserError("--control must be HOST:PORT, not '" + control + "'");
  }
  o.control_port = port_arg(cport, "--control port");
  if (vm->count("revoke")) o.revoke = (*vm)["revoke"].as<std::vector<std::string>>();
  const auto d = deploy::deploy_scenario(s, models, (*vm)["output"].as<std::string>(), o);
  for (std::size_t i = 0; i < d.agents.size(); ++i) {
    const auto& r = d.records[i];
    wire::PublicKey pk;
    pk.bytes = r.peers[r.agent_index].public_key;
    std::cout << d.agents[i].path << "  (" << o.host << ":" << d.ports[i] << ", key "
              << wire::fingerprint(pk).data() << ")\n";
  }
  for (const auto& id : d.revoked) std::cout << id << "  revoked (no binary, key refused)\n";
  std::cout << d.host_key_path << "  (host key " << wire::fingerprint(d.host_public).data()
            << ")\n";
  std::cout << d.agents.size() << " agents deployed to " << d.dir << "\n";
  return kExitOk;
}

const bool deploy_registered =
    register_command({"deploy", "write one self-contained executable per agent", &run_deploy});

}  // namespace
}  // namespace couplet::cli
