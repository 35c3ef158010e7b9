// Fleet inventories (docs/inventory.md): loading, every refusal with its JSON path, the endpoints
// `couplet deploy --inventory` bakes in as `--info` shows them, and an agent binding the IPv6
// address its inventory gives it.
#include <doctest/doctest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "firmware/net/endpoint.h"
#include "host/deploy/inventory.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "shared/deploy/deployment.h"
#include "tests/support/process.h"

using namespace couplet;
using namespace couplet::deploy;

namespace {

const scenario::Scenario& depot_small() {
  static const scenario::Scenario s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/depot-small.json");
  return s;
}

const scenario::Scenario& warehouse() {
  static const scenario::Scenario s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json");
  return s;
}

// The message parse_inventory refuses `text` with ("" when it accepts it).
std::string refusal(const std::string& text, const scenario::Scenario& s = depot_small()) {
  try {
    (void)parse_inventory(text, "fleet.json", s);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string two(const std::string& c1, const std::string& k1) {
  return R"({"agents": {"c1": ")" + c1 + R"(", "k1": ")" + k1 + R"("}})";
}

bool has_ipv6_loopback() {
  const int fd = ::socket(AF_INET6, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in6 a{};
  a.sin6_family = AF_INET6;
  a.sin6_addr = in6addr_loopback;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

// A port free on [::1] now (bound to 0 and read back).
std::uint16_t free_ipv6_port() {
  const int fd = ::socket(AF_INET6, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_in6 a{};
  a.sin6_family = AF_INET6;
  a.sin6_addr = in6addr_loopback;
  REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  socklen_t len = sizeof a;
  REQUIRE(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0);
  ::close(fd);
  return ntohs(a.sin6_port);
}

bool connects(int family, std::uint16_t port) {
  const int fd = ::socket(family, SOCK_STREAM, 0);
  if (fd < 0) return false;
  bool ok = false;
  if (family == AF_INET6) {
    sockaddr_in6 a{};
    a.sin6_family = AF_INET6;
    a.sin6_addr = in6addr_loopback;
    a.sin6_port = htons(port);
    ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  } else {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(port);
    ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ::close(fd);
  return ok;
}

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-inventory-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("Inventory loading: IPv4, IPv6 and names, in scenario order, control defaulted") {
  const auto inv = parse_inventory(
      R"({"description": "two robots", "agents": {"k1": "[FD00:0:0::2]:5000", "c1": "Robot-1.lan:47100"}})",
      "fleet.json", depot_small());
  REQUIRE(inv.agents.size() == 2);
  CHECK(inv.agents[0].host == "robot-1.lan");  // c1 comes first in the scenario
  CHECK(inv.agents[0].kind == HostKind::kName);
  CHECK(inv.agents[0].port == 47100);
  CHECK(inv.agents[1].host == "fd00::2");  // one spelling per address
  CHECK(inv.agents[1].kind == HostKind::kIpv6);
  CHECK(inv.agents[1].port == 5000);
  CHECK(format_endpoint(inv.agents[1]) == "[fd00::2]:5000");
  CHECK(format_endpoint(inv.control) == "127.0.0.1:47099");

  const auto with_control = parse_inventory(
      R"({"control": "10.0.0.1:9", "agents": {"c1": "10.0.0.2:9", "k1": "10.0.0.3:9"}})",
      "fleet.json", depot_small());
  CHECK(with_control.control.host == "10.0.0.1");
  CHECK(with_control.control.kind == HostKind::kIpv4);
  CHECK(with_control.agents[1].host == "10.0.0.3");
}

TEST_CASE("Inventory loading: the example fleet covers the depot, every agent on its own address") {
  const auto inv =
      load_inventory(std::string(COUPLET_SOURCE_DIR) + "/configs/fleets/depot.json", warehouse());
  REQUIRE(inv.agents.size() == warehouse().agent_count());
  for (std::size_t i = 0; i < inv.agents.size(); ++i)
    for (std::size_t j = i + 1; j < inv.agents.size(); ++j)
      CHECK(inv.agents[i].host != inv.agents[j].host);
}

TEST_CASE("Inventory errors name the file and the JSON path") {
  SUBCASE("syntax, with line and column") {
    const auto m = refusal("{\"agents\": {\n  \"c1\": \"10.0.0.1:1\",\n}}");
    CHECK(m.find("fleet.json:3:1") == 0);
  }
  SUBCASE("schema") {
    CHECK(refusal("[]") == "fleet.json: /: an inventory is a JSON object");
    CHECK(refusal(R"({"agents": {}, "hosts": 1})").find("fleet.json: /hosts: unknown key") == 0);
    CHECK(refusal(R"({"control": 5, "agents": {}})").find("fleet.json: /control: must be") == 0);
    CHECK(refusal(R"({"agents": []})").find("fleet.json: /agents: must be an object") == 0);
    CHECK(refusal(R"({"agents": {"c1": 47100, "k1": "a:1"}})")
              .find("fleet.json: /agents/c1: must be a string") == 0);
    CHECK(refusal(R"({})") == "fleet.json: /: missing key 'agents'");
  }
  SUBCASE("unknown and missing agents") {
    CHECK(refusal(R"({"agents": {"c1": "a:1", "k1": "b:1", "c2": "c:1"}})")
              .find("fleet.json: /agents/c2: the scenario") == 0);
    const auto m = refusal(R"({"agents": {"c1": "a:1"}})");
    CHECK(m.find("fleet.json: /agents: no endpoint for agent k1 of") == 0);
    // A pointer escapes '/' and '~' in the id (RFC 6901).
    CHECK(refusal(R"({"agents": {"a/b~": "a:1"}})").find("fleet.json: /agents/a~1b~0: ") == 0);
  }
  SUBCASE("duplicate endpoints, however spelt") {
    CHECK(refusal(two("[::1]:7", "[0:0::1]:7")) ==
          "fleet.json: /agents/k1: endpoint [::1]:7 is already /agents/c1's");
    CHECK(refusal(two("Box:7", "box:7")).find("/agents/k1: endpoint box:7 is already") !=
          std::string::npos);
    CHECK(refusal(two("127.0.0.1:47099", "b:1")) ==
          "fleet.json: /agents/c1: endpoint 127.0.0.1:47099 is already /control's");
    CHECK(refusal(two("box:7", "box:8")).empty());  // one machine, two ports
  }
  SUBCASE("bad addresses") {
    CHECK(refusal(two("10.0.0.1:0", "b:1")) ==
          "fleet.json: /agents/c1: port 0 is not a TCP port (1-65535)");
    CHECK(refusal(two("10.0.0.1:65536", "b:1")).find("port 65536 is not a TCP port") !=
          std::string::npos);
    CHECK(refusal(two("10.0.0.1:+80", "b:1")).find("port '+80' is not a TCP port") !=
          std::string::npos);
    CHECK(refusal(two("10.0.0.1", "b:1")).find("/agents/c1: '10.0.0.1' has no port") !=
          std::string::npos);
    CHECK(refusal(two(":80", "b:1")) == "fleet.json: /agents/c1: ':80' has an empty host");
    CHECK(refusal(two("[]:80", "b:1")) == "fleet.json: /agents/c1: '[]:80' has an empty host");
    CHECK(refusal(two("::1:80", "b:1")).find("an IPv6 address goes in brackets") !=
          std::string::npos);
    CHECK(refusal(two("[::g]:80", "b:1")).find("'::g' is not an IPv6 address") !=
          std::string::npos);
    CHECK(refusal(two("[::1:80", "b:1")).find("opens '[' without closing it") != std::string::npos);
    CHECK(refusal(two("[fe80::1%eth0]:80", "b:1")).find("zone indices are not supported") !=
          std::string::npos);
    CHECK(refusal(two("10.0.0.256:80", "b:1")).find("'10.0.0.256' is not an IPv4 address") !=
          std::string::npos);
    CHECK(refusal(two("under_score:80", "b:1")).find("is not a host name") != std::string::npos);
    CHECK(refusal(two("-lead.lan:80", "b:1")).find("is not a host name") != std::string::npos);
    CHECK(refusal(two("a..b:80", "b:1")).find("is not a host name") != std::string::npos);
    // 39 characters fit the record's 40-byte host field (NUL included); 40 do not.
    const std::string fits = std::string(30, 'r') + ".fleet.io";
    REQUIRE(fits.size() == 39);
    CHECK(refusal(two(fits + ":80", "b:1")).empty());
    CHECK(refusal(two("x" + fits + ":80", "b:1")) ==
          "fleet.json: /agents/c1: host 'x" + fits +
              "' is 40 characters; the deployment record holds at most 39");
    // The longest IPv6 text (39 characters) fits too.
    CHECK(refusal(two("[ffff:ffff:ffff:ffff:ffff:ffff:ffff:ffff]:80", "b:1")).empty());
  }
}

TEST_CASE("Inventory errors from the CLI are exit 2 with one line naming the path") {
  const std::string fleet = testing::temp_file(two("10.0.0.1:7", "10.0.0.1:7"));
  const std::string dir = fresh_dir("cli-error");
  const auto r =
      testing::couplet("deploy configs/depot-small.json -o " + dir + " --inventory " + fleet);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(fleet + ": /agents/k1: endpoint 10.0.0.1:7 is already /agents/c1's") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/c1"));
  const auto both = testing::couplet("deploy configs/depot-small.json -o " + dir +
                                     " --host 10.0.0.9 --inventory " + fleet);
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("--host cannot be combined with --inventory") != std::string::npos);
  // --host and --control are checked the same way.
  const auto host =
      testing::couplet("deploy configs/depot-small.json -o " + dir + " --host 'bad_host'");
  CHECK(host.exit_code == 2);
  CHECK(host.err.find("--host: 'bad_host' is not a host name") != std::string::npos);
  const auto control =
      testing::couplet("deploy configs/depot-small.json -o " + dir + " --control '[::1]:0'");
  CHECK(control.exit_code == 2);
  CHECK(control.err.find("--control: port 0 is not a TCP port") != std::string::npos);
  const auto v6 = testing::couplet("deploy configs/depot-small.json -o " + dir +
                                   " --host ::1 --base-port 47300 --control '[::1]:47299'");
  REQUIRE_MESSAGE(v6.exit_code == 0, v6.err);
  const auto info = testing::run(dir + "/k1 --info");
  CHECK(info.out.find("listens on [::1]:47301\n") != std::string::npos);
  CHECK(info.out.find("host: [::1]:47299,") != std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(fleet);
}

TEST_CASE("--info shows endpoints: the own one, every peer's and the control endpoint") {
  const std::string fleet = testing::temp_file(
      R"({"control": "[fd00::10]:47099", "agents": {"c1": "robot-c1.fleet.lan:47100", "k1": "[fd00::2]:47101"}})");
  const std::string dir = fresh_dir("info");
  const auto d =
      testing::couplet("deploy configs/depot-small.json -o " + dir + " --inventory " + fleet);
  REQUIRE_MESSAGE(d.exit_code == 0, d.err);
  CHECK(d.out.find(dir + "/c1  (robot-c1.fleet.lan:47100, key ") != std::string::npos);
  CHECK(d.out.find(dir + "/k1  ([fd00::2]:47101, key ") != std::string::npos);

  const auto k1 = testing::run(dir + "/k1 --info");
  REQUIRE_MESSAGE(k1.exit_code == 0, k1.err);
  CHECK(k1.out.find("identity: k1 (agent 1 of 2), group checkers, listens on [fd00::2]:47101\n") !=
        std::string::npos);
  CHECK(k1.out.find("host: [fd00::10]:47099, tick ") != std::string::npos);
  CHECK(k1.out.find("peers: 2") != std::string::npos);
  CHECK(k1.out.find("  c1 ") != std::string::npos);
  const auto c1_line = k1.out.substr(k1.out.find("  c1 "));
  CHECK(c1_line.substr(0, c1_line.find('\n')).find("robot-c1.fleet.lan:47100") !=
        std::string::npos);
  const auto k1_line = k1.out.substr(k1.out.find("  k1 "));
  CHECK(k1_line.substr(0, k1_line.find('\n')).find("[fd00::2]:47101") != std::string::npos);
  CHECK(k1_line.substr(0, k1_line.find('\n')).find("(self)") != std::string::npos);

  const auto c1 = testing::run(dir + "/c1 --info");
  REQUIRE(c1.exit_code == 0);
  CHECK(c1.out.find("listens on robot-c1.fleet.lan:47100\n") != std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(fleet);
}

TEST_CASE("the agent resolves record endpoints: numeric IPv4 and IPv6 as they are, names at boot") {
  using firmware::net::resolve_endpoint;
  char why[160];
  firmware::net::Tcp::endpoint e;
  char host[kHostBytes] = "10.1.2.3";
  REQUIRE(resolve_endpoint(host, kHostBytes, 7, e, why, sizeof why) == Status::kOk);
  CHECK(e.address().to_string() == "10.1.2.3");
  CHECK(e.port() == 7);
  char v6[kHostBytes] = "fd00::2";
  REQUIRE(resolve_endpoint(v6, kHostBytes, 8, e, why, sizeof why) == Status::kOk);
  CHECK(e.address().is_v6());
  char text[64];
  firmware::net::format_endpoint(e, text, sizeof text);
  CHECK(std::string(text) == "[fd00::2]:8");
  char name[kHostBytes] = "localhost";  // /etc/hosts
  REQUIRE(resolve_endpoint(name, kHostBytes, 9, e, why, sizeof why) == Status::kOk);
  CHECK(e.address().is_loopback());
  CHECK(e.port() == 9);
  char bad[kHostBytes] = "no-such-host.invalid";  // RFC 6761: never resolves
  CHECK(resolve_endpoint(bad, kHostBytes, 9, e, why, sizeof why) == Status::kNotFound);
  CHECK(std::string(why).find("cannot resolve 'no-such-host.invalid'") == 0);
  char empty[kHostBytes] = {};
  CHECK(resolve_endpoint(empty, kHostBytes, 9, e, why, sizeof why) == Status::kInvalidArgument);
  char full[kHostBytes];
  std::fill(std::begin(full), std::end(full), 'a');  // no NUL in the field
  CHECK(resolve_endpoint(full, kHostBytes, 9, e, why, sizeof why) == Status::kInvalidArgument);
}

TEST_CASE("an agent deployed at [::1] listens on its inventory address, not on 127.0.0.1") {
  if (!has_ipv6_loopback()) {
    MESSAGE("skipped: no IPv6 loopback on this machine (ip -6 addr show lo)");
    return;
  }
  const std::uint16_t c1 = free_ipv6_port();
  std::uint16_t k1 = free_ipv6_port();
  while (k1 == c1) k1 = free_ipv6_port();
  const std::string fleet =
      testing::temp_file(R"({"control": "[::1]:1", "agents": {"c1": "[::1]:)" + std::to_string(c1) +
                         R"(", "k1": "[::1]:)" + std::to_string(k1) + R"("}})");
  const std::string dir = fresh_dir("ipv6");
  const auto d =
      testing::couplet("deploy configs/depot-small.json -o " + dir + " --inventory " + fleet);
  REQUIRE_MESSAGE(d.exit_code == 0, d.err);
  // No host listens at [::1]:1, so the agent gives up after its boot bound (exit 6); until then
  // it listens where the inventory says.
  std::thread agent([&] {
    const auto r = testing::run(dir + "/c1 --boot-timeout 3");
    CHECK(r.exit_code == 6);
  });
  bool v6 = false;
  for (int i = 0; i < 100 && !v6; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    v6 = connects(AF_INET6, c1);
  }
  CHECK(v6);
  CHECK_FALSE(connects(AF_INET, c1));
  agent.join();
  std::filesystem::remove_all(dir);
  std::filesystem::remove(fleet);
}

TEST_CASE("the example fleet matches configs/fleets/schema.json by an independent validator") {
  const std::string lint = "python3 scripts/scenario_lint.py --schema configs/fleets/schema.json ";
  const auto good = testing::run(lint + "configs/fleets/depot.json");
  if (good.exit_code == 77) {
    MESSAGE("skipped: " << good.err);
    return;
  }
  CHECK_MESSAGE(good.exit_code == 0, good.err);
  // Not vacuous: an unbracketed IPv6 endpoint is refused at its path.
  const std::string bad = testing::temp_file(R"({"agents": {"c1": "::1:47100"}})");
  const auto r = testing::run(lint + bad);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(bad + ": /agents/c1: ") != std::string::npos);
  std::filesystem::remove(bad);
}

TEST_CASE("couplet run --inventory takes loopback endpoints only") {
  const std::string fleet = testing::temp_file(
      R"({"control": "127.0.0.1:47099", "agents": {"c1": "10.0.0.2:47100", "k1": "[::1]:47101"}})");
  const std::string dir = fresh_dir("run-refused");
  const auto r = testing::couplet("run configs/depot-small.json -o " + dir +
                                  " --ticks 5 --quiet --inventory " + fleet);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(fleet + ": /agents/c1: 10.0.0.2:47100 is not a loopback address") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/trace.jsonl"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove(fleet);
}

TEST_CASE("a short couplet run on an IPv6 loopback inventory boots, runs and verifies") {
  if (!has_ipv6_loopback()) {
    MESSAGE("skipped: no IPv6 loopback on this machine (ip -6 addr show lo)");
    return;
  }
  std::uint16_t ports[3] = {free_ipv6_port(), 0, 0};
  do ports[1] = free_ipv6_port();
  while (ports[1] == ports[0]);
  do ports[2] = free_ipv6_port();
  while (ports[2] == ports[0] || ports[2] == ports[1]);
  const std::string fleet = testing::temp_file(
      R"({"control": "[::1]:)" + std::to_string(ports[0]) + R"(", "agents": {"c1": "[::1]:)" +
      std::to_string(ports[1]) + R"(", "k1": "[::1]:)" + std::to_string(ports[2]) + R"("}})");
  const std::string dir = fresh_dir("run-ipv6");
  const auto r = testing::couplet("run configs/depot-small.json -o " + dir +
                                  " --ticks 40 --quiet --no-report --inventory " + fleet);
  CHECK_MESSAGE(r.exit_code == 0, (r.out + r.err));
  const std::string trace = testing::read_file(dir + "/trace.jsonl");
  CHECK(trace.find("\"event\":\"end\",\"ticks\":40,\"booted\":true,\"ok\":true") !=
        std::string::npos);
  CHECK(testing::read_file(dir + "/verify.json").find("\"verdict\": \"ok\"") != std::string::npos);
  CHECK(testing::read_file(dir + "/logs/c1.log")
            .find("listening on port " + std::to_string(ports[1]) + " at [::1] ") !=
        std::string::npos);
  // IPv6 sockets allocate nothing after boot either (the warmed socket state is reused). A
  // sanitized agent counts nothing (the sanitizer's allocator) and says so with a null.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  const std::string count = "\"allocations_after_boot\": null,";
#else
  const std::string count = "\"allocations_after_boot\": 0,";
#endif
  const std::string summary = testing::read_file(dir + "/summary.json");
  std::size_t agents = 0;
  for (auto at = summary.find(count); at != std::string::npos; at = summary.find(count, at + 1))
    ++agents;
  CHECK(agents == 2);
  // Where the agents listen is no part of the trace: the same bytes as on fresh 127.0.0.1 ports.
  const std::string plain = fresh_dir("run-plain");
  const auto p = testing::couplet("run configs/depot-small.json -o " + plain +
                                  " --ticks 40 --quiet --no-report");
  REQUIRE(p.exit_code == 0);
  CHECK(testing::read_file(plain + "/trace.jsonl") == trace);
  std::filesystem::remove_all(plain);
  // The binaries of the run carry the inventory's endpoints, not patched loopback ports.
  const auto info = testing::run(dir + "/agents/k1 --info");
  CHECK(info.out.find("listens on [::1]:" + std::to_string(ports[2]) + "\n") != std::string::npos);
  CHECK(info.out.find("host: [::1]:" + std::to_string(ports[0]) + ",") != std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(fleet);
}

TEST_CASE("an agent whose peer's name does not resolve refuses to boot with exit code 2") {
  const std::string fleet = testing::temp_file(
      R"({"agents": {"c1": "127.0.0.1:1", "k1": "k1.no-such-fleet.invalid:2"}})");
  const std::string dir = fresh_dir("unresolved");
  const auto d =
      testing::couplet("deploy configs/depot-small.json -o " + dir + " --inventory " + fleet);
  REQUIRE_MESSAGE(d.exit_code == 0, d.err);
  const auto r = testing::run(dir + "/c1 --boot-timeout 2");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("couplet-agent: peer table: agent 1 (k1): cannot resolve "
                   "'k1.no-such-fleet.invalid'") == 0);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(fleet);
}
