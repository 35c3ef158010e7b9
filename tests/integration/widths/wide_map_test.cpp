// A workspace of more than 65536 regions, run through `couplet run` as real processes: the global
// region ids of a robot in row 16 of a 17x4096 grid (ids 65536 and up) must reach the trace, the
// host's crash line and the restarted agent's `--at` whole, not cut to 16 bits (row 16 column 4
// was once named r0c4).
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

using namespace couplet;
using nlohmann::json;

namespace {

constexpr int kRows = 17;
constexpr int kCols = 4096;

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-widths-test-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// One group in row 16, columns 0..7 (cells are 1 m: row r spans y in [r, r+1]), patrolling the
// row's two ends; a1 starts at column 4, a2 at column 6 (a2 keeps the lockstep ticking while a1
// is down).
std::string write_scenario(const std::string& dir) {
  std::ofstream map(dir + "/wide.map");
  map << "type octile\nheight " << kRows << "\nwidth " << kCols << "\nmap\n";
  for (int r = 0; r < kRows; ++r) map << std::string(kCols, '.') << "\n";
  const json scenario = {
      {"name", "wide"},
      {"workspace",
       {{"map", "wide.map"},
        {"connectivity", 4},
        {"cell_size", 1.0},
        {"labels",
         {{{"cell", {16, 0}}, {"labels", {"a"}}}, {{"cell", {16, 7}}, {"labels", {"b"}}}}}}},
      {"groups",
       {{{"name", "row16"},
         {"workspace", {{{"rect", {0, 16, 8, 17}}}}},
         {"task", "[]<> a && []<> b"},
         {"agents", {{{"id", "a1"}, {"start", "r16c4"}}, {{"id", "a2"}, {"start", "r16c6"}}}}}}}};
  const std::string path = dir + "/wide.json";
  std::ofstream(path) << scenario.dump(1);
  return path;
}

std::vector<json> read_trace(const std::string& path) {
  std::ifstream in(path);
  std::vector<json> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

}  // namespace

TEST_CASE("a robot in row 16 of a 17x4096 map is named in row 16 by the trace and the crash line") {
  const std::string dir = fresh_dir("crash");
  const std::string scenario = write_scenario(dir);
  const std::string rundir = dir + "/run";
  // 500 ms ticks: the crash at 1.5 s is tick 3 (a1 has moved off its start), the restart tick 6.
  const testing::ProcessResult r =
      testing::couplet("run " + scenario + " -o " + rundir +
                       " --ticks 60 --no-report --fail a1@1.5:crash --repair a1@3");
  CAPTURE(r.out);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const std::vector<json> trace = read_trace(rundir + "/trace.jsonl");
  REQUIRE(!trace.empty());

  std::string last_place;  // where a1 stood by its own trace, before the crash
  std::string crashed_at;
  std::string restarted_at;
  std::size_t regions_named = 0;
  for (const json& e : trace) {
    for (const char* key : {"region", "to"}) {
      if (!e.contains(key) || !e[key].is_string()) continue;
      const std::string region = e[key];
      CAPTURE(e.dump());
      CHECK(region.rfind("r16c", 0) == 0);  // the only row the group holds
      ++regions_named;
    }
    if (e["agent"] != "a1") continue;
    const std::string ev = e["event"];
    if (ev == "crash") {
      crashed_at = e["region"];
    } else if (crashed_at.empty() && (ev == "boot" || ev == "arrive")) {
      last_place = e["region"];
    } else if (!crashed_at.empty() && ev == "boot" && restarted_at.empty()) {
      CHECK(e["restart"] == true);
      restarted_at = e["region"];
    }
  }
  CHECK(regions_named > 10);
  CHECK(last_place.rfind("r16c", 0) == 0);
  CHECK(crashed_at == last_place);
  CHECK(restarted_at == crashed_at);  // `--at` took the whole id back to the same cell
}

TEST_CASE("the wide map's agent walks between the row's two ends without a fault") {
  const std::string dir = fresh_dir("walk");
  const std::string scenario = write_scenario(dir);
  const std::string rundir = dir + "/run";
  const testing::ProcessResult r =
      testing::couplet("run " + scenario + " -o " + rundir + " --ticks 200 --no-report");
  CAPTURE(r.out);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  bool at_a = false;
  bool at_b = false;
  for (const json& e : read_trace(rundir + "/trace.jsonl")) {
    CHECK(e["event"] != "fault");
    if (e["event"] == "arrive") {
      at_a = at_a || e["region"] == "r16c0";
      at_b = at_b || e["region"] == "r16c7";
    }
  }
  CHECK(at_a);
  CHECK(at_b);
}
