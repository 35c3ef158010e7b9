// One identity per agent, as real processes: the door deployment run through run_deployment while
// an impostor (tests/support/impostor.h) tries to join as another agent, with no key or with a
// key stolen out of one agent's binary; a record whose agent count is over capacity; and what
// `couplet deploy` writes (fresh key pairs, private files, fingerprints, revocation).
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <sodium.h>

#include "host/deploy/record_writer.h"
#include "host/run/deployment_info.h"
#include "host/run/run.h"
#include "host/util/error.h"
#include "host/verify/verifier.h"
#include "shared/core/crc32.h"
#include "shared/deploy/deployment.h"
#include "tests/support/door.h"
#include "tests/support/impostor.h"
#include "tests/support/process.h"
#include "tests/support/runs.h"

using namespace couplet;
using nlohmann::json;

extern char** environ;

namespace {

std::string fresh_dir(const std::string& name) {
  return testing::fresh_dir("couplet-trust-test", name);
}

using testing::lockstep;
using testing::without_drops;

std::uint64_t dropped(const run::RunResult& r, std::size_t agent, const std::string& reason) {
  const auto it = r.agents.at(agent).dropped.find(reason);
  return it == r.agents.at(agent).dropped.end() ? 0 : it->second;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t record_offset(const std::vector<std::uint8_t>& bytes) {
  const auto it = std::search(bytes.begin(), bytes.end(), std::begin(deploy::kMarker),
                              std::end(deploy::kMarker));
  REQUIRE(it != bytes.end());
  return static_cast<std::size_t>(it - bytes.begin()) + deploy::kMarkerBytes;
}

unsigned mode_of(const std::string& path) {
  struct stat st {};
  REQUIRE(::stat(path.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

std::string hex(const std::uint8_t* bytes, std::size_t n) {
  std::string out(2 * n + 1, '\0');
  sodium_bin2hex(out.data(), out.size(), bytes, n);
  out.pop_back();
  return out;
}

// A deployed agent started on its own (no host answers it), for handshakes against its port.
struct Spawned {
  pid_t pid = -1;
  explicit Spawned(const std::string& path) {
    char* argv[] = {const_cast<char*>(path.c_str()), nullptr};
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&pid, path.c_str(), &fa, nullptr, argv, environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Spawned() {
    if (pid <= 0) return;
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
};

// Waits until something accepts connections on `port` (the agent has booted and listens).
bool listening(std::uint16_t port, int ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < until) {
    testing::RawClient c(port);
    if (c.connected()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

const bool kReady = wire::init() == Status::kOk;

}  // namespace

TEST_CASE("a second handshake for an index without that index's key is refused; the link stays") {
  REQUIRE(kReady);
  const std::string dir = fresh_dir("second");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  const auto clean =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/clean", 100));
  REQUIRE(clean.ok);

  auto opt = lockstep(dir + "/attacked", 100);
  std::vector<testing::StolenIdentity> table;
  for (const auto& b : dep.binaries) table.push_back(testing::steal_identity(b.path));
  std::atomic<int> attempts{0}, refused{0};
  std::mutex mutex;
  std::vector<std::string> not_refused;
  std::vector<std::thread> host_tries;  // joined after the run: the host answers them meanwhile
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick != 10 && tick != 30) return;
    // Claims agent 1 towards agent 2 with a key of its own, then with agent 0's genuine key;
    // claims agent 0 towards agent 1; claims agent 1 towards the host.
    const wire::KeyPair fresh = wire::generate_keypair();
    const wire::KeyPair other = table[0].key;
    struct Try {
      std::uint16_t port, claimed, responder;
      wire::KeyPair key;
      wire::PublicKey responder_key;
    };
    const auto attempt = [&](const Try& t) {
      testing::Impostor i(t.port, t.claimed, t.key, t.responder, t.responder_key);
      ++attempts;
      // It got an answer (the responder is there), could not check it, and was hung up on.
      if (i.acked() && !i.proven() && i.hung_up(2000)) {
        ++refused;
      } else {
        const std::lock_guard<std::mutex> lock(mutex);
        not_refused.push_back("claiming " + std::to_string(t.claimed) + " towards " +
                              std::to_string(t.responder) + ": acked " + std::to_string(i.acked()) +
                              ", proven " + std::to_string(i.proven()));
      }
    };
    attempt({v.agent_ports[2], 1, 2, fresh, table[0].peer_keys[2]});
    attempt({v.agent_ports[2], 1, 2, other, table[0].peer_keys[2]});
    attempt({v.agent_ports[1], 0, 1, fresh, table[0].peer_keys[1]});
    // The host answers from its own thread, which runs this hook: try it from another one.
    host_tries.emplace_back(attempt,
                            Try{v.control_port, 1, wire::kHostSender, fresh, table[0].host_key});
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  for (auto& t : host_tries) t.join();
  for (const auto& e : r.errors) MESSAGE(e);
  REQUIRE(r.ok);
  for (const auto& n : not_refused) MESSAGE(n);
  CHECK(attempts == 8);
  CHECK(refused == 8);
  CHECK(dropped(r, 2, "handshake") >= 4);
  CHECK(dropped(r, 1, "handshake") >= 2);
  // The real links were never replaced: the run is the clean run, event for event.
  CHECK(without_drops(r.events) == without_drops(clean.events));
  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  CHECK(report.ok);
  CHECK(report.violations.empty());
}

TEST_CASE("an impostor holding agent 0's secret key can be agent 0 only, never agent 1") {
  REQUIRE(kReady);
  const std::string dir = fresh_dir("stolen");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  // What an attacker reads out of agent 0's binary (the file's mode is all that protects it).
  const testing::StolenIdentity stolen = testing::steal_identity(dep.binaries[0].path);
  REQUIRE(stolen.index == 0);
  REQUIRE(stolen.peer_keys.size() == 3);

  auto opt = lockstep(dir + "/run", 80);
  bool as_b_refused = false, as_a_in = false;
  std::size_t forged_sent = 0, named_sent = 0, future_sent = 0;
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick != 20) return;
    // Let the frames of the last tick land before a link is replaced.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    {  // agent 0's key claiming agent 1 towards agent 2: refused
      testing::Impostor i(v.agent_ports[2], 1, stolen.key, 2, stolen.peer_keys[2]);
      as_b_refused = i.acked() && !i.proven() && i.hung_up(2000);
    }
    // As agent 0 itself the stolen key works; every frame that says it comes from agent 1 is
    // dropped on this link, whatever it carries.
    testing::Impostor a(v.agent_ports[2], 0, stolen.key, 2, stolen.peer_keys[2]);
    as_a_in = a.proven();
    if (as_a_in) {
      for (const wire::Message& m : testing::forged_for(1, 0, 1))
        forged_sent += a.send(m, tick - 1, 1) ? 1 : 0;
      // On its own link, as itself, but with fields naming agent 1: the agent core refuses
      // each one (a `forged` event and its counter), whatever the frame's header says.
      for (const wire::Message& m : testing::forged_for(1, 0, 1))
        named_sent += a.send(m, tick - 1, 0) ? 1 : 0;
      // Stamped far ahead of the run: an honest peer is at most one tick ahead in lockstep, so
      // these never reach the core or its inbox (dropped as future_stamp, not as forged).
      for (int k = 0; k < 20; ++k)
        future_sent += a.send(testing::forged_for(1, 0, 1)[0], tick + 1000, 0) ? 1 : 0;
    }
    // The real agent 0 redials and takes its link back before the next tick.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  for (const auto& e : r.errors) MESSAGE(e);
  REQUIRE(r.ok);
  CHECK(as_b_refused);
  CHECK(as_a_in);
  CHECK(forged_sent == testing::forged_for(1, 0, 1).size());
  CHECK(dropped(r, 2, "wrong_sender") >= forged_sent);
  CHECK(named_sent == testing::forged_for(1, 0, 1).size());
  CHECK(dropped(r, 2, "forged") == named_sent);
  std::size_t forged_events = 0;
  for (const auto& e : r.events)
    if (e.value("event", "") == "forged") {
      CHECK(e["agent"] == r.agents.at(2).id);
      CHECK(e["from"] == r.agents.at(0).id);
      CHECK(e["claimed"] == r.agents.at(1).id);
      ++forged_events;
    }
  CHECK(forged_events == named_sent);
  CHECK(future_sent == 20);
  CHECK(dropped(r, 2, "future_stamp") == future_sent);
  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  CHECK(report.ok);
  CHECK(report.violations.empty());
}

TEST_CASE("a record claiming 3000 agents (CRC fixed up) is refused at boot with exit code 2") {
  REQUIRE(kReady);
  const std::string dir = fresh_dir("count");
  const auto dep = testing::make_door_deployment(dir);
  const std::string path = dep.binaries[1].path;
  auto bytes = read_bytes(path);
  const std::size_t at = record_offset(bytes);
  deploy::Header h;
  std::memcpy(&h, bytes.data() + at, sizeof h);
  h.agent_count = 3000;
  h.total_size = 3000 * sizeof(deploy::PeerEntry) + 4096;  // room for the table it claims
  REQUIRE(h.total_size <= deploy::kBlockBytes - deploy::kMarkerBytes);
  h.crc = 0;
  std::memcpy(bytes.data() + at, &h, sizeof h);
  h.crc = crc32(std::span<const std::uint8_t>(bytes.data() + at, h.total_size));
  std::memcpy(bytes.data() + at, &h, sizeof h);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  const auto r = testing::run(path);
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "couplet-agent: embedded deployment record is invalid: agent_count 3000 exceeds its "
        "capacity 256\n");
  const auto info = testing::run(path + " --info");
  CHECK(info.exit_code == 2);
}

TEST_CASE("couplet deploy: fresh keys each time, private files, a fingerprint and no secret") {
  REQUIRE(kReady);
  const std::string dir = fresh_dir("deploy");
  const std::string config = std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json";
  const std::string ports = " --base-port 47650 --control 127.0.0.1:47649";
  REQUIRE(testing::couplet("deploy " + config + " -o " + dir + "/one" + ports).exit_code == 0);
  REQUIRE(testing::couplet("deploy " + config + " -o " + dir + "/two" + ports).exit_code == 0);
  for (const std::string id : {"c1", "h1", "h2"}) {
    CAPTURE(id);
    const std::string one = dir + "/one/" + id, two = dir + "/two/" + id;
    CHECK(mode_of(one) == 0700);
    const auto a = testing::steal_identity(one), b = testing::steal_identity(two);
    CHECK_FALSE(a.key.public_key == b.key.public_key);
    CHECK(std::memcmp(a.key.secret_key.bytes.data(), b.key.secret_key.bytes.data(),
                      wire::kSecretKeySize) != 0);
    CHECK_FALSE(a.host_key == b.host_key);

    const auto info = testing::run(one + " --info");
    REQUIRE(info.exit_code == 0);
    const std::string fp = wire::fingerprint(a.key.public_key).data();
    CHECK(info.out.find("key: " + fp + " ") != std::string::npos);
    CHECK(info.out.find(wire::fingerprint(a.host_key).data()) != std::string::npos);
    // Neither the secret nor even the whole public key is printed.
    CHECK(info.out.find(hex(a.key.secret_key.bytes.data(), wire::kSecretKeySize)) ==
          std::string::npos);
    CHECK(info.out.find(hex(a.key.secret_key.bytes.data(), 8)) == std::string::npos);
    CHECK(info.out.find(hex(a.key.public_key.bytes.data(), wire::kPublicKeySize)) ==
          std::string::npos);
  }
  CHECK(mode_of(dir + "/one/host.key") == 0600);
  // Each record holds its own secret only: agent c1's secret appears in no other binary.
  const auto c1 = testing::steal_identity(dir + "/one/c1");
  for (const std::string id : {"h1", "h2"}) {
    const auto bytes = read_bytes(dir + "/one/" + id);
    CHECK(std::search(bytes.begin(), bytes.end(), c1.key.secret_key.bytes.begin(),
                      c1.key.secret_key.bytes.end()) == bytes.end());
  }
  // The host reads its key back and it is the one the records name.
  const auto info = run::read_deployment(
      {{"c1", dir + "/one/c1"}, {"h1", dir + "/one/h1"}, {"h2", dir + "/one/h2"}});
  CHECK(info.host_identity.public_key == c1.host_key);
  // A host key readable by others is refused.
  ::chmod((dir + "/one/host.key").c_str(), 0644);
  CHECK_THROWS_AS((void)run::read_deployment(
                      {{"c1", dir + "/one/c1"}, {"h1", dir + "/one/h1"}, {"h2", dir + "/one/h2"}}),
                  UserError);
}

TEST_CASE("couplet deploy --revoke leaves the agent out and nobody accepts its key") {
  REQUIRE(kReady);
  const std::string dir = fresh_dir("revoke");
  const std::string config = std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json";
  const auto free = run::pick_free_ports(2);
  // c1 is agent 0, h1 agent 1, h2 agent 2: revoke h1, then claim it towards h2.
  const std::uint16_t base = free[0];
  const std::string ports =
      " --base-port " + std::to_string(base) + " --control 127.0.0.1:" + std::to_string(free[1]);
  REQUIRE(testing::couplet("deploy " + config + " -o " + dir + ports).exit_code == 0);
  const auto before = testing::steal_identity(dir + "/h1");  // its key from a deploy before
  const auto d = testing::couplet("deploy " + config + " -o " + dir + ports + " --revoke h1");
  REQUIRE(d.exit_code == 0);
  CHECK(d.out.find("h1  revoked") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/h1"));
  const auto h2 = testing::steal_identity(dir + "/h2");
  REQUIRE(h2.peer_keys.size() == 3);
  CHECK(h2.peer_keys[1].empty());
  CHECK_FALSE(h2.peer_keys[0].empty());
  const auto h2_info = testing::run(dir + "/h2 --info");
  CHECK(h2_info.out.find("1 revoked peer") != std::string::npos);
  CHECK(testing::couplet("deploy " + config + " -o " + dir + "/x" + ports + " --revoke nobody")
            .exit_code == 2);

  // h2 listens; handshakes claiming h1, with its old key or with h2's own key, are refused.
  Spawned agent(dir + "/h2");
  const std::uint16_t h2_port = static_cast<std::uint16_t>(base + 2);
  REQUIRE(listening(h2_port, 5000));
  for (const wire::KeyPair& k : {before.key, h2.key}) {
    testing::Impostor i(h2_port, 1, k, 2, h2.key.public_key);
    CHECK_FALSE(i.proven());
    CHECK(i.hung_up(2000));
  }
  // c1's genuine key still gets in: the port and the check are real.
  const auto c1 = testing::steal_identity(dir + "/c1");
  testing::Impostor ok(h2_port, 0, c1.key, 2, h2.key.public_key);
  CHECK(ok.proven());
  CHECK_FALSE(ok.hung_up(500));
}
