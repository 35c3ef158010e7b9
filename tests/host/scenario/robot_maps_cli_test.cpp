// `couplet check` and `couplet plan` on scenarios whose workspace is a ROS map or an Open-RMF nav
// graph, and a malformed map as a user meets it: exit 2 and one line naming the file.
#include <doctest/doctest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace {

std::string data(const std::string& name) {
  return std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario/" + name;
}

}  // namespace

TEST_CASE("check and plan accept a scenario on a ROS map, PGM and PNG alike") {
  for (const char* file : {"ros_grid.json", "ros_grid_png.json"}) {
    const auto r = couplet::testing::couplet("check '" + data(file) + "' --json");
    INFO(file << " stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["workspace"]["kind"] == "grid");
    CHECK(j["workspace"]["width"] == 4);
    CHECK(j["workspace"]["height"] == 3);
    CHECK(j["workspace"]["origin"] == nlohmann::json::array({-2.0, -1.0}));
    CHECK(j["regions"] == 9);
    const auto p = couplet::testing::couplet("plan '" + data(file) + "' --json");
    INFO("plan stderr: " << p.err);
    REQUIRE(p.exit_code == 0);
    CHECK(p.out.find("\"m1\"") != std::string::npos);
  }
}

TEST_CASE("check and plan accept a scenario on an Open-RMF nav graph level") {
  const auto r = couplet::testing::couplet("check '" + data("rmf_graph.json") + "'");
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("workspace: 5 regions, 6 edges (nav graph ") != std::string::npos);
  CHECK(r.out.find("propositions: local pantry, charger, lift_lift1, corridor") !=
        std::string::npos);
  const auto p = couplet::testing::couplet("plan '" + data("rmf_graph.json") + "'");
  INFO("plan stderr: " << p.err);
  REQUIRE(p.exit_code == 0);
  CHECK(p.out.find("t1") != std::string::npos);
  // The one-way lane v3 → lift_lobby is the only way into the lift lobby.
  CHECK(p.out.find("v3 → lift_lobby") != std::string::npos);
}

TEST_CASE("a malformed map ends check with exit 2 and one line naming the map file") {
  const std::string maps = data("maps/");
  const std::pair<const char*, std::string> cases[] = {
      {"rmf_bad_lane.json",
       maps + "rmf_unknown_vertex.yaml:6:11: expected a vertex index between 0 and 1, got '9'\n"},
      {"ros_bad_threshold.json",
       maps + "ros_bad_threshold.yaml:6:14: expected 'free_thresh' below 'occupied_thresh' "
              "('0.65'), got '0.8'\n"}};
  for (const auto& [file, message] : cases) {
    const auto r = couplet::testing::couplet("check '" + data(file) + "'");
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == "couplet check: " + message);
  }
}
