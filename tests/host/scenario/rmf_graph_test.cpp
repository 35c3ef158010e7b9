// Open-RMF nav graphs: vertices as regions with labels from names and properties, lanes as
// edges (one-way or bidirectional), the level choice, and the errors of malformed graphs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "host/scenario/loader.h"
#include "host/scenario/rmf_graph.h"
#include "host/util/error.h"
#include "tests/host/scenario/load_text.h"

using namespace couplet::scenario;
using couplet::scenario::testing::data_dir;
using couplet::scenario::testing::error_of;
using couplet::scenario::testing::load_text;

namespace {

std::string graph_scenario(const std::string& map, const std::string& extra,
                           const std::string& start = "hall") {
  return R"({"name": "t", "workspace": {"map": "maps/)" + map + R"(")" + extra +
         R"(}, "groups": [{"name": "g", "workspace": [{"all": true}], "task": "[]<> a",
             "agents": [{"id": "x", "start": ")" +
         start + R"("}]}]})";
}

std::string graph_error(const std::string& yaml) {
  try {
    (void)parse_rmf_nav_graph(yaml, "g.yaml", std::nullopt);
  } catch (const couplet::UserError& e) {
    return e.what();
  }
  return "";
}

const Region& region(const Workspace& ws, const std::string& id) {
  const auto r = ws.find(id);
  REQUIRE_MESSAGE(r.has_value(), id);
  return ws.regions[*r];
}

bool has(const Region& r, const std::string& label) {
  return std::find(r.labels.begin(), r.labels.end(), label) != r.labels.end();
}

const Edge* edge(const Workspace& ws, const std::string& a, const std::string& b) {
  for (const auto& e : ws.edges)
    if (ws.regions[e.from].id == a && ws.regions[e.to].id == b) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("a nav graph level becomes regions named by their vertices, lanes become edges") {
  const Scenario s = load_text(graph_scenario("rmf_small.yaml", R"(, "level": "L1")"));
  const Workspace& ws = s.workspace;
  CHECK(ws.connectivity == 0);
  CHECK(ws.map_path == data_dir() + "/maps/rmf_small.yaml");
  REQUIRE(ws.regions.size() == 5);
  CHECK(ws.regions[3].id == "v3");  // unnamed: its index
  CHECK(region(ws, "pantry").pos == Eigen::Vector2d(4.0, 3.0));
  REQUIRE(ws.edges.size() == 6);
  // Two one-way lanes in opposite directions stay two directed edges.
  REQUIRE(edge(ws, "charger_a", "hall") != nullptr);
  CHECK(edge(ws, "charger_a", "hall")->directed);
  CHECK(edge(ws, "hall", "charger_a")->directed);
  // is_bidirectional makes one undirected edge.
  REQUIRE(edge(ws, "hall", "pantry") != nullptr);
  CHECK(!edge(ws, "hall", "pantry")->directed);
  CHECK(edge(ws, "pantry", "hall") == nullptr);
  // A one-way lane: 3 → 4 only, weighing its Euclidean length.
  REQUIRE(edge(ws, "v3", "lift_lobby") != nullptr);
  CHECK(edge(ws, "v3", "lift_lobby")->directed);
  CHECK(edge(ws, "lift_lobby", "v3") == nullptr);
  CHECK(edge(ws, "v3", "lift_lobby")->weight == 3.0);
  CHECK(std::abs(edge(ws, "lift_lobby", "hall")->weight - 5.0) < 1e-12);
}

TEST_CASE("names, flags, doors, lifts and dispensers become labels a task can name") {
  const Scenario s = load_text(graph_scenario("rmf_small.yaml", R"(, "level": "L1")"));
  const Workspace& ws = s.workspace;
  const Region& charger = region(ws, "charger_a");
  CHECK(charger.labels == std::vector<std::string>{"charger_a", "charger", "parking_spot"});
  CHECK(has(region(ws, "hall"), "door"));
  CHECK(has(region(ws, "hall"), "door_pantry_door"));
  CHECK(has(region(ws, "pantry"), "door_pantry_door"));
  CHECK(has(region(ws, "pantry"), "pickup"));
  CHECK(has(region(ws, "pantry"), "pickup_coke_dispenser"));
  const Region& lift = region(ws, "lift_lobby");
  CHECK(has(lift, "lift"));
  CHECK(has(lift, "lift_lift1"));
  CHECK(!has(lift, "holding_point"));  // false flags give no label
  CHECK(region(ws, "v3").labels.empty());
}

TEST_CASE("labels given in the scenario join those of the graph") {
  const Scenario s = load_text(graph_scenario(
      "rmf_small.yaml",
      R"(, "level": "L1", "labels": [{"region": "v3", "labels": ["corridor", "quiet"]}])"));
  CHECK(region(s.workspace, "v3").labels == std::vector<std::string>{"corridor", "quiet"});
  CHECK(
      error_of(graph_scenario(
          "rmf_small.yaml", R"(, "level": "L1", "labels": [{"region": "zz", "labels": ["a"]}])")) ==
      "t.json: /workspace/labels/0/region: unknown region 'zz' (not in the workspace)");
}

TEST_CASE("the level: chosen by name, the only one by default, else an error") {
  const Scenario l2 = load_text(graph_scenario("rmf_small.yaml", R"(, "level": "L2")", "office"));
  CHECK(l2.workspace.regions.size() == 2);
  CHECK(has(region(l2.workspace, "lift_l2"), "lift_lift1"));
  const std::string m = data_dir() + "/maps/";
  CHECK(error_of(graph_scenario("rmf_small.yaml", "")) ==
        "t.json: /workspace: the nav graph '" + m +
            "rmf_small.yaml' has levels L1, L2: choose one with 'level'");
  CHECK(error_of(graph_scenario("rmf_small.yaml", R"(, "level": "L3")")) ==
        "t.json: /workspace/level: no level 'L3' in '" + m + "rmf_small.yaml' (levels: L1, L2)");
  CHECK(error_of(graph_scenario("rmf_small.yaml", R"(, "level": "L1", "cell_size": 1)")) ==
        "t.json: /workspace/cell_size: 'cell_size' applies to a grid map only");
  const NavGraphLevel only = parse_rmf_nav_graph(
      "levels: {G: {vertices: [[0, 0, {name: a}], [1, 0, {}]], lanes: [[0, 1, {}]]}}", "g.yaml",
      std::nullopt);
  CHECK(only.found);
  CHECK(only.level == "G");
}

TEST_CASE("malformed nav graphs fail with their exact messages") {
  const std::string m = data_dir() + "/maps/";
  CHECK(error_of(graph_scenario("rmf_unknown_vertex.yaml", "", "a")) ==
        m + "rmf_unknown_vertex.yaml:6:11: expected a vertex index between 0 and 1, got '9'");
  CHECK(error_of(graph_scenario("rmf_duplicate_name.yaml", "", "a")) ==
        m + "rmf_duplicate_name.yaml:7:7: duplicate vertex name 'a' (first at vertex 0)");
  CHECK(error_of(graph_scenario("rmf_no_levels.yaml", "", "a")) ==
        "t.json: /workspace/map: expected '" + m +
            "rmf_no_levels.yaml' to be a ROS map_server map (with 'image') or an Open-RMF nav "
            "graph (with 'levels')");
  CHECK(graph_error("levels: {L1: {vertices: [[0, 0, {name: a}], [0, 0, {name: b}]], "
                    "lanes: [[0, 1]]}}") ==
        "g.yaml:1:73: lane 0 joins vertices 'a' and 'b' at the same position (its length would "
        "be 0)");
  CHECK(graph_error("levels: {L1: {vertices: [[0, 0], [1, 0]], lanes: [[0, 1], [0, 1]]}}") ==
        "g.yaml:1:59: lane 1 repeats a lane between 'v0' and 'v1'");
  CHECK(graph_error("levels: {L1: {vertices: [[0, 0], [1, 0]], lanes: [[0, 0]]}}") ==
        "g.yaml:1:51: lane 0 leads from vertex 'v0' to itself");
  CHECK(graph_error("levels: {L1: {vertices: [[0, 0, {name: 'a b'}]]}}") ==
        "g.yaml:1:40: expected a vertex name matching [A-Za-z0-9_.-]+ (it becomes a region id), "
        "got 'a b'");
  CHECK(graph_error("levels: {L1: {vertices: [[0, 0], [1, 0]], lanes: [[0, 1, "
                    "{is_bidirectional: maybe}]]}}") ==
        "g.yaml:1:77: expected true or false (or 1 or 0) for 'is_bidirectional', got 'maybe'");
  CHECK(graph_error("levels: {L1: {vertex: []}}") ==
        "g.yaml:1:15: unknown key 'vertex' in level 'L1' (expected one of: vertices, lanes)");
  CHECK(graph_error("level: {}") ==
        "g.yaml:1:1: unknown key 'level' in an Open-RMF nav graph (expected one of: levels, "
        "building_name, lifts, doors, crs_name, offset)");
}

TEST_CASE("names become propositions predictably") {
  CHECK(proposition_of("Lift 1") == "lift_1");
  CHECK(proposition_of("pantry") == "pantry");
  CHECK(proposition_of("2nd_floor") == "_2nd_floor");
  CHECK(proposition_of("true") == "_true");
}
