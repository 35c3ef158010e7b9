// `couplet deploy SCENARIO -o DIR`: one executable per agent with its model baked in.
#include <iostream>

#include "host/build/pipeline.h"
#include "host/cli/command.h"
#include "host/deploy/deploy.h"
#include "host/deploy/inventory.h"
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
      "address every agent listens on (IPv4, IPv6 or a host name)")(
      "base-port", po::value<int>()->default_value(47100), "agent i listens on BASE+i")(
      "control", po::value<std::string>()->default_value("127.0.0.1:47099"),
      "host:port of the observing host (clock and traces)")(
      "inventory", po::value<std::string>(),
      "FLEET.json: every agent's HOST:PORT and the control endpoint (docs/inventory.md); "
      "replaces --host, --base-port and --control")(
      "revoke", po::value<std::vector<std::string>>()->composing(),
      "leave agent ID out (repeatable): no binary, and no other agent accepts its key");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(
      "couplet deploy SCENARIO -o DIR [--host ADDR] [--base-port N] [--control HOST:PORT] "
      "[--inventory FLEET.json] [--revoke ID]...",
      "Builds the models and writes DIR/<agent-id> (mode 0700) for every agent: a copy of "
      "couplet-agent with its group's model image, the images of the tasks it may inherit, its "
      "identity and its own fresh secret key, the peer table with every agent's public key and "
      "the host's public key baked in; and DIR/host.key (mode 0600), the host's secret key. "
      "DIR/<agent-id> --info describes one.",
      options, positional, args);
  if (!vm) return kExitOk;
  const auto s = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  deploy::DeployOptions o;
  if (vm->count("inventory")) {
    for (const char* flag : {"host", "base-port", "control"})
      if (!(*vm)[flag].defaulted())
        throw UserError(std::string("--") + flag +
                        " cannot be combined with --inventory (the inventory gives every "
                        "endpoint)");
    const auto inv = deploy::load_inventory((*vm)["inventory"].as<std::string>(), s);
    for (const auto& e : inv.agents) {
      o.hosts.push_back(e.host);
      o.ports.push_back(e.port);
    }
    o.control_host = inv.control.host;
    o.control_port = inv.control.port;
  } else {
    // Checked as the inventory checks a host: IPv4, IPv6 (brackets optional here) or a name.
    const std::string host = (*vm)["host"].as<std::string>();
    if (host.empty()) throw UserError("--host must name an address or a host, not ''");
    const bool bare_v6 = host.find(':') != std::string::npos && host[0] != '[';
    o.host = deploy::parse_endpoint((bare_v6 ? "[" + host + "]" : host) + ":1", "--host").host;
    o.base_port = port_arg((*vm)["base-port"].as<int>(), "--base-port");
    const auto control = deploy::parse_endpoint((*vm)["control"].as<std::string>(), "--control");
    o.control_host = control.host;
    o.control_port = control.port;
  }
  if (vm->count("revoke")) o.revoke = (*vm)["revoke"].as<std::vector<std::string>>();
  const auto models = build::build_models(s);  // after every option is checked
  const auto d = deploy::deploy_scenario(s, models, (*vm)["output"].as<std::string>(), o);
  for (std::size_t i = 0; i < d.agents.size(); ++i) {
    const auto& r = d.records[i];
    wire::PublicKey pk;
    pk.bytes = r.peers[r.agent_index].public_key;
    std::cout << d.agents[i].path << "  ("
              << deploy::format_endpoint(r.peers[r.agent_index].host, d.ports[i]) << ", key "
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
