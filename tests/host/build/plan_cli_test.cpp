#include <doctest/doctest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace {
couplet::testing::ProcessResult run_cli(const std::string& args) {
  return couplet::testing::couplet(args);
}
}  // namespace

TEST_CASE("plan: every depot agent has a plan and the collectors cross the door with req {o, o2}") {
  const auto r =
      run_cli(std::string("plan ") + COUPLET_SOURCE_DIR + "/configs/warehouse.json --json");
  REQUIRE(r.exit_code == 0);
  const auto plans = nlohmann::json::parse(r.out);
  REQUIRE(plans.size() == 14);
  for (const auto& p : plans) {
    INFO(p["agent"]);
    CHECK(p["found"] == true);
    CHECK(p["suffix"]["length"].get<int>() >= 1);
    if (p["group"] != "collectors") {
      CHECK(p["couple_edges"] == 0);
      continue;
    }
    bool door_with_switches = false;
    for (const auto& st : p["plan"])
      if (st["region"] == "d" && st.contains("req"))
        door_with_switches = st["req"] == nlohmann::json::array({"o", "o2"});
    CHECK(door_with_switches);
    CHECK(p["couple_edges"].get<int>() >= 1);
  }
}

TEST_CASE("build writes one image per group and reports the product sizes") {
  const auto dir = std::filesystem::temp_directory_path() / "couplet-build-test";
  const auto r = run_cli(std::string("build ") + COUPLET_SOURCE_DIR +
                         "/configs/warehouse.json -o " + dir.string() + " --json");
  REQUIRE(r.exit_code == 0);
  const auto groups = nlohmann::json::parse(r.out);
  REQUIRE(groups.size() == 3);
  for (const auto& g : groups) {
    INFO(g["group"]);
    CHECK(std::filesystem::file_size(g["image"].get<std::string>()) == g["image_bytes"]);
    CHECK(g["product"]["states"].get<int>() > 0);
    CHECK(g["fits"] == true);
  }
  CHECK(groups[0]["product"]["couple_edges"].get<int>() > 0);
  CHECK(groups[1]["product"]["couple_edges"] == 0);
}

TEST_CASE("plan: a task with no accepting lasso exits 1 and says why") {
  auto text =
      couplet::testing::read_file(std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json");
  const auto at = text.find("\"task\": \"");
  REQUIRE(at != std::string::npos);
  const auto end = text.find('"', at + 9);
  // Visit the pick-up forever while never being anywhere: unsatisfiable.
  text.replace(at + 9, end - (at + 9), "[]<> d && [] !d");
  const auto path = couplet::testing::temp_file(text);
  const auto r = run_cli("plan " + path);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("has no plan") != std::string::npos);
}

TEST_CASE("build refuses a model over the firmware capacity, naming the limit") {
  const auto r = run_cli(std::string("build ") + COUPLET_SOURCE_DIR + "/configs/grid-10k.json -o " +
                         (std::filesystem::temp_directory_path() / "couplet-build-10k").string());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("the firmware holds at most") != std::string::npos);
  CHECK(r.err.find("kMaxRegions") != std::string::npos);
}
