// The endpoints under abuse, as real processes: floods of silent sockets on the host's control
// port and on a restarting agent's port, an impostor that takes a link and goes silent in
// lockstep, and a host killed during boot (docs/protocol.md §8).
#include <doctest/doctest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "firmware/net/node.h"
#include "firmware/net/runtime.h"
#include "host/run/control_port.h"
#include "host/run/run.h"
#include "host/verify/verifier.h"
#include "tests/support/door.h"
#include "tests/support/hostile.h"
#include "tests/support/impostor.h"
#include "tests/support/process.h"

using namespace couplet;
using Clock = std::chrono::steady_clock;

namespace {

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-endpoints-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

long rss_kib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  return -1;
}

void raise_nofile() {
  rlimit lim{};
  REQUIRE(getrlimit(RLIMIT_NOFILE, &lim) == 0);
  lim.rlim_cur = lim.rlim_max;
  REQUIRE(setrlimit(RLIMIT_NOFILE, &lim) == 0);
}

// A connection that says nothing; opened without blocking on a full backlog.
int silent_connect(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 || errno == EINPROGRESS)
    return fd;
  ::close(fd);
  return -1;
}

// Whether the other end has closed `fd` (EOF or reset), without waiting.
bool hung_up(int fd) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, 0) <= 0) return false;
  char b[64];
  const ssize_t n = ::recv(fd, b, sizeof b, MSG_DONTWAIT);
  return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
}

// Every "mesh complete ... after N ms" an agent's log reports, in order.
std::vector<long> mesh_times_ms(const std::string& log_path) {
  std::vector<long> out;
  const std::string log = testing::read_file(log_path);
  const std::regex re("mesh complete \\([0-9]+ peers\\) after ([0-9]+) ms");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back(std::stol((*it)[1].str()));
  return out;
}

bool process_gone(int pid) {
  return pid > 0 && ::kill(pid, 0) == -1 && errno == ESRCH;
}

// The processes whose parent is `parent` (from /proc).
std::vector<int> children_of(pid_t parent) {
  std::vector<int> pids;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close_paren = text.rfind(')');
    if (close_paren == std::string::npos) continue;
    std::istringstream rest(text.substr(close_paren + 2));
    char state = 0;
    int ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) pids.push_back(std::stoi(name));
  }
  return pids;
}

// Reaps every child (orphans are reparented here) until none is left or `limit_s` has passed
// since `from`; their exit codes by pid.
std::map<int, int> reap_all(Clock::time_point from, double limit_s) {
  std::map<int, int> codes;
  for (;;) {
    int st = 0;
    const pid_t p = ::waitpid(-1, &st, WNOHANG);
    if (p > 0) {
      codes[p] = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      continue;
    }
    if (p < 0 && errno == ECHILD) break;
    if (std::chrono::duration<double>(Clock::now() - from).count() > limit_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return codes;
}

void print_errors(const run::RunResult& r) {
  for (const auto& e : r.errors) MESSAGE(e);
}

}  // namespace

TEST_CASE(
    "3000 silent sockets on the control port and 500 on a restarting agent's port: "
    "memory stays bounded, the agent rejoins within the bound, the run verifies") {
  raise_nofile();
  const std::string dir = fresh_dir("flood");
  auto dep = testing::make_door_deployment(dir + "/agents");
  dep.scenario.failures = {{"m1", 5.0, scenario::FailureKind::kCrash, 12.0}};
  run::RunOptions opt;
  opt.ticks = 60;
  opt.rundir = dir + "/run";
  opt.quiet = true;

  std::atomic<bool> stop{false};
  std::atomic<long> rss_before{0}, rss_after{0};
  std::vector<int> host_fds, agent_fds;
  std::thread host_flood, agent_flood;
  Clock::time_point restart_begin, restart_end;
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick == 3) {
      rss_before = rss_kib();
      host_flood = std::thread([&, port = v.control_port] {
        while (host_fds.size() < 3000 && !stop) {
          const int fd = silent_connect(port);
          if (fd >= 0)
            host_fds.push_back(fd);
          else
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      });
    }
    if (tick == 11) {
      // m1 went down before tick 10 and comes back before tick 24: its new process meets 500
      // strangers as soon as it listens again.
      agent_flood = std::thread([&, port = v.agent_ports[2]] {
        while (!stop && agent_fds.size() < 500) {
          const int fd = silent_connect(port);
          if (fd >= 0) {
            agent_fds.push_back(fd);
            continue;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
      });
    }
    // However fast the run: all 3000 are connected (queued at the host if need be) before m1's
    // restart, and all 500 at m1 before the end.
    if (tick == 20 && host_flood.joinable()) host_flood.join();
    if (tick == 40 && agent_flood.joinable()) agent_flood.join();
    if (tick == 23) restart_begin = Clock::now();
    if (tick == 24) restart_end = Clock::now();
    if (tick == 55) rss_after = rss_kib();
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  stop = true;
  if (host_flood.joinable()) host_flood.join();
  if (agent_flood.joinable()) agent_flood.join();
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(r.ticks == 60);
  CHECK(host_fds.size() == 3000);
  CHECK(agent_fds.size() == 500);
  // The host hung up on every stranger (evicted or timed out): none holds a slot or a buffer.
  std::size_t host_closed = 0, agent_closed = 0;
  for (const int fd : host_fds) host_closed += hung_up(fd) ? 1 : 0;
  for (const int fd : agent_fds) agent_closed += hung_up(fd) ? 1 : 0;
  for (const int fd : host_fds) ::close(fd);
  for (const int fd : agent_fds) ::close(fd);
  CHECK(host_closed == 3000);
  CHECK(agent_closed == 500);

  const long grown = rss_after - rss_before;
  MESSAGE("host RSS before the flood " << rss_before.load() << " KiB, after " << rss_after.load()
                                       << " KiB (" << grown << " KiB)");
  // Strangers can hold at most kMaxControlPending receive buffers at once. The bound is the
  // system allocator's: AddressSanitizer's keeps freed blocks in quarantine and its own caches, so
  // the resident size measures the sanitizer there (the buffers' release is still checked above,
  // and leaks by its leak check).
#if !defined(__SANITIZE_ADDRESS__)
  CHECK(grown < 16 * 1024);
#endif

  const auto& m1 = r.agents[2];
  CHECK(m1.restarts == 1);
  CHECK(m1.exit == "ok");
  const std::vector<long> mesh = mesh_times_ms(m1.log_path);
  REQUIRE(mesh.size() == 2);
  const double restart_s = std::chrono::duration<double>(restart_end - restart_begin).count();
  MESSAGE("m1 rejoined: mesh complete " << mesh[1] << " ms after its restart; tick 23 to 24 took "
                                        << restart_s << " s");
  // The bound of docs/protocol.md §8: within the dialler's own handshake timeout.
  CHECK(mesh[1] < firmware::net::kDialHandshakeTimeoutMs);
  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  if (!report.ok) MESSAGE(verify::to_text(report));
  CHECK(report.ok);
}

namespace {

// Plays agent `thief.index` towards `port` with its stolen key pair (as if read out of its
// binary): the initiator's half of the handshake, then silence. Returns the link, or nullptr.
std::unique_ptr<testing::Impostor> take_link(std::uint16_t port,
                                             const testing::StolenIdentity& thief,
                                             std::uint16_t responder) {
  auto s = std::make_unique<testing::Impostor>(port, thief.index, thief.key, responder,
                                               thief.peer_keys.at(responder));
  return s->proven() ? std::move(s) : nullptr;
}

}  // namespace

TEST_CASE("an impostor that takes a link during lockstep and goes silent does not stall it") {
  const std::string dir = fresh_dir("impostor");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  run::RunOptions opt;
  opt.ticks = 60;
  opt.quiet = true;
  opt.rundir = dir + "/clean";
  const auto clean = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  REQUIRE(clean.ok);

  const testing::StolenIdentity thief = testing::steal_identity(dep.binaries[0].path);
  REQUIRE(thief.index == 0);
  int taken = 0, silent = 0;
  std::vector<std::unique_ptr<testing::Impostor>> impostors;
  std::vector<int> quiet;
  opt.rundir = dir + "/attacked";
  opt.tick_timeout = 5.0;
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick % 6 != 3) return;
    // Before this tick's frames: b1 replaces c1's link with the impostor's, which then says
    // nothing; what b1 sends "c1" is lost until c1 dials again.
    const int fd = silent_connect(v.agent_ports[1]);
    if (fd >= 0) {
      quiet.push_back(fd);
      ++silent;
    }
    if (auto s = take_link(v.agent_ports[1], thief, 1)) {
      impostors.push_back(std::move(s));
      ++taken;
    }
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  for (const int fd : quiet) ::close(fd);
  print_errors(r);
  MESSAGE(taken << " links taken over, " << silent << " silent connections");
  REQUIRE(r.ok);
  CHECK(r.ticks == 60);
  CHECK(taken > 5);
  // Every tick ran (no "tick … timed out"): what a replaced link lost after being counted in
  // TickDone was sent again. What could not be sent while c1's link was down was never counted;
  // the collector's re-sent requests cover it, and the door still opens only with both switches.
  CHECK(r.agents[0].deliveries >= 1);
  CHECK(clean.agents[0].deliveries >= r.agents[0].deliveries);
  CHECK(verify::verify_trace(dep.scenario, dep.nbas, r.events).ok);
}

TEST_CASE("couplet run killed during boot: every agent exits within the boot bound") {
  // Orphans are reparented here, so their exit codes can be read.
  REQUIRE(::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0);
  const std::string dir = fresh_dir("killed");
  const std::string out = dir + "/run";
  const pid_t host = ::fork();
  REQUIRE(host >= 0);
  if (host == 0) {
    ::execl(COUPLET_CLI, COUPLET_CLI, "run", "configs/warehouse.json", "-o", out.c_str(), "--ticks",
            "50", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // The agents are the host's children; kill the host as soon as they are there.
  const auto children = [&] { return children_of(host); };
  std::vector<int> agents;
  const auto until = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < until) {
    agents = children();
    if (!agents.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  REQUIRE(!agents.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  agents = children();
  ::kill(host, SIGKILL);
  const auto killed = Clock::now();
  int status = 0;
  REQUIRE(::waitpid(host, &status, 0) == host);
  // The host's default boot timeout (10 s + 0.1 s per deployed agent), plus the agents' 5 s.
  std::size_t deployed = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(out + "/agents"))
    ++deployed;
  const double bound = std::ceil(10.0 + 0.1 * static_cast<double>(deployed)) + 5.0;
  const std::map<int, int> codes = reap_all(killed, bound + 5.0);  // also those spawned late
  const double took = std::chrono::duration<double>(Clock::now() - killed).count();
  MESSAGE(codes.size() << " agents had started; the last exited " << took
                       << " s after the host was killed (bound " << bound << " s)");
  CHECK(codes.size() >= agents.size());
  for (const auto& [pid, code] : codes) {
    INFO("orphan " << pid);
    CHECK((code == firmware::net::kExitBootTimeout || code == firmware::net::kExitHostLost));
  }
  // An instrumented agent's exit (leak check, shadow memory teardown) takes seconds on a loaded
  // machine; the bound is the agents' own timer, the slack is only for the process to end.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  constexpr double kExitSlack = 5.0;
#else
  constexpr double kExitSlack = 1.0;
#endif
  CHECK(took <= bound + kExitSlack);
  for (const int pid : agents) {
    INFO("agent pid " << pid);
    CHECK(process_gone(pid));
    CHECK(codes.count(pid) == 1);  // booting: exit 6 (the boot bound); booted: 3 (host lost)
  }
}

TEST_CASE("couplet run killed during a realtime run: every agent stops after the short grace") {
  REQUIRE(::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0);
  const std::string dir = fresh_dir("killed-realtime");
  const std::string out = dir + "/run";
  const pid_t host = ::fork();
  REQUIRE(host >= 0);
  if (host == 0) {
    ::execl(COUPLET_CLI, COUPLET_CLI, "run", "configs/warehouse.json", "-o", out.c_str(), "--clock",
            "realtime", "--duration", "120", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Running: every agent's log says its mesh is complete, and Start has had time to arrive.
  const auto booted = [&] {
    std::size_t logs = 0, complete = 0;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(out + "/logs", ec)) {
      ++logs;
      complete += testing::read_file(e.path().string()).find("mesh complete") != std::string::npos;
    }
    return logs > 0 && complete == logs;
  };
  const auto until = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < until && !booted())
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(booted());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const std::vector<int> agents = children_of(host);
  REQUIRE(!agents.empty());
  ::kill(host, SIGKILL);
  const auto killed = Clock::now();
  int status = 0;
  REQUIRE(::waitpid(host, &status, 0) == host);
  // The grace, one step (0.5 s at scale 1) and the stop itself.
  const double bound = static_cast<double>(firmware::net::kHostGraceMs) / 1000.0 + 0.5 + 1.0;
  const std::map<int, int> codes = reap_all(killed, bound + 10.0);
  const double took = std::chrono::duration<double>(Clock::now() - killed).count();
  MESSAGE(codes.size() << " agents; the last stopped " << took << " s after the host was killed");
  CHECK(codes.size() == agents.size());
  CHECK(took <= bound);
  for (const int pid : agents) {
    INFO("agent pid " << pid);
    REQUIRE(codes.count(pid) == 1);
    CHECK(codes.at(pid) == firmware::net::kExitHostLost);
  }
  // They kept stepping through the grace and said why they stopped.
  const std::string log = testing::read_file(
      out + "/logs/" +
      std::filesystem::directory_iterator(out + "/logs")->path().filename().string());
  CHECK(log.find("redialling for 2000 ms") != std::string::npos);
  CHECK(log.find("did not come back within 2000 ms") != std::string::npos);
}
