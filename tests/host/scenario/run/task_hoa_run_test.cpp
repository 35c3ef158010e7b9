// The depot with the collectors' task given as HOA runs and verifies like the LTL depot: `couplet
// run` on the variant (its HOA file from `couplet translate --hoa`, or the hand-written
// generalized one) finishes with every agent's trace accepted, and `couplet verify` from the run
// directory finds the HOA file again.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

using namespace couplet;
namespace fs = std::filesystem;

namespace {

std::string source(const std::string& rel) {
  return std::string(COUPLET_SOURCE_DIR) + "/" + rel;
}

// DIR/scenario.json: configs/warehouse.json with "task_hoa": "collectors.hoa" for the collectors.
fs::path depot_variant(const std::string& name, const std::string& hoa) {
  const fs::path dir =
      fs::temp_directory_path() / ("couplet-hoa-run-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in" / "collectors.hoa", std::ios::binary) << hoa;
  nlohmann::json j = nlohmann::json::parse(testing::read_file(source("configs/warehouse.json")));
  j["groups"][0].erase("task");
  j["groups"][0]["task_hoa"] = "collectors.hoa";
  std::ofstream(dir / "in" / "scenario.json", std::ios::binary) << j.dump(2);
  return dir;
}

void runs_and_verifies(const fs::path& dir) {
  const std::string rundir = (dir / "run").string();
  const auto r = testing::couplet("run '" + (dir / "in" / "scenario.json").string() + "' -o '" +
                                  rundir + "' --ticks 600 --no-report --json --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto out = nlohmann::json::parse(r.out);
  CHECK(out["run"]["ok"] == true);
  CHECK(out["verify"]["ok"] == true);
  // The copy in the run directory names the HOA file by its absolute path.
  const auto copy = nlohmann::json::parse(testing::read_file(rundir + "/scenario.json"));
  CHECK(copy["groups"][0]["task_hoa"] == (dir / "in" / "collectors.hoa").string());
  fs::remove_all(dir / "in" / "scenario.json");
  const auto v = testing::couplet("verify '" + rundir + "'");
  INFO(v.err);
  CHECK(v.exit_code == 0);
}

}  // namespace

TEST_CASE("the depot runs and verifies with the collectors' task from translate --hoa") {
  const auto hoa =
      testing::couplet("translate --hoa '[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))'");
  REQUIRE(hoa.exit_code == 0);
  runs_and_verifies(depot_variant("translated", hoa.out));
}

TEST_CASE("the depot runs and verifies with the hand-written generalized Büchi task") {
  runs_and_verifies(
      depot_variant("tgba", testing::read_file(source("tests/data/hoa/collectors_tgba.hoa"))));
}
