// MovingAI .map parsing and the grid's regions and edges (4- and 8-connectivity).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "host/scenario/grid_map.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"

using namespace couplet::scenario;

namespace {

std::string map_text(int height, int width, const std::string& rows) {
  return "type octile\nheight " + std::to_string(height) + "\nwidth " + std::to_string(width) +
         "\nmap\n" + rows;
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_grid_map(text, "m.map");
  } catch (const couplet::UserError& e) {
    return e.what();
  }
  return "";
}

Workspace workspace_of(const std::string& text, int connectivity, double cell_size = 1.0) {
  Workspace ws;
  grid_to_workspace(parse_grid_map(text, "m.map"), connectivity, cell_size, ws);
  return ws;
}

bool has_edge(const Workspace& ws, const std::string& a, const std::string& b) {
  const auto u = ws.find(a);
  const auto v = ws.find(b);
  if (!u || !v) return false;
  for (const auto& e : ws.edges)
    if ((e.from == *u && e.to == *v) || (e.from == *v && e.to == *u)) return true;
  return false;
}

}  // namespace

TEST_CASE("a map parses into rows and blocked cells; every free and blocked character counts") {
  const GridMap m = parse_grid_map(map_text(2, 4, ".GS@\nOTW.\n"), "m.map");
  CHECK(m.height == 2);
  CHECK(m.width == 4);
  CHECK(m.free_cells == 4);
  CHECK(m.blocked[0] == std::vector<bool>{false, false, false, true});
  CHECK(m.blocked[1] == std::vector<bool>{true, true, true, false});
  CHECK(m.rows[1] == "OTW.");
}

TEST_CASE("width before height, CRLF line ends and trailing blank lines are accepted") {
  const GridMap m = parse_grid_map("type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n..\r\n\r\n", "m");
  CHECK(m.width == 2);
  CHECK(m.height == 1);
  CHECK(m.free_cells == 2);
}

TEST_CASE("header errors name line, column and what was expected") {
  CHECK(error_of("") == "m.map:1:1: expected 'type octile', found an empty file");
  CHECK(error_of("type grid\n").find("m.map:1:6: expected map type 'octile', found 'grid'") == 0);
  CHECK(error_of("kind octile\n").find("m.map:1:1: expected 'type octile'") == 0);
  CHECK(error_of("type octile\nheight x\n").find("m.map:2:8: expected a positive integer height") ==
        0);
  CHECK(error_of("type octile\nheight 0\n").find("m.map:2:8: expected a positive height") == 0);
  CHECK(error_of("type octile\nheight -3\n").find("m.map:2:8: ") == 0);
  CHECK(error_of("type octile\nheight 2\n")
            .find("m.map:3:1: expected 'height', 'width' or 'map', "
                  "found the end of file") == 0);
  CHECK(error_of("type octile\nheight 2\nmap\n").find("m.map:3:1: expected a 'width' line") == 0);
  CHECK(error_of("type octile\nheight 2\nheight 3\n").find("m.map:3:1: 'height' given twice") == 0);
  CHECK(error_of("type octile\nwidth 99999999999999999999\n").find("m.map:2:7: width") == 0);
  CHECK(error_of(map_text(5000, 1, "")).find("m.map:2:8: height 5000 is too large") == 0);
}

TEST_CASE("row errors name the row's line and the column") {
  CHECK(error_of(map_text(2, 3, "...\n.#.\n")).find("m.map:6:2: unknown map character '#'") == 0);
  CHECK(error_of(map_text(1, 3, ". .\n")).find("m.map:5:2: unknown map character ' ' (space)") ==
        0);
  CHECK(error_of(map_text(1, 3, "..\x01\n")).find("m.map:5:3: unknown map character byte 0x01") ==
        0);
  CHECK(
      error_of(map_text(2, 3, "...\n..\n")).find("m.map:6:3: map row 1 has 2 cells, expected 3") ==
      0);
  CHECK(error_of(map_text(2, 3, "....\n...\n"))
            .find("m.map:5:4: map row 0 has 4 cells, expected 3") == 0);
  CHECK(error_of(map_text(3, 3, "...\n"))
            .find("m.map:6:1: expected 3 map rows (height 3), found 1") == 0);
  CHECK(error_of(map_text(1, 3, "...\n...\n")).find("m.map:6:1: expected 1 map rows") == 0);
}

TEST_CASE("4-connectivity joins orthogonal neighbours with cell_size weights") {
  const Workspace ws = workspace_of(map_text(2, 2, "..\n..\n"), 4, 2.0);
  CHECK(ws.regions.size() == 4);
  CHECK(ws.edges.size() == 4);
  for (const auto& e : ws.edges) CHECK(e.weight == 2.0);
  CHECK(!has_edge(ws, "r0c0", "r1c1"));
  CHECK(ws.regions[*ws.find("r1c0")].pos == Eigen::Vector2d(1.0, 3.0));
}

TEST_CASE("8-connectivity adds a diagonal weighing sqrt(2) cell sizes when both corners are free") {
  const Workspace ws = workspace_of(map_text(2, 2, "..\n..\n"), 8, 2.0);
  CHECK(ws.edges.size() == 6);
  REQUIRE(has_edge(ws, "r0c0", "r1c1"));
  REQUIRE(has_edge(ws, "r0c1", "r1c0"));
  for (const auto& e : ws.edges) {
    const auto& a = ws.cells[e.from];
    const auto& b = ws.cells[e.to];
    const bool diagonal = a.row != b.row && a.col != b.col;
    CHECK(e.weight == doctest::Approx(diagonal ? 2.0 * std::sqrt(2.0) : 2.0));
  }
}

TEST_CASE("8-connectivity never cuts a blocked corner") {
  // r0c0 and r1c1 are diagonal neighbours, but r0c1 is blocked; r1c0-r0c1 does not exist either.
  const Workspace ws = workspace_of(map_text(2, 2, ".@\n..\n"), 8);
  CHECK(ws.regions.size() == 3);
  CHECK(ws.edges.size() == 2);
  CHECK(!has_edge(ws, "r0c0", "r1c1"));
  CHECK(has_edge(ws, "r0c0", "r1c0"));
  CHECK(has_edge(ws, "r1c0", "r1c1"));
  // Both orthogonal cells blocked: no diagonal either.
  const Workspace ws2 = workspace_of(map_text(2, 2, ".@\n@.\n"), 8);
  CHECK(ws2.edges.empty());
}

TEST_CASE("the test map has the hand-counted numbers of edges") {
  const std::string rows = "..@..\n.@...\n.....\n@@.GS\n";
  CHECK(workspace_of(map_text(4, 5, rows), 4).edges.size() == 20);
  CHECK(workspace_of(map_text(4, 5, rows), 8).edges.size() == 30);  // 5 free 2×2 blocks
  CHECK(workspace_of(map_text(4, 5, rows), 4).regions.size() == 16);
}

TEST_CASE("a grid scenario defaults to 4-connectivity and 1 m cells") {
  const std::string text =
      R"({"name": "t", "workspace": {"map": "maps/small.map"}, "groups": [{"name": "g",
          "workspace": [{"all": true}], "task": "[]<> a", "agents": [{"id": "x", "start": "r0c0"}]}]})";
  const Scenario s = load_scenario_from_string(
      text, "t.json", std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario");
  CHECK(s.workspace.connectivity == 4);
  CHECK(s.workspace.edges.size() == 20);
  CHECK(s.workspace.cell_size == 1.0);
  CHECK(s.workspace.regions[*s.workspace.find("r3c4")].pos == Eigen::Vector2d(4.5, 3.5));
}

TEST_CASE("the shipped example map loads") {
  const GridMap m =
      read_grid_map(std::string(COUPLET_SOURCE_DIR) + "/configs/maps/depot-small.map");
  CHECK(m.free_cells > 0);
  CHECK(m.height > 0);
}
