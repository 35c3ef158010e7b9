// The scenario loader in-process: what a valid file turns into, and the errors of inputs that
// are awkward to keep as data files (deep nesting, huge numbers, duplicate keys).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "host/scenario/input_file.h"
#include "host/scenario/json_text.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"

using namespace couplet::scenario;

namespace {

std::string data_dir() {
  return std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario";
}

Scenario load_text(const std::string& text) {
  return load_scenario_from_string(text, "t.json", data_dir());
}

// The message of the UserError loading `text` throws ("" when it loads).
std::string error_of(const std::string& text) {
  try {
    (void)load_text(text);
  } catch (const couplet::UserError& e) {
    return e.what();
  }
  return "";
}

// A minimal valid scenario with `regions`, `edges` and `groups` spliced in.
std::string scenario(const std::string& regions, const std::string& edges,
                     const std::string& groups) {
  return R"({"name": "t", "workspace": {"regions": [)" + regions + R"(], "edges": [)" + edges +
         R"(]}, "groups": [)" + groups + "]}";
}

const std::string kRegions =
    R"({"id": "a", "pos": [0, 0]}, {"id": "b", "pos": [3, 4]}, {"id": "c", "pos": [3, 0]})";
const std::string kGroup =
    R"({"name": "g", "workspace": [{"all": true}], "task": "[]<> a", "agents": [{"id": "x", "start": "a"}]})";

const Edge* find_edge(const Scenario& s, const std::string& from, const std::string& to) {
  for (const auto& e : s.workspace.edges) {
    if (s.workspace.regions[e.from].id == from && s.workspace.regions[e.to].id == to) return &e;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("the small explicit scenario loads with every field resolved") {
  const Scenario s = load_scenario(data_dir() + "/small.json");
  CHECK(s.name == "small");
  CHECK(s.description == "Six regions, two groups that meet at region c.");
  CHECK(s.workspace.regions.size() == 6);
  CHECK(s.workspace.edges.size() == 7);
  CHECK(s.groups.size() == 2);
  CHECK(s.agent_count() == 3);
  CHECK(s.warnings.empty());
  CHECK(s.workspace.connectivity == 0);

  const auto e = s.workspace.find("e");
  REQUIRE(e);
  CHECK(s.workspace.regions[*e].labels == std::vector<std::string>{"d"});
  CHECK(s.workspace.regions[*e].tags == std::vector<std::string>{"dock"});
  CHECK(s.workspace.regions[*e].pos.x() == 6.0);

  const Group& helpers = s.groups[1];
  CHECK(helpers.name == "helpers");
  // {"tag": "dock"} → e, f; then d and c; stored sorted by index.
  CHECK(helpers.regions == std::vector<RegionId>{2, 3, 4, 5});
  CHECK(helpers.speed == 0.5);
  CHECK(helpers.importance == 1);
  CHECK(helpers.inherits == std::vector<std::string>{"collectors"});
  CHECK(helpers.agents.size() == 1);
  CHECK(helpers.agents[0].start == *s.workspace.find("d"));
  CHECK(s.groups[0].color == "#d62728");
  CHECK(helpers.color.empty());

  CHECK(s.run.horizon == 20);
  CHECK(s.run.ultimate_time == 40);
  CHECK(s.run.suffix_weight == 0.5);
  CHECK(s.run.help_weight == 2);
  CHECK(s.run.tick == 0.25);
  CHECK(s.run.self_loop_weight == doctest::Approx(0.1));
  REQUIRE(s.failures.size() == 2);
  CHECK(s.failures[0].agent == "h1");
  CHECK(s.failures[0].kind == FailureKind::kBreak);
  CHECK(s.failures[0].repair_at == 30.0);
  CHECK(s.failures[1].kind == FailureKind::kCrash);
  CHECK(!s.failures[1].repair_at);
}

TEST_CASE("edge weights default to the Euclidean distance and keep a given weight") {
  const Scenario s = load_scenario(data_dir() + "/small.json");
  REQUIRE(find_edge(s, "a", "b"));
  CHECK(find_edge(s, "a", "b")->weight == doctest::Approx(3.0));
  CHECK(find_edge(s, "b", "c")->weight == doctest::Approx(4.0));
  CHECK(find_edge(s, "a", "c")->weight == doctest::Approx(5.0));
  CHECK(find_edge(s, "c", "d")->weight == 2.5);
  const Edge* fd = find_edge(s, "f", "d");
  REQUIRE(fd);
  CHECK(fd->directed);
  CHECK(fd->weight == doctest::Approx(5.0));
  CHECK(!find_edge(s, "a", "b")->directed);
}

TEST_CASE("the small grid scenario loads cells, labels and rectangle selectors") {
  const Scenario s = load_scenario(data_dir() + "/grid.json");
  const Workspace& ws = s.workspace;
  CHECK(ws.regions.size() == 16);
  CHECK(ws.edges.size() == 30);
  CHECK(ws.connectivity == 8);
  CHECK(ws.grid_width == 5);
  CHECK(ws.grid_height == 4);
  CHECK(ws.cell_size == 0.5);
  CHECK(ws.map_path == data_dir() + "/maps/small.map");
  REQUIRE(ws.cells.size() == 16);
  CHECK(ws.blocked[0][2]);
  CHECK(!ws.blocked[0][1]);

  const auto r2c3 = ws.find("r2c3");
  REQUIRE(r2c3);
  CHECK(ws.cells[*r2c3].row == 2);
  CHECK(ws.cells[*r2c3].col == 3);
  CHECK(ws.regions[*r2c3].pos.x() == doctest::Approx(1.75));
  CHECK(ws.regions[*r2c3].pos.y() == doctest::Approx(1.25));
  CHECK(!ws.find("r0c2"));  // blocked

  CHECK(ws.regions[*ws.find("r0c0")].labels == std::vector<std::string>{"g"});
  CHECK(ws.regions[*ws.find("r2c4")].labels == std::vector<std::string>{"aisle"});
  CHECK(ws.regions[*ws.find("r3c4")].labels == std::vector<std::string>{"r", "aisle"});
  CHECK(ws.regions[*ws.find("r1c0")].labels.empty());

  CHECK(s.groups[0].regions.size() == 8);  // rect [0, 0, 1.5, 2] m: columns 0–2
  CHECK(s.groups[1].regions.size() == 16);
  CHECK(s.groups[1].speed == 2.0);
  CHECK(s.warnings.empty());
}

TEST_CASE("a disconnected partial workspace loads with a warning") {
  const Scenario s = load_scenario(data_dir() + "/disconnected.json");
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].find("/groups/1/workspace") != std::string::npos);
  CHECK(s.warnings[0].find("2 of 6 regions") != std::string::npos);
}

TEST_CASE("JSON nested deeper than the limit is refused at the bracket that crosses it") {
  const std::string deep(100, '[');
  const std::string err = error_of(deep);
  CHECK(err.find("t.json:1:65: ") == 0);
  CHECK(err.find("nested deeper than 64") != std::string::npos);
  // Brackets inside strings are text, not nesting.
  const std::string text = scenario(kRegions, "", kGroup);
  const std::string in_string =
      R"({"description": ")" + std::string(200, '[') + R"(", )" + text.substr(1);
  CHECK(error_of(in_string).empty());
}

TEST_CASE("a duplicate JSON key is an error at its path") {
  const std::string err = error_of(scenario(
      kRegions, "",
      R"({"name": "g", "speed": 1, "speed": 2, "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})"));
  CHECK(err == "t.json: /groups/0/speed: duplicate key 'speed' (each key may appear once)");
}

TEST_CASE("JSON syntax errors carry line and column, also for number overflow") {
  CHECK(error_of("").find("t.json:1:1: JSON syntax error") == 0);
  CHECK(error_of("{\n  \"name\": 1e400\n}")
            .find("t.json:2:11: JSON syntax error: number "
                  "overflow parsing '1e400'") == 0);
  // An invalid literal is reported where it stops matching (here the line end after "tru").
  CHECK(error_of("{\n  \"name\": tru\n}").find("t.json:2:14: JSON syntax error") == 0);
  // Columns count characters, not UTF-8 bytes.
  CHECK(error_of("{\"é\": x}").find("t.json:1:7: ") == 0);
  CHECK(error_of("[1, 2] 3").find("t.json:1:8: ") == 0);
}

TEST_CASE("too many JSON values are refused") {
  std::string text = "[";
  for (std::size_t i = 0; i < kMaxJsonValues + 1; ++i) text += "0,";
  text += "0]";
  CHECK(error_of(text).find("more than 4194304 values") != std::string::npos);
}

TEST_CASE("the input file reader refuses oversize files with the limit in the message") {
  const std::string path = data_dir() + "/small.json";
  CHECK_THROWS_WITH_AS((void)read_input_file(path, "scenario file", 100),
                       doctest::Contains("is too large"), couplet::UserError);
  CHECK(read_input_file(path, "scenario file").size() > 100);
}

TEST_CASE("values outside the safe ranges are errors") {
  CHECK(error_of(scenario(R"({"id": "a", "pos": [1e300, 0]})", "", kGroup))
            .find("t.json: /workspace/regions/0/pos/0: expected x <= 1e+09 m") == 0);
  CHECK(error_of(scenario(kRegions, R"({"from": "a", "to": "b", "weight": 0})", kGroup))
            .find("/workspace/edges/0/weight: expected an edge weight > 0") != std::string::npos);
  const std::string slow =
      R"({"name": "g", "speed": 1e-9, "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", slow)).find("/groups/0/speed: expected a speed between") !=
        std::string::npos);
  const std::string huge =
      R"({"name": "g", "importance": 99999999999999999999, "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(
      error_of(scenario(kRegions, "", huge)).find("/groups/0/importance: expected an importance") !=
      std::string::npos);
  const std::string frac =
      R"({"name": "g", "importance": 1.5, "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", frac)).find("(an integer), got 1.5") != std::string::npos);
  const std::string whole =
      R"({"name": "g", "importance": 2.0, "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(load_text(scenario(kRegions, "", whole)).groups[0].importance == 2);
}

TEST_CASE("directed edges may run both ways but never overlap an undirected one") {
  const Scenario s = load_text(scenario(
      kRegions,
      R"({"from": "a", "to": "b", "directed": true}, {"from": "b", "to": "a", "directed": true})",
      kGroup));
  CHECK(s.workspace.edges.size() == 2);
  CHECK(error_of(
            scenario(kRegions, R"(["a", "b"], {"from": "b", "to": "a", "directed": true})", kGroup))
            .find("/workspace/edges/1: duplicate edge between 'b' and 'a'") != std::string::npos);
}

TEST_CASE("an edge between regions at the same position needs a weight") {
  const std::string regions = R"({"id": "a", "pos": [1, 1]}, {"id": "b", "pos": [1, 1]})";
  CHECK(error_of(scenario(regions, R"(["a", "b"])", kGroup)).find("same position") !=
        std::string::npos);
  CHECK(load_text(scenario(regions, R"({"from": "a", "to": "b", "weight": 2})", kGroup))
            .workspace.edges[0]
            .weight == 2.0);
}

TEST_CASE("names, labels and colours must match their patterns") {
  CHECK(error_of(scenario(R"({"id": "a b", "pos": [0, 0]})", "", kGroup))
            .find("/workspace/regions/0/id: expected a region id matching") != std::string::npos);
  CHECK(error_of(scenario(R"({"id": "a", "pos": [0, 0], "labels": ["true"]})", "", kGroup))
            .find("/workspace/regions/0/labels/0: expected a proposition") != std::string::npos);
  CHECK(error_of(scenario(R"({"id": "a", "pos": [0, 0], "labels": ["G"]})", "", kGroup))
            .find("/workspace/regions/0/labels/0:") != std::string::npos);
  const std::string bad_color =
      R"({"name": "g", "color": "red", "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", bad_color)).find("/groups/0/color: expected a colour") !=
        std::string::npos);
  const std::string bad_name =
      R"({"name": "g/h", "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", bad_name)).find("/groups/0/name: expected a group name") !=
        std::string::npos);
}

TEST_CASE("partial workspace selectors: rectangles are inclusive, empty selections fail") {
  const std::string rect =
      R"({"name": "g", "workspace": [{"rect": [0, 0, 3, 0]}], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  const Scenario s = load_text(scenario(kRegions, R"(["a", "c"])", rect));
  CHECK(s.groups[0].regions == std::vector<RegionId>{0, 2});  // a (0,0) and c (3,0), not b (3,4)
  const std::string none =
      R"({"name": "g", "workspace": [{"rect": [10, 10, 11, 11]}], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", none))
            .find("/groups/0/workspace: the partial workspace selects no region") !=
        std::string::npos);
  const std::string some =
      R"({"name": "g", "workspace": ["a", {"rect": [10, 10, 11, 11]}], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  const Scenario w = load_text(scenario(kRegions, "", some));
  REQUIRE(w.warnings.size() == 1);
  CHECK(w.warnings[0].find("/groups/0/workspace/1/rect: the rectangle contains no region") !=
        std::string::npos);
  const std::string all_false =
      R"({"name": "g", "workspace": [{"all": false}], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", all_false))
            .find("/groups/0/workspace/0/all: expected true") != std::string::npos);
  const std::string two =
      R"({"name": "g", "workspace": [{"all": true, "tag": "x"}], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", two)).find("exactly one of 'rect', 'tag' or 'all'") !=
        std::string::npos);
}

TEST_CASE("a group cannot inherit its own task") {
  const std::string self =
      R"({"name": "g", "inherits": ["g"], "workspace": ["a"], "task": "t", "agents": [{"id": "x", "start": "a"}]})";
  CHECK(error_of(scenario(kRegions, "", self))
            .find("/groups/0/inherits/0: group 'g' cannot inherit") != std::string::npos);
}

TEST_CASE("a grid workspace checks its own keys") {
  const std::string group = R"(, "groups": [)" + kGroup + "]}";
  auto grid = [&](const std::string& ws) { return R"({"name": "t", "workspace": )" + ws + group; };
  CHECK(error_of(grid(R"({"map": "maps/small.map", "connectivity": 6})"))
            .find("/workspace/connectivity: expected connectivity 4 or 8, got 6") !=
        std::string::npos);
  CHECK(error_of(grid(R"({"map": "maps/small.map", "regions": []})")).find("not both") !=
        std::string::npos);
  CHECK(error_of(grid(R"({"connectivity": 4})")).find("missing required key 'map'") !=
        std::string::npos);
  CHECK(error_of(grid(R"({"mapp": "x"})")).find("/workspace/mapp: unknown key 'mapp'") !=
        std::string::npos);
  CHECK(
      error_of(grid(R"({"map": "maps/small.map", "labels": [{"cell": [4, 0], "labels": ["g"]}]})"))
          .find("/workspace/labels/0/cell/0: expected a row between 0 and 3, got 4") !=
      std::string::npos);
  CHECK(error_of(grid(R"({"map": "maps/small.map", "cell_size": -1})"))
            .find("/workspace/cell_size: expected a cell size > 0") != std::string::npos);
  // The default is 4-connected with 1 m cells; the group of kGroup starts at region "a", absent.
  CHECK(error_of(grid(R"({"map": "maps/small.map"})"))
            .find("/groups/0/agents/0/start: unknown region 'a'") != std::string::npos);
}

TEST_CASE("names quoted in messages stay on one line and short") {
  const std::string text = R"({"name": "t", "workspace": {"regions": [{"id": "a", "pos": [0, 0]}]},
    "groups": [{"name": "g", "workspace": [{"tag": "x\ny"}], "task": "t", "agents": []}]})";
  const std::string err = error_of(text);
  CHECK(err.find("no region has the tag 'x\\x0ay'") != std::string::npos);
  CHECK(err.find('\n') == std::string::npos);
  const std::string long_key = std::string(59, 'k') + "é" + std::string(100, 'k');
  const std::string err2 = error_of(R"({")" + long_key + R"(": 1})");
  CHECK(err2.find("unknown key '" + std::string(59, 'k') + "...'") != std::string::npos);
}

TEST_CASE("NaN and infinite positions cannot get in") {
  for (const std::string bad : {"NaN", "Infinity", "-Infinity", "1e999"}) {
    const std::string err =
        error_of(scenario(R"({"id": "a", "pos": [)" + bad + ", 0]}", "", kGroup));
    CHECK_MESSAGE(err.find("t.json:1:") == 0, err);
    CHECK(err.find("JSON syntax error") != std::string::npos);
  }
}
