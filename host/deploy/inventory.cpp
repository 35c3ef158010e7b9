#include "host/deploy/inventory.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <map>

#include <nlohmann/json.hpp>

#include "host/build/product.h"
#include "host/scenario/input_file.h"
#include "host/scenario/json_text.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "shared/deploy/deployment.h"

namespace couplet::deploy {
namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxInventoryBytes = std::size_t{1} << 20;
constexpr const char* kDefaultControl = "127.0.0.1:47099";

// The text of a value for a message: control characters escaped, long strings cut.
std::string shown(const std::string& s) {
  return quoted_excerpt(s, 60);
}

std::uint16_t parse_port(const std::string& text, const std::string& where,
                         const std::string& whole) {
  if (text.empty())
    throw UserError(where + ": " + shown(whole) + " has no port (expected HOST:PORT)");
  if (text.size() > 5 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw UserError(where + ": port " + shown(text) + " is not a TCP port (1-65535)");
  const unsigned long v = std::stoul(text);
  if (v < 1 || v > 65535)
    throw UserError(where + ": port " + text + " is not a TCP port (1-65535)");
  return static_cast<std::uint16_t>(v);
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// RFC 1123 host name: dot-separated labels of letters, digits and hyphens, 1-63 bytes each, no
// label starting or ending with a hyphen.
bool is_host_name(const std::string& s) {
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t dot = std::min(s.find('.', start), s.size());
    const std::string label = s.substr(start, dot - start);
    if (label.empty() || label.size() > 63 || label.front() == '-' || label.back() == '-')
      return false;
    for (char c : label)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') return false;
    start = dot + 1;
  }
  return true;
}

}  // namespace

std::string format_endpoint(const std::string& host, std::uint16_t port) {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

std::string format_endpoint(const Endpoint& e) {
  return format_endpoint(e.host, e.port);
}

Endpoint parse_endpoint(const std::string& text, const std::string& where) {
  Endpoint e;
  std::string host;
  std::string port;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string::npos)
      throw UserError(where + ": " + shown(text) + " opens '[' without closing it");
    host = text.substr(1, close - 1);
    if (close + 1 >= text.size() || text[close + 1] != ':')
      throw UserError(where + ": " + shown(text) + " has no port (expected [IPV6]:PORT)");
    port = text.substr(close + 2);
    e.kind = HostKind::kIpv6;
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos)
      throw UserError(where + ": " + shown(text) + " has no port (expected HOST:PORT)");
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (host.find(':') != std::string::npos)
      throw UserError(where + ": " + shown(text) +
                      ": an IPv6 address goes in brackets, as in [::1]:47100");
  }
  if (host.empty()) throw UserError(where + ": " + shown(text) + " has an empty host");
  e.port = parse_port(port, where, text);
  if (e.kind == HostKind::kIpv6) {
    in6_addr a6{};
    if (host.find('%') != std::string::npos)
      throw UserError(where + ": " + shown(host) +
                      ": IPv6 zone indices are not supported; use a global or ULA address");
    if (inet_pton(AF_INET6, host.c_str(), &a6) != 1)
      throw UserError(where + ": " + shown(host) + " is not an IPv6 address");
    char canon[INET6_ADDRSTRLEN] = {};
    if (inet_ntop(AF_INET6, &a6, canon, sizeof canon) == nullptr)
      throw UserError(where + ": " + shown(host) + " is not an IPv6 address");
    e.host = canon;  // one spelling per address, so duplicates are seen
  } else {
    // A name whose last label is all digits can only be meant as an IPv4 address.
    const auto last_dot = host.rfind('.');
    const std::string last = last_dot == std::string::npos ? host : host.substr(last_dot + 1);
    if (all_digits(last)) {
      in_addr a4{};
      if (inet_pton(AF_INET, host.c_str(), &a4) != 1)
        throw UserError(where + ": " + shown(host) +
                        " is not an IPv4 address (four numbers 0-255 joined by dots)");
      char canon[INET_ADDRSTRLEN] = {};
      if (inet_ntop(AF_INET, &a4, canon, sizeof canon) == nullptr)
        throw UserError(where + ": " + shown(host) + " is not an IPv4 address");
      e.host = canon;
      e.kind = HostKind::kIpv4;
    } else {
      if (!is_host_name(host))
        throw UserError(where + ": " + shown(host) +
                        " is not a host name (letters, digits and '-' in dot-separated labels of "
                        "1-63 characters)");
      e.host = host;
      std::transform(e.host.begin(), e.host.end(), e.host.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      e.kind = HostKind::kName;
    }
  }
  if (e.host.size() >= kHostBytes)
    throw UserError(where + ": host " + shown(e.host) + " is " + std::to_string(e.host.size()) +
                    " characters; the deployment record holds at most " +
                    std::to_string(kHostBytes - 1));
  return e;
}

Inventory parse_inventory(const std::string& text, const std::string& path,
                          const scenario::Scenario& s) {
  const json doc = scenario::parse_json_text(text, path);
  const std::string at = path + ": ";
  if (!doc.is_object()) throw UserError(at + "/: an inventory is a JSON object");
  for (const auto& [key, value] : doc.items()) {
    if (key != "agents" && key != "control" && key != "description")
      throw UserError(at + scenario::json_child("", key) + ": unknown key '" + key +
                      "' (expected agents, control, description)");
    if (key == "description" && !value.is_string())
      throw UserError(at + "/description: must be a string");
  }
  Inventory inv;
  inv.path = path;
  if (doc.contains("control")) {
    if (!doc["control"].is_string())
      throw UserError(at + "/control: must be a string \"HOST:PORT\"");
    inv.control = parse_endpoint(doc["control"].get<std::string>(), path + ": /control");
  } else {
    inv.control = parse_endpoint(kDefaultControl, path + ": /control");
  }
  if (!doc.contains("agents")) throw UserError(at + "/: missing key 'agents'");
  const json& agents = doc["agents"];
  if (!agents.is_object())
    throw UserError(at + "/agents: must be an object mapping agent ids to \"HOST:PORT\"");

  std::map<std::string, std::size_t> index;  // agent id -> scenario order
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a)
      index[s.groups[g].agents[a].id] = build::agent_index(s, g, a);
  inv.agents.resize(index.size());
  inv.ids.resize(index.size());
  for (const auto& [id, i] : index) inv.ids[i] = id;
  std::vector<bool> given(index.size(), false);
  // Endpoints by "host:port", to refuse one given twice; the control endpoint is one of them.
  std::map<std::string, std::string> taken = {{format_endpoint(inv.control), "/control"}};
  for (const auto& [id, value] : agents.items()) {
    const std::string pointer = scenario::json_child("/agents", id);
    const auto it = index.find(id);
    if (it == index.end())
      throw UserError(at + pointer + ": the scenario " + s.path + " has no agent " + shown(id));
    if (!value.is_string()) throw UserError(at + pointer + ": must be a string \"HOST:PORT\"");
    const Endpoint e = parse_endpoint(value.get<std::string>(), path + ": " + pointer);
    const auto [where, fresh] = taken.emplace(format_endpoint(e), pointer);
    if (!fresh)
      throw UserError(at + pointer + ": endpoint " + format_endpoint(e) + " is already " +
                      where->second + "'s");
    inv.agents[it->second] = e;
    given[it->second] = true;
  }
  std::vector<std::string> missing;
  for (const auto& [id, i] : index)
    if (!given[i]) missing.push_back(id);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 8; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 8) list += ", ... (" + std::to_string(missing.size()) + " in all)";
    throw UserError(at + "/agents: no endpoint for agent" + (missing.size() == 1 ? " " : "s ") +
                    list + " of " + s.path);
  }
  return inv;
}

void require_loopback(const Inventory& inv) {
  const auto check = [&](const Endpoint& e, const std::string& pointer) {
    bool loopback = false;
    if (e.kind == HostKind::kIpv4) {
      in_addr a{};
      loopback = inet_pton(AF_INET, e.host.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127;
    } else if (e.kind == HostKind::kIpv6) {
      loopback = e.host == "::1";
    }
    if (!loopback)
      throw UserError(inv.path + ": " + pointer + ": " + format_endpoint(e) +
                      " is not a loopback address; couplet run starts every agent on this machine "
                      "(use 127.0.0.0/8 or [::1], or couplet deploy --inventory for a fleet)");
  };
  check(inv.control, "/control");
  for (std::size_t i = 0; i < inv.agents.size(); ++i)
    check(inv.agents[i], scenario::json_child("/agents", inv.ids[i]));
}

Inventory load_inventory(const std::string& path, const scenario::Scenario& s) {
  return parse_inventory(scenario::read_input_file(path, "inventory", kMaxInventoryBytes), path, s);
}

}  // namespace couplet::deploy
