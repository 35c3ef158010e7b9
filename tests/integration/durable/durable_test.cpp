// Durable runs as real processes: `couplet run` killed with SIGKILL leaves a trace that verify
// reads as partial, a rerun into the same directory sets the earlier files aside, a trace is
// refused against a changed scenario.json, a run whose agents die at boot is not verified, a run
// whose host refuses trace events shows the loss everywhere, and a run directory whose name is
// not UTF-8 still gets its summary.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/run/run.h"
#include "host/run/rundir.h"
#include "host/trace/parse.h"
#include "host/verify/verifier.h"
#include "tests/support/door.h"
#include "tests/support/process.h"

extern char** environ;

using namespace couplet;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string fresh_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("couplet-durable-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  return dir.string();
}

std::string depot() {
  return std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json";
}

std::size_t line_count(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

std::vector<json> lines_of(const std::string& path) {
  std::vector<json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

// Agent processes whose command line names `dir` (they run from dir/agents).
std::vector<int> agents_under(const std::string& dir) {
  std::vector<int> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmd = testing::read_file(e.path().string() + "/cmdline");
    if (cmd.find(dir + "/agents/") != std::string::npos) pids.push_back(std::stoi(name));
  }
  return pids;
}

}  // namespace

TEST_CASE("couplet run killed by SIGKILL leaves a partial trace; a rerun sets it aside") {
  const std::string dir = fresh_dir("killed");
  const std::string cli = COUPLET_CLI;
  const std::string scenario = depot();
  std::vector<std::string> args = {cli, "run", scenario, "-o", dir, "--ticks", "1000000", "-q"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  REQUIRE(posix_spawn(&pid, cli.c_str(), &fa, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&fa);
  // Mid-run: a few hundred lines on disk (the boot alone writes 30).
  const std::string trace = dir + "/trace.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(trace) || line_count(trace) < 400))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));
  REQUIRE(line_count(trace) >= 400);
  CHECK_FALSE(fs::exists(dir + "/summary.json"));

  // The agents see their host's link close and stop on their own.
  std::vector<int> left = agents_under(dir);
  for (int i = 0; i < 200 && !left.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    left = agents_under(dir);
  }
  CHECK(left.empty());
  for (int p : left) ::kill(p, SIGKILL);

  const auto lines = lines_of(trace);
  CHECK(lines.front()["event"] == "run");
  CHECK(lines.back()["event"] != "end");
  auto v = testing::couplet("verify " + dir);
  INFO(v.out << v.err);
  CHECK(v.exit_code == 4);
  CHECK(v.out.find("verification: PARTIAL (the trace ends at") == 0);
  CHECK(json::parse(testing::read_file(dir + "/verify.json"))["verdict"] == "partial");
  const std::string killed_trace = testing::read_file(trace);

  // A rerun into the same directory: the killed run's files move to previous-1, whole.
  const auto r = testing::couplet("run " + scenario + " -o " + dir + " --ticks 40 -q");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("were moved to " + dir + "/previous-1") != std::string::npos);
  CHECK(testing::read_file(dir + "/previous-1/trace.jsonl").substr(0, killed_trace.size()) ==
        killed_trace);
  CHECK(fs::exists(dir + "/previous-1/scenario.json"));
  CHECK(fs::exists(dir + "/previous-1/agents"));
  const auto now = lines_of(trace);
  CHECK(now.front()["digest"] == run::file_digest(dir + "/scenario.json"));
  CHECK(now.back()["event"] == "end");
  CHECK(now.back()["ticks"] == 40);
  v = testing::couplet("verify " + dir);
  CHECK(v.exit_code == 0);
  CHECK(v.out.find("verification: OK") == 0);
}

TEST_CASE("verify refuses a trace against a scenario.json it was not recorded from") {
  const std::string dir = fresh_dir("changed");
  const auto r = testing::couplet("run " + depot() + " -o " + dir + " --ticks 20 -q");
  REQUIRE(r.exit_code == 0);
  REQUIRE(testing::couplet("verify " + dir).exit_code == 0);
  std::ofstream(dir + "/scenario.json", std::ios::app) << "\n";
  const auto v = testing::couplet("verify " + dir);
  CHECK(v.exit_code == 2);
  CHECK(v.err.find("is not the scenario") != std::string::npos);
  CHECK(v.err.find("trace.jsonl was recorded from") != std::string::npos);
  // A trace that names no scenario is refused too.
  const std::string text = testing::read_file(dir + "/trace.jsonl");
  std::ofstream(dir + "/trace.jsonl", std::ios::trunc) << text.substr(text.find('\n') + 1);
  const auto w = testing::couplet("verify " + dir);
  CHECK(w.exit_code == 2);
  CHECK(w.err.find("no `run` line") != std::string::npos);
}

TEST_CASE("a run whose agents all die at boot is not verified, never OK") {
  const std::string dir = fresh_dir("boot");
  const auto dep = testing::make_door_deployment(dir + "/agents");
  run::RunOptions opt;
  opt.ticks = 40;
  opt.rundir = dir + "/run";
  opt.quiet = true;
  opt.boot_timeout = 5.0;
  opt.on_spawned = [](const run::RunView& view) {
    for (int pid : view.pids) ::kill(pid, SIGKILL);
  };
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  CHECK_FALSE(r.ok);
  CHECK_FALSE(r.booted);
  CHECK(r.ticks == 0);
  const verify::Report report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  CHECK_FALSE(report.ok);
  CHECK(report.verdict == "not_verified");
  CHECK(report.why == "not every agent booted");
  CHECK(verify::to_text(report).find("verification: NOT VERIFIED (not every agent booted") == 0);
  // The file says the same: a `run` line, an `end` line with booted false, nothing between.
  const auto j = trace::read_journal(r.trace_path);
  REQUIRE(j.events.size() == 2);
  CHECK(std::get<trace::End>(j.events.back().body).booted == false);
  const json summary = json::parse(testing::read_file(r.summary_path));
  CHECK(summary["ok"] == false);
  CHECK(summary["booted"] == false);
}

TEST_CASE("trace events over the host's bound are losses: loss lines, counters, degraded") {
  const std::string dir = fresh_dir("loss");
  const auto r =
      testing::couplet("run " + depot() + " -o " + dir + " --ticks 40 --trace-bound 1 -q");
  INFO(r.out << r.err);
  CHECK(r.out.find("degraded: ") != std::string::npos);
  std::uint64_t in_lines = 0;
  std::size_t loss_lines = 0;
  const auto lines = lines_of(dir + "/trace.jsonl");
  for (const auto& l : lines)
    if (l["event"] == "loss") {
      ++loss_lines;
      CHECK(l["what"] == "host_bound");
      in_lines += l["count"].get<std::uint64_t>();
    }
  CHECK(loss_lines > 0);
  CHECK(in_lines > 0);
  REQUIRE(lines.back()["event"] == "end");
  CHECK(lines.back()["lost"]["host_bound"] == in_lines);
  const json summary = json::parse(testing::read_file(dir + "/summary.json"));
  CHECK(summary["degraded"] == true);
  CHECK(summary["lost"]["host_bound"] == in_lines);
  std::uint64_t by_agent = 0;
  for (const auto& a : summary["agents"]) by_agent += a["lost"].value("host_bound", 0ull);
  CHECK(by_agent == in_lines);
  const auto v = testing::couplet("verify " + dir + " --json");
  const json report = json::parse(v.out);
  CHECK(report["degraded"] == true);
  CHECK_FALSE(report["losses"].empty());
  CHECK(testing::couplet("verify " + dir).out.find("losses (the run is degraded): ") !=
        std::string::npos);
  // Without the bound lowered, the same run loses nothing.
  const std::string whole = fresh_dir("whole");
  REQUIRE(testing::couplet("run " + depot() + " -o " + whole + " --ticks 40 -q").exit_code == 0);
  const json ok = json::parse(testing::read_file(whole + "/summary.json"));
  CHECK(ok["degraded"] == false);
  CHECK(ok["lost"].empty());
}

TEST_CASE("a run directory whose name is not UTF-8 gets a whole summary.json") {
  const std::string dir = fresh_dir("latin1-\xe9t\xe9");
  const auto r = testing::couplet("run " + depot() + " -o '" + dir + "' --ticks 20 -q");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  const std::string text = testing::read_file(dir + "/summary.json");
  REQUIRE_FALSE(text.empty());
  const json summary = json::parse(text);
  CHECK(summary["ok"] == true);
  CHECK(summary["agents"][0]["log"].get<std::string>().find("latin1-\xef\xbf\xbdt") !=
        std::string::npos);
  const auto j = testing::couplet("run " + depot() + " -o '" + dir + "' --ticks 20 -q --json");
  CHECK(j.exit_code == 0);
  CHECK(json::parse(j.out)["run"]["ok"] == true);
}
