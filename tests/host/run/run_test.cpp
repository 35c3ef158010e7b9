// Runs the hand-built door deployment (tests/support/door.h) as real agent processes through
// run_deployment: lockstep and realtime, determinism, the memory budget (no heap allocation after
// boot), hostile peers, agents that die or stall, and that nothing is left running afterwards.
#include <doctest/doctest.h>

#include <signal.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "host/run/run.h"
#include "host/util/error.h"
#include "host/verify/verifier.h"
#include "shared/wire/run_stats.h"
#include "tests/support/door.h"
#include "tests/support/hostile.h"
#include "tests/support/process.h"
#include "tests/support/runs.h"

using namespace couplet;
using nlohmann::json;

namespace {

std::string fresh_dir(const std::string& name) {
  return testing::fresh_dir("couplet-run-test", name);
}

using testing::lockstep;

bool process_gone(int pid) {
  return pid > 0 && ::kill(pid, 0) == -1 && errno == ESRCH;
}

std::size_t count(const std::vector<json>& events, const std::string& agent,
                  const std::string& event) {
  std::size_t n = 0;
  for (const auto& e : events) n += e["agent"] == agent && e["event"] == event ? 1 : 0;
  return n;
}

using testing::without_drops;

void print_errors(const run::RunResult& r) {
  for (const auto& e : r.errors) MESSAGE(e);
}

}  // namespace

TEST_CASE("a lockstep run boots every agent, records a complete trace that verifies, and stops") {
  const std::string dir = fresh_dir("lockstep");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  const auto r =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run", 80));
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(r.ticks == 80);
  CHECK(r.clock == "lockstep");
  CHECK(r.sim_seconds == doctest::Approx(40.0));
  REQUIRE(r.agents.size() == 3);
  for (const auto& a : r.agents) {
    CHECK(a.exit == "ok");
    CHECK(a.booted);
    CHECK(a.stats_received);
    CHECK(a.steps == 80);
    CHECK(count(r.events, a.id, "boot") == 1);
    CHECK(count(r.events, a.id, "arrive") >= 1);
    CHECK(count(r.events, a.id, "stats") == 1);
    CHECK(process_gone(a.pid));  // reaped: Stop left nothing behind
  }
  // The collector crossed the door and came back: deliveries need both switches held.
  CHECK(r.agents[0].deliveries >= 2);
  CHECK(count(r.events, "c1", "request") >= 2);
  CHECK(count(r.events, "b1", "reply") >= 1);
  CHECK(count(r.events, "m1", "reply") >= 1);
  CHECK(r.messages.at("request") >= 2);

  // The files: one JSON object per line, sorted by (tick, agent index), stats last per agent.
  const std::string text = testing::read_file(r.trace_path);
  std::size_t lines = 0, last_tick = 0;
  const std::vector<std::string> order = {"c1", "b1", "m1"};
  std::string last_agent;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t nl = text.find('\n', at);
    REQUIRE(nl != std::string::npos);
    const json e = json::parse(text.substr(at, nl - at));
    const std::size_t tick = e["tick"].get<std::size_t>();
    CHECK(tick >= last_tick);
    CHECK(e["t"].get<double>() == doctest::Approx(0.5 * static_cast<double>(tick)));
    if (tick == last_tick && !last_agent.empty()) {
      const auto pos = [&](const std::string& id) {
        return std::find(order.begin(), order.end(), id) - order.begin();
      };
      CHECK(pos(e["agent"].get<std::string>()) >= pos(last_agent));
    }
    last_tick = tick;
    last_agent = e["agent"].get<std::string>();
    ++lines;
    at = nl + 1;
  }
  CHECK(lines == r.events.size());
  const json summary = json::parse(testing::read_file(r.summary_path));
  CHECK(summary["scenario"] == "door");
  CHECK(summary["ticks"] == 80);
  CHECK(summary["clock"] == "lockstep");
  CHECK(summary["agents"].size() == 3);
  CHECK(summary["agents"][0]["exit"] == "ok");
  CHECK(summary["agents"][0]["deliveries"] == r.agents[0].deliveries);

  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  if (!report.ok) MESSAGE(verify::to_text(report));
  CHECK(report.ok);
  CHECK(report.agents[0].accepting_visits == r.agents[0].deliveries);
  CHECK(report.agents[0].requests_answered >= 2);
}

TEST_CASE("the same lockstep run twice gives a byte-identical trace.jsonl") {
  const std::string dir = fresh_dir("twice");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  const auto a =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run1", 70));
  const auto b =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run2", 70));
  print_errors(a);
  print_errors(b);
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  const std::string ta = testing::read_file(a.trace_path);
  CHECK(ta.size() > 1000);
  CHECK(ta == testing::read_file(b.trace_path));
}

TEST_CASE("memory budget: no agent allocates on the heap after boot in a whole lockstep run") {
  const std::string dir = fresh_dir("budget");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  const auto r =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run", 120));
  print_errors(r);
  REQUIRE(r.ok);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  MESSAGE("sanitizer build: the agents keep the sanitizer's allocator and count nothing");
  return;
#endif
  for (const auto& a : r.agents) {
    INFO(a.id);
    REQUIRE(a.allocations_after_boot.has_value());
    CHECK(*a.allocations_after_boot == 0);
    CHECK(a.handler_fallbacks == 0);  // every async operation fit its static block
    CHECK(a.handler_bytes > 0);
    CHECK(a.handler_bytes <= 256);
  }
  // The counter is real: the agents do allocate while booting (libsodium, Asio's reactor).
  const std::string log = testing::read_file(r.agents[0].log_path);
  CHECK(log.find("0 allocations after boot") != std::string::npos);
  CHECK(r.agents[0].deliveries >= 3);
}

TEST_CASE("hostile peers are refused or dropped and the mission runs as without them") {
  const std::string dir = fresh_dir("hostile");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  const auto clean =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/clean", 60));
  REQUIRE(clean.ok);

  auto opt = lockstep(dir + "/attacked", 60);
  std::vector<bool> closed;
  std::vector<std::thread> host_attacks;
  std::atomic<int> host_closed{0};
  std::atomic<bool> running{true};
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick > 20 && host_closed < 2) {
      // The host serves its control port between ticks, on this thread: a short pause per tick
      // lets the attacking threads connect and send on a busy machine (lockstep time does not
      // move meanwhile, so the trace is the clean run's).
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      return;
    }
    if (tick != 5 && tick != 20) return;
    const std::uint16_t c1 = v.agent_ports[0], b1 = v.agent_ports[1];
    {  // garbage at the agent nobody dials
      testing::RawClient s(c1);
      s.send(testing::garbage(3000));
      closed.push_back(s.closed_within(5000));
    }
    {  // a Hello under a key nobody deployed
      testing::RawClient s(b1);
      s.send(testing::frame(testing::wrong_key(), 0, 1, wire::Hello{0, wire::Ephemeral{}}));
      closed.push_back(s.closed_within(5000));
    }
    {  // a flood of frames sealed with the wrong key
      testing::RawClient s(b1);
      s.send(testing::flood(2000, 0));
      closed.push_back(s.closed_within(5000));
    }
    {  // a header announcing an oversized payload
      testing::RawClient s(c1);
      std::vector<std::uint8_t> h = {
          0x43, 0x4C, wire::kVersion, 5, 0xFF, 0xFF, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
      s.send(h);
      closed.push_back(s.closed_within(5000));
    }
    // Garbage at the host's control port, from another thread: the host serves it while the
    // run goes on (this hook runs on the host's own thread).
    host_attacks.emplace_back([port = v.control_port, &host_closed, &running] {
      testing::RawClient s(port);
      s.send(testing::garbage(500, 3));
      // Counted only when the host hung up while the run went on (after it, everyone is closed).
      if (s.closed_within(5000) && running) ++host_closed;
    });
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  running = false;
  for (auto& t : host_attacks) t.join();
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(host_closed == 2);
  REQUIRE(closed.size() == 8);
  for (std::size_t i = 0; i < closed.size(); ++i) {
    INFO("attack " << i);
    CHECK(closed[i]);
  }
  CHECK(r.agents[0].dropped.count("handshake"));
  CHECK(r.agents[1].dropped.count("unauthenticated"));
  CHECK(r.agents[1].dropped.at("handshake") >= 4);
  CHECK(count(r.events, "c1", "dropped") >= 1);
  CHECK(without_drops(r.events) == without_drops(clean.events));
  for (const auto& a : r.agents)  // strangers cost no heap either (none in sanitizer builds)
    CHECK(a.allocations_after_boot.value_or(0) == 0);
  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  CHECK(report.ok);
}

TEST_CASE("a realtime run on the agents' own clocks completes and verifies") {
  const std::string dir = fresh_dir("realtime");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  run::RunOptions opt;
  opt.clock = wire::ClockMode::kRealtime;
  opt.duration = 20.0;  // simulated seconds
  opt.scale = 10.0;     // so about 2 s of wall time
  opt.rundir = dir + "/run";
  opt.quiet = true;
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(r.clock == "realtime");
  CHECK(r.wall_seconds < 15.0);
  CHECK(r.ticks >= 30);
  for (const auto& a : r.agents) {
    CHECK(a.exit == "ok");
    CHECK(count(r.events, a.id, "boot") == 1);
    CHECK(a.steps >= 30);
    CHECK(process_gone(a.pid));
  }
  CHECK(r.agents[0].deliveries >= 1);
  for (const auto& a : r.agents) {
    CHECK(a.allocations_after_boot.value_or(0) == 0);
    CHECK(a.handler_fallbacks == 0);
  }
  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  if (!report.ok) MESSAGE(verify::to_text(report));
  CHECK(report.ok);
}

TEST_CASE("an agent stalled before boot is named by the boot timeout") {
  const std::string dir = fresh_dir("boot-timeout");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  auto opt = lockstep(dir + "/run", 10);
  opt.boot_timeout = 1.5;
  opt.stop_grace = 0.5;
  std::vector<int> pids;
  opt.on_spawned = [&](const run::RunView& v) {
    pids = v.pids;
    ::kill(v.pids[2], SIGSTOP);  // m1 never gets to connect
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  CHECK_FALSE(r.ok);
  REQUIRE_FALSE(r.errors.empty());
  CHECK(r.errors[0].find("boot timeout") != std::string::npos);
  CHECK(r.errors[0].find("m1") != std::string::npos);
  CHECK(r.agents[2].exit == "killed");
  for (int pid : pids) CHECK(process_gone(pid));
}

TEST_CASE("an agent that stops answering is named by the tick timeout and killed") {
  const std::string dir = fresh_dir("tick-timeout");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  auto opt = lockstep(dir + "/run", 40);
  opt.tick_timeout = 2.0;
  opt.stop_grace = 1.0;
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick == 6) ::kill(v.pids[1], SIGSTOP);
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  CHECK_FALSE(r.ok);
  REQUIRE_FALSE(r.errors.empty());
  // b1 for sure; an agent still waiting for b1's messages cannot answer either.
  const std::string prefix = "tick 6 timed out after 2 s; agents that did not answer: ";
  CHECK(r.errors[0].rfind(prefix, 0) == 0);
  CHECK(r.errors[0].find("b1") != std::string::npos);
  CHECK(r.agents[1].exit == "killed");
  for (const auto& a : r.agents) CHECK(process_gone(a.pid));
}

TEST_CASE("an agent that dies during the run is reported with its exit") {
  const std::string dir = fresh_dir("dies");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  auto opt = lockstep(dir + "/run", 40);
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick == 8) ::kill(v.pids[0], SIGKILL);
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  CHECK_FALSE(r.ok);
  REQUIRE_FALSE(r.errors.empty());
  CHECK(r.errors[0].find("agent c1 died unexpectedly during tick 8 (killed by signal 9") == 0);
  CHECK(r.agents[0].exit == "crashed");
  for (const auto& a : r.agents) CHECK(process_gone(a.pid));
}

TEST_CASE("a deployment with a corrupted image fails at boot with the agent's reason") {
  const std::string dir = fresh_dir("corrupt");
  auto dep = testing::make_door_deployment(dir + "/agents");
  auto records = dep.records;
  records[1].images[1][100] ^= 0x40;  // b1's own image
  const auto bad = deploy::write_agents(dir + "/agents", COUPLET_AGENT, {records[1]});
  auto opt = lockstep(dir + "/run", 10);
  opt.boot_timeout = 5.0;
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  CHECK_FALSE(r.ok);
  REQUIRE_FALSE(r.errors.empty());
  CHECK(r.errors[0].find("agent b1 died unexpectedly during boot (exit code 2: couplet-agent: "
                         "embedded model image for group 'belt_t' is invalid: checksum "
                         "mismatch)") == 0);
  for (const auto& a : r.agents) CHECK(process_gone(a.pid));
}

TEST_CASE("run inputs that do not fit together are refused") {
  const std::string dir = fresh_dir("inputs");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  auto opt = lockstep(dir + "/run", 10);
  auto binaries = dep.binaries;
  binaries.pop_back();
  CHECK_THROWS_WITH_AS(run::run_deployment(dep.scenario, dep.models, binaries, opt),
                       "no binary for agent 'm1'", UserError);
  auto models = dep.models;
  models.pop_back();
  CHECK_THROWS_WITH_AS(run::run_deployment(dep.scenario, models, dep.binaries, opt),
                       "run: no model for group 'belt_m'", UserError);
  opt.duration = 3.0;
  CHECK_THROWS_AS(run::run_deployment(dep.scenario, dep.models, dep.binaries, opt), UserError);
}

namespace {

std::vector<json> events_of(const std::vector<json>& events, const std::string& agent,
                            const std::string& event) {
  std::vector<json> out;
  for (const auto& e : events)
    if (e["agent"] == agent && e["event"] == event) out.push_back(e);
  return out;
}

}  // namespace

TEST_CASE("a scheduled break and repair run to the end and are recorded as executed") {
  const std::string dir = fresh_dir("break");
  auto dep = testing::make_door_deployment(dir + "/agents");
  dep.scenario.failures = {{"b1", 10.0, scenario::FailureKind::kBreak, 20.0}};
  const auto r =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run", 60));
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(r.ticks == 60);
  for (const auto& a : r.agents) {
    CHECK(a.exit == "ok");
    CHECK(a.restarts == 0);
    CHECK(a.steps == 60);  // a broken agent is still stepped
  }
  REQUIRE(r.failures.size() == 1);
  CHECK(r.failures[0].agent == "b1");
  CHECK(r.failures[0].tick == 20u);  // ceil(10 s / 0.5 s)
  CHECK(r.failures[0].repair_tick == 40u);
  const json summary = json::parse(testing::read_file(r.summary_path));
  CHECK(summary["ok"] == true);
  REQUIRE(summary["failures"].size() == 1);
  CHECK(summary["failures"][0].dump() ==
        R"({"agent":"b1","at":10.0,"kind":"break","repair_at":20.0,"repair_tick":40,"tick":20})");
  CHECK(summary["agents"][1]["restarts"] == 0);
  // The agent's own trace of the Break and Repair it got, at the ticks they preceded.
  const auto breaks = events_of(r.events, "b1", "break");
  const auto repairs = events_of(r.events, "b1", "repair");
  REQUIRE(breaks.size() == 1);
  REQUIRE(repairs.size() == 1);
  CHECK(breaks[0]["tick"] == 20);
  CHECK(repairs[0]["tick"] == 40);
  CHECK(repairs[0]["kind"] == "break");
  CHECK(repairs[0]["failure"] == breaks[0]["failure"]);
  CHECK(breaks[0]["failure"] == (20 << 8 | 1));  // (tick of the warning << 8) | agent index
  // It warned the team itself.
  const auto warned = events_of(r.events, "b1", "warning");
  CHECK(std::any_of(warned.begin(), warned.end(), [](const json& e) {
    return e["sent"] == true && e["failed"] == "b1" && e["kind"] == "break";
  }));
}

TEST_CASE("an injected crash kills the agent before its tick; the run goes on without it") {
  const std::string dir = fresh_dir("crash");
  auto dep = testing::make_door_deployment(dir + "/agents");
  dep.scenario.failures = {{"m1", 5.0, scenario::FailureKind::kCrash, std::nullopt}};
  auto opt = lockstep(dir + "/run", 40);
  int pid = -1;
  std::vector<bool> alive_before, gone_at;
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick == 1) pid = v.pids[2];
    if (tick == 9) alive_before = {!v.down[2], !process_gone(v.pids[2])};
    if (tick == 10) gone_at = {static_cast<bool>(v.down[2]), process_gone(pid)};
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  print_errors(r);
  REQUIRE(r.ok);  // an injected crash is not a run error
  CHECK(r.ticks == 40);
  CHECK(alive_before == std::vector<bool>{true, true});
  CHECK(gone_at == std::vector<bool>{true, true});  // killed and reaped before Tick(10)
  CHECK(r.agents[2].exit == "crashed (injected)");
  CHECK(r.agents[2].exit_signal == SIGKILL);
  CHECK_FALSE(r.agents[2].stats_received);
  CHECK(r.agents[0].exit == "ok");
  CHECK(r.agents[1].exit == "ok");
  CHECK(r.agents[0].steps == 40);
  REQUIRE(r.failures.size() == 1);
  CHECK(r.failures[0].tick == 10u);
  CHECK_FALSE(r.failures[0].repair_tick.has_value());

  // The host's crash line, where m1 last arrived; nothing of m1 after it.
  const auto crashes = events_of(r.events, "m1", "crash");
  REQUIRE(crashes.size() == 1);
  std::string last_region;
  for (const auto& e : r.events)
    if (e["agent"] == "m1" && e["tick"] < 10 && (e["event"] == "arrive" || e["event"] == "boot"))
      last_region = e["region"];
  CHECK(crashes[0] == json::parse(R"({"tick":10,"t":5.0,"agent":"m1","event":"crash",)"
                                  R"("kind":"crash","failure":null,"region":")" +
                                  last_region + R"("})"));
  for (const auto& e : r.events)
    if (e["agent"] == "m1") CHECK(e["tick"] <= 10);
  const json summary = json::parse(testing::read_file(r.summary_path));
  CHECK(summary["ok"] == true);
  CHECK(summary["agents"][2]["exit"] == "crashed (injected)");
  CHECK(summary["failures"][0]["tick"] == 10);
  CHECK(summary["failures"][0]["repair_tick"] == nullptr);
  for (const auto& a : r.agents) CHECK(process_gone(a.pid));
}

TEST_CASE("a repaired crash restarts the binary where the robot stood and the run goes on") {
  const std::string dir = fresh_dir("restart");
  auto dep = testing::make_door_deployment(dir + "/agents");
  dep.scenario.failures = {{"m1", 5.0, scenario::FailureKind::kCrash, 12.0}};
  auto opt = lockstep(dir + "/run", 60);
  std::vector<int> pids;
  std::vector<bool> down_at;
  opt.on_tick = [&](std::uint32_t tick, const run::RunView& v) {
    if (tick == 9 || tick == 24) pids.push_back(v.pids[2]);
    if (tick == 10 || tick == 23 || tick == 24) down_at.push_back(v.down[2]);
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(r.ticks == 60);
  CHECK(down_at == std::vector<bool>{true, true, false});
  REQUIRE(pids.size() == 2);
  CHECK(pids[0] != pids[1]);
  CHECK(process_gone(pids[0]));
  const auto& m1 = r.agents[2];
  CHECK(m1.exit == "ok");  // its last process stopped cleanly
  CHECK(m1.restarts == 1);
  CHECK(m1.stats_received);
  CHECK(m1.steps == 60 - 24 + 1);  // the new process steps from tick 24 on
  REQUIRE(r.failures.size() == 1);
  CHECK(r.failures[0].tick == 10u);
  CHECK(r.failures[0].repair_tick == 24u);

  const auto crashes = events_of(r.events, "m1", "crash");
  const auto boots = events_of(r.events, "m1", "boot");
  REQUIRE(crashes.size() == 1);
  REQUIRE(boots.size() == 2);
  CHECK(boots[0]["restart"] == false);
  CHECK(boots[1]["restart"] == true);
  CHECK(boots[1]["tick"] == 24);                      // sent with its first step
  CHECK(boots[1]["region"] == crashes[0]["region"]);  // --at: where it stood
  const auto repairs = events_of(r.events, "m1", "repair");
  REQUIRE(repairs.size() == 1);
  CHECK(repairs[0]["kind"] == "crash");
  // Nothing of m1 while it was down.
  for (const auto& e : r.events)
    if (e["agent"] == "m1" && e["event"] != "crash") CHECK((e["tick"] < 10 || e["tick"] >= 24));
  // The one log holds both processes, the restart's arguments in between.
  const std::string log = testing::read_file(m1.log_path);
  const auto mark = log.find("--- couplet run: restarted before tick 24: --restart --at ");
  REQUIRE(mark != std::string::npos);
  CHECK(log.find("mesh complete", mark) != std::string::npos);
  const json summary = json::parse(testing::read_file(r.summary_path));
  CHECK(summary["ok"] == true);
  CHECK(summary["agents"][2]["restarts"] == 1);
  CHECK(summary["failures"][0]["repair_tick"] == 24);
  for (const auto& a : r.agents) CHECK(process_gone(a.pid));

  // Lockstep with a restart still repeats itself byte for byte.
  const auto again =
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run2", 60));
  REQUIRE(again.ok);
  CHECK(testing::read_file(r.trace_path) == testing::read_file(again.trace_path));
}

TEST_CASE("a crash in a realtime run kills the agent at its simulated time") {
  const std::string dir = fresh_dir("realtime-crash");
  auto dep = testing::make_door_deployment(dir + "/agents");
  dep.scenario.failures = {{"m1", 6.0, scenario::FailureKind::kCrash, std::nullopt}};
  run::RunOptions opt;
  opt.clock = wire::ClockMode::kRealtime;
  opt.duration = 20.0;
  opt.scale = 10.0;
  opt.rundir = dir + "/run";
  opt.quiet = true;
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  print_errors(r);
  REQUIRE(r.ok);
  CHECK(r.agents[2].exit == "crashed (injected)");
  REQUIRE(r.failures.size() == 1);
  REQUIRE(r.failures[0].tick.has_value());
  CHECK(*r.failures[0].tick >= 12u);  // best effort: not before its time
  const auto crashes = events_of(r.events, "m1", "crash");
  REQUIRE(crashes.size() == 1);
  CHECK(crashes[0]["t"].get<double>() >= 6.0);
  CHECK(crashes[0]["t"].get<double>() < 12.0);
  CHECK(r.agents[0].exit == "ok");
}

TEST_CASE("a schedule that does not fit the run is refused before anything starts") {
  const std::string dir = fresh_dir("bad-schedule");
  auto dep = testing::make_door_deployment(dir + "/agents");
  dep.scenario.failures = {{"m1", 50.0, scenario::FailureKind::kCrash, std::nullopt}};
  CHECK_THROWS_WITH_AS(
      run::run_deployment(dep.scenario, dep.models, dep.binaries, lockstep(dir + "/run", 40)),
      "scenario: /failures/0/at: the failure at 50 s is after the end of the run (the run ends "
      "at 20 s, tick 40)",
      UserError);
  CHECK_FALSE(std::filesystem::exists(dir + "/run/trace.jsonl"));
}

namespace {

// Replaces a deployed binary (its process keeps running from the unlinked file) with a script.
void replace_binary(const std::string& path, const std::string& script) {
  std::filesystem::remove(path);
  std::ofstream(path) << "#!/bin/sh\n" << script << "\n";
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
}

}  // namespace

TEST_CASE("a restart that dies or does not boot in time ends the run with a clear error") {
  for (const bool hang : {false, true}) {
    CAPTURE(hang);
    const std::string dir = fresh_dir(hang ? "restart-hangs" : "restart-dies");
    auto dep = testing::make_door_deployment(dir + "/agents");
    dep.scenario.failures = {{"m1", 2.0, scenario::FailureKind::kCrash, 4.0}};
    auto opt = lockstep(dir + "/run", 20);
    opt.boot_timeout = 1.5;
    opt.stop_grace = 0.5;
    opt.on_tick = [&](std::uint32_t tick, const run::RunView&) {
      if (tick == 2)
        replace_binary(dep.binaries[2].path, hang ? "exec sleep 30" : "echo cannot boot; exit 3");
    };
    const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(r.errors.empty());
    if (hang)
      CHECK(r.errors[0] ==
            "restart timeout: m1 did not report TickDone(0) within 1.5 s of its restart before "
            "tick 8");
    else
      CHECK(r.errors[0].find("agent m1 died unexpectedly while restarting before tick 8 (exit "
                             "code 3: cannot boot)") == 0);
    CHECK(r.ticks == 8);
    CHECK(r.agents[2].restarts == 1);
    for (const auto& a : r.agents) CHECK(process_gone(a.pid));
  }
}
