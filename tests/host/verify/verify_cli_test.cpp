#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "host/run/rundir.h"
#include "host/scenario/loader.h"
#include "tests/host/report/complete.h"
#include "tests/host/verify/trace_builder.h"
#include "tests/support/process.h"
#include "tests/support/sim.h"

using namespace couplet;

namespace {

// A run's journal in `dir`: the `run` line with the digest of dir/scenario.json, the lines, the
// `end` line.
void write_trace(const std::filesystem::path& dir, const std::vector<nlohmann::json>& lines,
                 bool ended = true) {
  std::ofstream out(dir / "trace.jsonl", std::ios::trunc);
  const nlohmann::json run = {
      {"tick", 0},           {"t", 0.0},
      {"agent", ""},         {"event", "run"},
      {"scenario", "door"},  {"digest", run::file_digest((dir / "scenario.json").string())},
      {"clock", "lockstep"}, {"ticks", 800},
      {"agents", 3}};
  out << run.dump() << "\n";
  for (const auto& e : lines) out << e.dump() << "\n";
  if (!ended) return;
  // It ends where the last event is.
  const auto tick = lines.empty() ? 0 : lines.back()["tick"].get<long long>();
  const double t = lines.empty() ? 0.0 : lines.back()["t"].get<double>();
  const nlohmann::json end = {
      {"tick", tick},  {"t", t},         {"agent", ""}, {"event", "end"},
      {"ticks", tick}, {"booted", true}, {"ok", true},  {"lost", nlohmann::json::object()}};
  out << end.dump() << "\n";
}

// A run directory of the small door scenario, recorded by the in-process simulator.
std::string make_rundir(const std::string& name, bool teleport) {
  const std::string config = std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json";
  const auto s = scenario::load_scenario(config);
  const auto m = build::build_models(s);
  testing::Sim sim(s, m);
  sim.run(400);
  const auto dir = std::filesystem::temp_directory_path() / ("couplet-verify-" + name);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(config, dir / "scenario.json",
                             std::filesystem::copy_options::overwrite_existing);
  std::vector<nlohmann::json> lines;
  bool moved = false;
  for (auto e : sim.events()) {
    // Move the requester's first arrival after t = 20 s to another region: a step along no edge.
    if (teleport && !moved && e["event"] == "arrive" && e["agent"] == "c1" &&
        e["t"].get<double>() > 20.0) {
      e["region"] = e["region"] == "b12" ? "a10" : "b12";
      moved = true;
    }
    lines.push_back(e);
  }
  write_trace(dir, lines);
  return dir.string();
}

}  // namespace

TEST_CASE("verify accepts a recorded run and writes verify.json") {
  const auto dir = make_rundir("ok", false);
  const auto r = testing::couplet("verify " + dir);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("verification: OK") != std::string::npos);
  CHECK(std::filesystem::exists(std::filesystem::path(dir) / "verify.json"));
  const auto j = testing::couplet("verify " + dir + " --json");
  CHECK(nlohmann::json::parse(j.out)["ok"] == true);
}

TEST_CASE("verify reports a move along no workspace edge and exits 1") {
  const auto dir = make_rundir("bad", true);
  const auto r = testing::couplet("verify " + dir);
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("VIOLATED") != std::string::npos);
  CHECK(r.out.find("c1") != std::string::npos);
}

TEST_CASE("verify refuses what is not a run directory") {
  auto r = testing::couplet("verify /nonexistent-run-dir");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("not a run directory") != std::string::npos);
  r = testing::couplet("verify");
  CHECK(r.exit_code == 2);
}

TEST_CASE("verify shows an inheritance and its return with 0 protocol violations") {
  testing::TraceBuilder b(testing::door_team_json());
  testing::correct_inheritance(b);
  const auto dir = std::filesystem::temp_directory_path() / "couplet-verify-inherit";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scenario.json", std::ios::trunc) << testing::door_team_json().dump(2);
  // couplet verify reads only complete events of the format.
  write_trace(dir, testing::complete_json(b.scenario(), b.events()));
  auto r = testing::couplet("verify " + dir.string());
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("verification: OK (0 violations: 0 protocol") != std::string::npos);
  CHECK(r.out.find("inherited: by h1") != std::string::npos);
  CHECK(r.out.find("returned:  h1 handed the task back") != std::string::npos);
  const auto j = nlohmann::json::parse(testing::couplet("verify " + dir.string() + " --json").out);
  CHECK(j["failures"][0]["agent"] == "c1");
  CHECK(j["tasks"]["c1"]["by"]["h1"] == 1);
  CHECK(j["bound"] == 120.0);
  // c1's task was held by nobody from its break (20 s) to h1's inherit (21 s).
  r = testing::couplet("verify " + dir.string() + " --bound 0.5");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("task_unheld") != std::string::npos);
  r = testing::couplet("verify " + dir.string() + " --bound 0");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--bound") != std::string::npos);
}

TEST_CASE("verify reads a trace whose run was killed as partial, its torn last line left out") {
  const auto dir = std::filesystem::path(make_rundir("partial", false));
  const std::string whole = testing::read_file((dir / "trace.jsonl").string());
  // Killed: no end line, and the last event's write cut short.
  const auto last = whole.rfind('\n', whole.size() - 2);
  const auto before = whole.rfind('\n', last - 1);
  std::ofstream(dir / "trace.jsonl", std::ios::trunc) << whole.substr(0, before + 20);
  const auto r = testing::couplet("verify " + dir.string());
  INFO(r.out << r.err);
  CHECK(r.exit_code == 4);
  CHECK(r.out.find("verification: PARTIAL (") == 0);
  CHECK(r.out.find("note: the trace's last line was cut short; left out") != std::string::npos);
  const auto j = nlohmann::json::parse(testing::read_file((dir / "verify.json").string()));
  CHECK(j["verdict"] == "partial");
  CHECK(j["ok"] == false);
}
