// `couplet check` as a user runs it: every bad input ends with exit code 2 and one line naming
// the file, the JSON path or line:column, and what was expected.
#include <doctest/doctest.h>

#include <algorithm>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace {

std::string data(const std::string& name) {
  return std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario/" + name;
}

couplet::testing::ProcessResult check(const std::string& file, const std::string& flags = "") {
  return couplet::testing::couplet("check '" + data(file) + "'" + flags);
}

// Exit 2, nothing on stdout, exactly one line on stderr holding every part.
void expect_error(const std::string& file, std::initializer_list<std::string> parts) {
  const auto r = check(file);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  for (const auto& p : parts) CHECK_MESSAGE(r.err.find(p) != std::string::npos, "missing: " << p);
}

}  // namespace

TEST_CASE("an edge endpoint that names no region is an error at its array index") {
  expect_error("unknown_region_edge.json",
               {"unknown_region_edge.json: /workspace/edges/2/1: ", "unknown region 'zz'"});
}

TEST_CASE("an edge object's unknown endpoint is reported at its key") {
  expect_error("unknown_region_edge_object.json",
               {"unknown_region_edge_object.json: /workspace/edges/3/to: ", "unknown region 'q9'"});
}

TEST_CASE("an agent starting at an unknown region is an error at its start") {
  expect_error("unknown_region_start.json",
               {"unknown_region_start.json: /groups/0/agents/1/start: ", "unknown region 'zz'"});
}

TEST_CASE("a partial workspace entry that names no region is an error") {
  expect_error("unknown_region_workspace.json",
               {"unknown_region_workspace.json: /groups/1/workspace/1: ", "unknown region 'q7'"});
}

TEST_CASE("a tag selector that matches no region is an error") {
  expect_error("unknown_tag.json",
               {"unknown_tag.json: /groups/1/workspace/0/tag: ", "no region has the tag 'docks'"});
}

TEST_CASE("a duplicate region id names both occurrences") {
  expect_error("duplicate_region.json", {"duplicate_region.json: /workspace/regions/2/id: ",
                                         "duplicate region id 'a'", "/workspace/regions/0"});
}

TEST_CASE("agent ids must be unique across groups") {
  expect_error("duplicate_agent.json", {"duplicate_agent.json: /groups/1/agents/0/id: ",
                                        "duplicate agent id 'c1'", "/groups/0/agents/0/id"});
}

TEST_CASE("a duplicate group name names the first occurrence") {
  expect_error("duplicate_group.json", {"duplicate_group.json: /groups/1/name: ",
                                        "duplicate group name 'collectors'", "/groups/0/name"});
}

TEST_CASE("an undirected edge given twice, in either order, is an error") {
  expect_error("duplicate_edge.json", {"duplicate_edge.json: /workspace/edges/7: ",
                                       "duplicate edge between 'c' and 'b'", "/workspace/edges/1"});
}

TEST_CASE("a self-loop in the input is an error") {
  expect_error("self_loop.json", {"self_loop.json: /workspace/edges/7/1: ", "self-loop", "'e'"});
}

TEST_CASE("a start region outside the group's partial workspace is an error") {
  expect_error("start_outside.json",
               {"start_outside.json: /groups/1/agents/0/start: ",
                "region 'a' is not in the partial workspace of group 'helpers'"});
}

TEST_CASE("a negative speed is an error naming the expected range") {
  expect_error("negative_speed.json",
               {"negative_speed.json: /groups/1/speed: ", "expected a speed > 0 m/s", "got -1"});
}

TEST_CASE("a zero speed is an error") {
  expect_error("zero_speed.json",
               {"zero_speed.json: /groups/0/speed: ", "expected a speed > 0 m/s", "got 0"});
}

TEST_CASE("a string where a number is expected names the path and the type") {
  expect_error("speed_string.json",
               {"speed_string.json: /groups/0/speed: ", "a number", "got string \"fast\""});
  expect_error("pos_string.json",
               {"pos_string.json: /workspace/regions/3/pos/1: ", "a number", "got string \"4\""});
}

TEST_CASE("an unknown key is an error listing the keys allowed there") {
  expect_error("unknown_key.json",
               {"unknown_key.json: /groups/0/sped: ", "unknown key 'sped'", "speed"});
  expect_error("unknown_key_top.json",
               {"unknown_key_top.json: /grups: ", "unknown key 'grups'", "groups"});
}

TEST_CASE("a missing required key is an error at the object that lacks it") {
  expect_error("missing_task.json",
               {"missing_task.json: /groups/1: ", "missing required key 'task'"});
  expect_error("missing_pos.json",
               {"missing_pos.json: /workspace/regions/4: ", "missing required key 'pos'"});
  expect_error("missing_groups.json",
               {"missing_groups.json: (top level): ", "missing required key 'groups'"});
}

TEST_CASE("references to unknown groups and agents are errors") {
  expect_error("unknown_inherit.json",
               {"unknown_inherit.json: /groups/1/inherits/0: ", "unknown group 'collector'"});
  expect_error("unknown_failure_agent.json",
               {"unknown_failure_agent.json: /failures/0/agent: ", "unknown agent 'h9'"});
}

TEST_CASE("run parameters and failure times are range-checked") {
  expect_error("negative_horizon.json", {"negative_horizon.json: /run/horizon: ", "> 0", "-5"});
  expect_error("repair_before_failure.json",
               {"repair_before_failure.json: /failures/0/repair_at: ", "after the failure"});
}

TEST_CASE("a JSON syntax error names line and column") {
  expect_error("syntax_error.json",
               {"syntax_error.json:6:7: ", "JSON syntax error", "expected ']'"});
}

TEST_CASE("a disconnected partial workspace is a warning naming the unreachable regions") {
  const auto r = check("disconnected.json");
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.rfind("warning: ", 0) == 0);
  CHECK(r.err.find("disconnected.json: /groups/1/workspace: ") != std::string::npos);
  CHECK(r.err.find("group 'helpers' is not connected") != std::string::npos);
  CHECK(r.err.find("from 'd'") != std::string::npos);
  CHECK(r.err.find(": x, y\n") != std::string::npos);
  CHECK(r.out.find("group helpers") != std::string::npos);

  const auto j = check("disconnected.json", " --json");
  CHECK(j.exit_code == 0);
  const auto out = nlohmann::json::parse(j.out);
  CHECK(out["warnings"].size() == 1);
  CHECK(out["groups"][1]["unreachable"] == nlohmann::json::array({"x", "y"}));
  CHECK(out["groups"][0]["unreachable"].empty());
}

TEST_CASE("an unknown map character names map file, line and column") {
  expect_error("map_bad_char.json", {"maps/bad_char.map:6:3: ", "unknown map character 'x'"});
}

TEST_CASE("a map with fewer rows than its height is an error at the end of file") {
  expect_error("map_too_few_rows.json",
               {"maps/too_few_rows.map:8:1: ", "expected 4 map rows", "found 3"});
}

TEST_CASE("a map with more rows than its height is an error at the first extra row") {
  expect_error("map_too_many_rows.json",
               {"maps/too_many_rows.map:7:1: ", "expected 2 map rows", "found more"});
}

TEST_CASE("a map row of the wrong length is an error at the column where it ends") {
  expect_error("map_row_length.json",
               {"maps/row_length.map:6:5: ", "map row 1 has 4 cells, expected 5"});
}

TEST_CASE("absurd map dimensions are refused before any allocation") {
  expect_error("map_huge.json", {"maps/huge.map:2:8: ", "height 100000 is too large", "4096"});
}

TEST_CASE("a misspelt map header line is an error") {
  expect_error("map_bad_header.json",
               {"maps/bad_header.map:2:1: ", "expected 'height'", "'hight'"});
}

TEST_CASE("a label on a blocked cell is an error") {
  expect_error("blocked_label.json",
               {"blocked_label.json: /workspace/labels/1/cell: ", "cell [0, 2] is blocked"});
  expect_error("blocked_label_rect.json",
               {"blocked_label_rect.json: /workspace/labels/0/rect: ", "cell [1, 1] is blocked"});
}

TEST_CASE("a missing map file is an error at the map key") {
  expect_error("missing_map.json",
               {"missing_map.json: /workspace/map: ", "cannot read map file", "nope.map"});
}

TEST_CASE("a missing scenario file and a directory are errors") {
  auto r = couplet::testing::couplet("check /nonexistent/x.json");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("cannot read scenario file '/nonexistent/x.json'") != std::string::npos);
  r = couplet::testing::couplet("check '" + data("maps") + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("it is a directory") != std::string::npos);
  r = couplet::testing::couplet("check");
  CHECK(r.exit_code == 2);
}

TEST_CASE("check prints a readable summary of the small scenario") {
  const auto r = check("small.json");
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("workspace: 6 regions, 7 edges") != std::string::npos);
  CHECK(r.out.find("2 groups, 3 agents") != std::string::npos);
  CHECK(r.out.find("partial workspace: 3 regions, 3 edges") != std::string::npos);
  CHECK(r.out.find("agents (2): c1@a, c2@b") != std::string::npos);
  CHECK(r.out.find("inherits: collectors") != std::string::npos);
  CHECK(r.out.find("propositions: local g, r; remote o") != std::string::npos);
  CHECK(r.out.find("collectors / helpers: 4 pairs (a-c, b-c, b-e, c-d), 1 shared (c)") !=
        std::string::npos);
}

TEST_CASE("check --json reports counts, groups and bordering pairs") {
  const auto r = check("small.json", " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["regions"] == 6);
  CHECK(j["edges"] == 7);
  CHECK(j["agents"] == 3);
  REQUIRE(j["groups"].size() == 2);
  CHECK(j["groups"][0]["name"] == "collectors");
  CHECK(j["groups"][0]["regions"] == 3);
  CHECK(j["groups"][0]["edges"] == 3);
  CHECK(j["groups"][1]["regions"] == 4);
  CHECK(j["groups"][1]["edges"] == 3);
  CHECK(j["groups"][1]["agents"][0]["start"] == "d");
  CHECK(j["groups"][1]["propositions"] == nlohmann::json::array({"o", "t1"}));
  REQUIRE(j["bordering"].size() == 1);
  CHECK(j["bordering"][0]["a"] == "collectors");
  CHECK(j["bordering"][0]["b"] == "helpers");
  CHECK(j["bordering"][0]["pairs"] ==
        nlohmann::json::parse(R"([["a","c"],["b","c"],["b","e"],["c","d"]])"));
  CHECK(j["bordering"][0]["shared"] == nlohmann::json::array({"c"}));
  CHECK(j["warnings"].empty());
  CHECK(j["workspace"]["kind"] == "explicit");
  CHECK(j["failures"] == 2);
}

TEST_CASE("check --json describes a grid workspace") {
  const auto r = check("grid.json", " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["workspace"]["kind"] == "grid");
  CHECK(j["workspace"]["connectivity"] == 8);
  CHECK(j["workspace"]["width"] == 5);
  CHECK(j["workspace"]["height"] == 4);
  CHECK(j["regions"] == 16);
  CHECK(j["edges"] == 30);
  CHECK(j["groups"][0]["regions"] == 8);
}

TEST_CASE("a remote proposition under a negation fails with its column in the task") {
  auto text = couplet::testing::read_file(std::string(COUPLET_SOURCE_DIR) +
                                          "/tests/data/scenario/small.json");
  const std::string from = "[](r -> o)", to = "[](r -> !o)";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const auto path = couplet::testing::temp_file(text);
  const auto r = couplet::testing::couplet("check " + path);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/groups/0/task: column 37: remote proposition 'o'") != std::string::npos);
  CHECK(r.err.find("occurs negatively") != std::string::npos);
  CHECK(r.err.find("^") != std::string::npos);
}

TEST_CASE("a proposition that labels no region fails with its column") {
  auto text = couplet::testing::read_file(std::string(COUPLET_SOURCE_DIR) +
                                          "/tests/data/scenario/small.json");
  const std::string from = "[]<> t1 && []<> o", to = "[]<> t1 && []<> zz";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const auto path = couplet::testing::temp_file(text);
  const auto r = couplet::testing::couplet("check " + path);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/groups/1/task: column 17: proposition 'zz' labels no region") !=
        std::string::npos);
}

TEST_CASE("check --json classifies every task proposition as local or remote") {
  const auto r = couplet::testing::couplet(std::string("check ") + COUPLET_SOURCE_DIR +
                                           "/configs/warehouse.json --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["groups"][0]["local"] == nlohmann::json::array({"g", "r", "b", "d"}));
  CHECK(j["groups"][0]["remote"] == nlohmann::json::array({"o", "o2"}));
  CHECK(j["groups"][1]["remote"].empty());
}

namespace {

// small.json with the helpers' task replaced.
std::string small_with_helpers_task(const std::string& task) {
  auto text = couplet::testing::read_file(std::string(COUPLET_SOURCE_DIR) +
                                          "/tests/data/scenario/small.json");
  const std::string from = "\"task\": \"[]<> t1 && []<> o\"";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "\"task\": \"" + task + "\"");
  return couplet::testing::temp_file(text);
}

}  // namespace

TEST_CASE("check --json --graph lists every region and edge as loaded") {
  const auto r = check("small.json", " --json --graph");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& regions = j["graph"]["regions"];
  REQUIRE(regions.size() == 6);
  CHECK(regions[2]["id"] == "c");
  CHECK(regions[2]["pos"] == nlohmann::json::array({3.0, 4.0}));
  CHECK(regions[2]["labels"] == nlohmann::json::array({"r"}));
  CHECK(regions[4]["tags"] == nlohmann::json::array({"dock"}));
  const auto& edges = j["graph"]["edges"];
  REQUIRE(edges.size() == 7);
  CHECK(edges[0]["from"] == "a");
  CHECK(edges[0]["weight"] == 3.0);  // from the positions
  CHECK(edges[3]["weight"] == 2.5);
  CHECK(edges[6]["directed"] == true);
  CHECK(edges[0]["directed"] == false);
  CHECK(j["groups"][1]["members"] == nlohmann::json::array({"c", "d", "e", "f"}));
  CHECK(j["groups"][1]["avoids"].empty());
  // Without --graph none of it.
  const auto plain = nlohmann::json::parse(check("small.json", " --json").out);
  CHECK(!plain.contains("graph"));
  CHECK(!plain["groups"][0].contains("distances"));
}

TEST_CASE("check --graph gives distances from labelled regions and starts, edges as directed") {
  const auto j = nlohmann::json::parse(check("small.json", " --json --graph").out);
  const auto& d = j["groups"][1]["distances"];
  // Every region of the helpers' workspace is labelled: all four are sources.
  CHECK(d.size() == 4);
  CHECK(d["d"]["c"] == 2.5);
  CHECK(d["f"]["d"] == 5.0);
  CHECK(!d["d"].contains("f"));  // f -> d is directed, and b (the way round) is not the helpers'
  CHECK(d["e"]["e"] == 0.0);
  // The collectors: a (g, start), b (start), c (r); b-c is 4 m, a-c 5 m.
  const auto& c = j["groups"][0]["distances"];
  CHECK(c["b"]["c"] == 4.0);
  CHECK(c["a"]["c"] == 5.0);
}

TEST_CASE("check --graph keeps distances off the regions a task forbids for good") {
  const auto path = small_with_helpers_task("[]<> t1 && []<> o && [] !r");
  const auto r = couplet::testing::couplet("check " + path + " --json --graph");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& h = j["groups"][1];
  CHECK(h["avoids"] == nlohmann::json::array({"r"}));
  CHECK(h["members"].size() == 4);  // c stays in the partial workspace ...
  const auto& d = h["distances"];
  CHECK(!d.contains("c"));                                  // ... but is no source and no target
  CHECK(d["d"] == nlohmann::json::parse(R"({"d": 0.0})"));  // d's only way out was through c
  CHECK(d["e"]["d"] == 8.0);
  CHECK(d["f"]["e"] == 3.0);
}

TEST_CASE("check --graph reads forbidden propositions inside G of a conjunction") {
  const auto path = small_with_helpers_task("[](!r && !d) && []<> t1 && []<> o");
  const auto j =
      nlohmann::json::parse(couplet::testing::couplet("check " + path + " --json --graph").out);
  CHECK(j["groups"][1]["avoids"] == nlohmann::json::array({"d", "r"}));
  // Only forever: F !r or G(r -> !o) forbid nothing.
  const auto weaker = small_with_helpers_task("[]<> t1 && []<> o && <> !r && [](r -> !o)");
  const auto k =
      nlohmann::json::parse(couplet::testing::couplet("check " + weaker + " --json --graph").out);
  CHECK(k["groups"][1]["avoids"].empty());
}

TEST_CASE("check --graph without --json is an error") {
  const auto r = check("small.json", " --graph");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--graph needs --json") != std::string::npos);
}
