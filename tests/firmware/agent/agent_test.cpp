// The couplet-agent executable as a user meets it: --info on a deployed binary (identity, model
// sizes, static footprint under its budget), refusal of damaged records and images with exit
// code 2 and one line, usage errors, and a port that is already taken.
#include <doctest/doctest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "firmware/info/footprint.h"
#include "host/run/deployment_info.h"
#include "shared/deploy/deployment.h"
#include "tests/support/door.h"
#include "tests/support/process.h"

using namespace couplet;

namespace {

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-agent-test-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void flip_byte(const std::string& path, std::size_t offset) {
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  f.seekg(static_cast<std::streamoff>(offset));
  char c = 0;
  f.get(c);
  f.seekp(static_cast<std::streamoff>(offset));
  f.put(static_cast<char>(c ^ 0x10));
}

std::size_t record_offset(const std::string& path) {
  const std::string bytes = testing::read_file(path);
  const std::string marker(reinterpret_cast<const char*>(deploy::kMarker), deploy::kMarkerBytes);
  const auto at = bytes.find(marker);
  REQUIRE(at != std::string::npos);
  return at + deploy::kMarkerBytes;
}

}  // namespace

TEST_CASE("--info of a deployed agent shows identity, model sizes and a footprint within budget") {
  const std::string dir = fresh_dir("info");
  const auto dep = testing::make_door_deployment(dir);
  const auto r = testing::run(dep.binaries[0].path + " --info");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("identity: c1 (agent 0 of 3), group collectors") != std::string::npos);
  const auto& m = dep.models[0];
  const std::string sizes = "model: " + std::to_string(m.states.size()) + " product states, " +
                            std::to_string(m.edges.size()) + " product edges, 3 regions, 3 Buchi " +
                            "states, " + std::to_string(m.requirements.size()) + " requirements";
  CHECK(r.out.find(sizes) != std::string::npos);
  CHECK(r.out.find("images: 3 (all valid)") != std::string::npos);
  CHECK(r.out.find("capacities: product states 8192") != std::string::npos);

  // The footprint lines add up, and the total stays under the documented budget.
  const std::regex entry(R"(\n  ([a-z ()]+?) +(\d+) bytes)");
  std::size_t sum = 0, total = 0, budget = 0, entries = 0;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), entry);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    const std::size_t bytes = std::stoull((*it)[2]);
    if (name == "total") {
      total = bytes;
    } else if (name == "budget") {
      budget = bytes;
    } else {
      sum += bytes;
      ++entries;
    }
  }
  CHECK(entries >= 8);
  CHECK(total == sum);
  CHECK(budget == firmware::kFootprintBudget);
  CHECK(total > 3 * 1024 * 1024);  // the model store and links are really in there
  CHECK(total <= firmware::kFootprintBudget);
  // The images themselves are small: the whole record fits its block with room to spare.
  std::size_t image_bytes = 0;
  for (const auto& img : dep.records[0].images) image_bytes += img.size();
  CHECK(image_bytes < 256 * 1024);
}

TEST_CASE("an agent whose own image is damaged refuses to start with exit code 2") {
  const std::string dir = fresh_dir("bad-image");
  auto dep = testing::make_door_deployment(dir);
  auto rec = dep.records[0];
  rec.images[0][120] ^= 0x01;
  const auto bins = deploy::write_agents(dir, COUPLET_AGENT, {rec});
  const auto r = testing::run(bins[0].path);
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "couplet-agent: embedded model image for group 'collectors' is invalid: checksum "
        "mismatch\n");
  const auto info = testing::run(bins[0].path + " --info");
  CHECK(info.exit_code == 2);
  CHECK(info.err == r.err);
}

TEST_CASE("every image of the record is checked at boot, not only the agent's own") {
  const std::string dir = fresh_dir("bad-other-image");
  auto dep = testing::make_door_deployment(dir);
  auto rec = dep.records[0];
  rec.images[2][64] ^= 0x80;
  const auto bins = deploy::write_agents(dir, COUPLET_AGENT, {rec});
  const auto r = testing::run(bins[0].path);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("embedded model image for group 'belt_m' is invalid") != std::string::npos);
}

TEST_CASE("a damaged deployment record is refused with exit code 2") {
  const std::string dir = fresh_dir("bad-record");
  const auto dep = testing::make_door_deployment(dir);
  const std::string path = dep.binaries[1].path;
  flip_byte(path, record_offset(path) + sizeof(deploy::Header) + 5);
  const auto r = testing::run(path);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "couplet-agent: embedded deployment record is invalid: checksum mismatch\n");
}

TEST_CASE("the undeployed runtime and bad usage are refused; --help and --version work") {
  auto r = testing::run(COUPLET_AGENT);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no deployment embedded") != std::string::npos);
  r = testing::run(std::string(COUPLET_AGENT) + " --info");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("identity: none") != std::string::npos);
  CHECK(r.out.find("total") != std::string::npos);
  r = testing::run(std::string(COUPLET_AGENT) + " --frobnicate");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "couplet-agent: unknown option '--frobnicate' (see couplet-agent --help)\n");
  r = testing::run(std::string(COUPLET_AGENT) + " --help");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("usage: couplet-agent") != std::string::npos);
  r = testing::run(std::string(COUPLET_AGENT) + " --version");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("couplet-agent ") == 0);
}

TEST_CASE("an agent whose port is taken says so and exits with code 4") {
  const std::string dir = fresh_dir("port-taken");
  const auto dep = testing::make_door_deployment(dir);
  auto info = run::read_deployment(dep.binaries);
  const auto ports = run::pick_free_ports(4);
  run::assign_loopback_ports(info, {ports[0], ports[1], ports[2]}, ports[3]);
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(ports[2]);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  REQUIRE(::listen(fd, 4) == 0);
  const auto r = testing::run(dep.binaries[2].path);
  ::close(fd);
  CHECK(r.exit_code == 4);
  CHECK(r.err.find("couplet-agent: cannot listen on port " + std::to_string(ports[2])) !=
        std::string::npos);
}
