// A fleet inventory (docs/inventory.md, configs/fleets/schema.json): where every agent of a
// scenario listens (IPv4, bracketed IPv6 or a host name, and a port) and where the host tool's
// control endpoint is. `couplet deploy --inventory FLEET.json` bakes it into the peer tables.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/scenario/scenario.h"

namespace couplet::deploy {

enum class HostKind { kIpv4, kIpv6, kName };

struct Endpoint {
  std::string host;  // as the record stores it: IPv6 without brackets, names lower-cased
  std::uint16_t port = 0;
  HostKind kind = HostKind::kIpv4;
};

// "10.0.0.2:47100", "[fd00::2]:47100", "robot-3.lan:47100".
[[nodiscard]] std::string format_endpoint(const std::string& host, std::uint16_t port);
[[nodiscard]] std::string format_endpoint(const Endpoint& e);

// Parses "HOST:PORT" (IPv6 in brackets). Throws UserError "<where>: <reason>": empty host, a bad
// port, an unbracketed IPv6 address, a malformed IPv4 address or host name, a host longer than
// the record's host field holds (deploy::kHostBytes - 1 bytes).
[[nodiscard]] Endpoint parse_endpoint(const std::string& text, const std::string& where);

struct Inventory {
  std::string path;
  std::vector<std::string> ids;  // scenario order (build::agent_index)
  std::vector<Endpoint> agents;  // scenario order
  Endpoint control;              // default 127.0.0.1:47099
};

// Reads and checks `path` against `scenario`: JSON syntax (file:line:column), the schema (only
// "agents", "control" and "description"; every endpoint a string), every agent id of the scenario
// present and no other, no endpoint given twice (the control endpoint included). Throws
// UserError "path: /json/pointer: reason".
[[nodiscard]] Inventory load_inventory(const std::string& path, const scenario::Scenario& scenario);
// Refuses (UserError "path: /agents/ID: …") an endpoint that is not a numeric loopback address
// (127.0.0.0/8 or ::1): what `couplet run --inventory` needs, as it starts every agent and the
// control listener on this machine.
void require_loopback(const Inventory& inventory);

// The same on text already read (`path` only names it in messages).
[[nodiscard]] Inventory parse_inventory(const std::string& text, const std::string& path,
                                        const scenario::Scenario& scenario);

}  // namespace couplet::deploy
