// `couplet run` end to end on the shipped depot: deploy, run as processes, verify; and its usage
// errors.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace ct = couplet::testing;

using nlohmann::json;

namespace {

std::string rundir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-cli-run-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("couplet run on the depot delivers, verifies and repeats itself byte for byte") {
  const std::string a = rundir("depot-a"), b = rundir("depot-b");
  const std::string args =
      std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json --ticks 1200 -q";
  const auto r = ct::couplet("run " + args + " -o " + a);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("run: ok, lockstep, 1200 ticks") == 0);
  CHECK(r.out.find("verification: OK (0 violations") != std::string::npos);
  for (const char* f : {"trace.jsonl", "summary.json", "verify.json", "scenario.json"})
    CHECK(std::filesystem::exists(std::filesystem::path(a) / f));
  const json summary = json::parse(ct::read_file(a + "/summary.json"));
  CHECK(summary["scenario"] == "depot");
  CHECK(summary["ticks"] == 1200);
  std::size_t collectors = 0;
  for (const auto& agent : summary["agents"]) {
    CHECK(agent["exit"] == "ok");
    CHECK(agent["allocations_after_boot"] == 0);
    if (agent["group"] == "collectors") {
      ++collectors;
      CHECK(agent["deliveries"].get<int>() >= 3);
    }
  }
  CHECK(collectors == 4);
  const json verify = json::parse(ct::read_file(a + "/verify.json"));
  CHECK(verify["ok"] == true);
  CHECK(verify["locked_at_end"].get<int>() <= 2);

  const auto again = ct::couplet("run " + args + " -o " + b);
  REQUIRE(again.exit_code == 0);
  CHECK(ct::read_file(a + "/trace.jsonl") == ct::read_file(b + "/trace.jsonl"));
}

TEST_CASE("couplet run --json prints the run and verification summaries") {
  const std::string d = rundir("json");
  const auto r = ct::couplet("run " + std::string(COUPLET_SOURCE_DIR) +
                             "/configs/door-small.json --ticks 50 --json -o " + d);
  REQUIRE(r.exit_code == 0);
  const json out = json::parse(r.out);
  CHECK(out["run"]["ok"] == true);
  CHECK(out["run"]["ticks"] == 50);
  CHECK(out["verify"]["ok"] == true);
}

TEST_CASE("couplet run refuses bad options with exit code 2") {
  const std::string cfg = std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json";
  const std::string d = rundir("usage");
  auto r = ct::couplet("run " + cfg + " -o " + d + " --clock sideways");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "couplet run: --clock must be lockstep or realtime, not 'sideways'\n");
  r = ct::couplet("run " + cfg + " -o " + d + " --ticks 5 --duration 3");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "couplet run: give --ticks or --duration, not both\n");
  r = ct::couplet("run " + cfg + " -o " + d + " --ticks 0");
  CHECK(r.exit_code == 2);
  r = ct::couplet("run " + cfg + " -o " + d + " --clock realtime --scale 0");
  CHECK(r.exit_code == 2);
  r = ct::couplet("run /nonexistent/scenario.json -o " + d);
  CHECK(r.exit_code == 2);
  r = ct::couplet("run --help");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("couplet run SCENARIO -o RUNDIR") != std::string::npos);
}
