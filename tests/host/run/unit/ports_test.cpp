// The loopback ports couplet run hands its agents: different, free, and outside the range the
// kernel takes outgoing connections' local ports from.
#include <doctest/doctest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "host/run/deployment_info.h"

using namespace couplet;

TEST_CASE("picked ports are different, bindable and below the ephemeral range") {
  int low = 32768, high = 60999;
  std::ifstream("/proc/sys/net/ipv4/ip_local_port_range") >> low >> high;
  const std::vector<std::uint16_t> ports = run::pick_free_ports(64);
  REQUIRE(ports.size() == 64);
  CHECK(std::set<std::uint16_t>(ports.begin(), ports.end()).size() == 64);
  for (const std::uint16_t p : ports) {
    INFO("port " << p);
    CHECK(p >= 10000);
    CHECK(p < low);
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    REQUIRE(fd >= 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(p);
    CHECK(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
    ::close(fd);
  }
  // Two picks start at random places: side by side they rarely share a port.
  const std::vector<std::uint16_t> again = run::pick_free_ports(64);
  std::size_t shared = 0;
  for (const std::uint16_t p : again)
    shared += std::set<std::uint16_t>(ports.begin(), ports.end()).count(p);
  CHECK(shared < 64);
}
