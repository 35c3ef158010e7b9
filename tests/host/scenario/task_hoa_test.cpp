// A group's task given as an HOA file: the depot with the collectors' task as the HOA couplet
// translate --hoa prints for their LTL, or as a hand-written generalized Büchi automaton, plans
// like the LTL task; bad files and propositions are refused with the file, line and column.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "host/build/pipeline.h"
#include "host/build/plan.h"
#include "host/build/propositions.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "tests/support/process.h"

using namespace couplet;
namespace fs = std::filesystem;

namespace {

const std::string kCollectorsLtl = "[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))";

std::string source(const std::string& rel) {
  return std::string(COUPLET_SOURCE_DIR) + "/" + rel;
}

// A folder with collectors.hoa (`hoa`) and scenario.json: configs/warehouse.json with the
// collectors' task replaced by "task_hoa": "collectors.hoa" (plus `extra` merged into the group).
std::string depot_variant(const std::string& name, const std::string& hoa,
                          const nlohmann::json& extra = nlohmann::json::object()) {
  const fs::path dir =
      fs::temp_directory_path() / ("couplet-task-hoa-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "collectors.hoa", std::ios::binary) << hoa;
  nlohmann::json j = nlohmann::json::parse(testing::read_file(source("configs/warehouse.json")));
  REQUIRE(j["groups"][0]["name"] == "collectors");
  REQUIRE(j["groups"][0]["task"] == kCollectorsLtl);
  j["groups"][0].erase("task");
  j["groups"][0]["task_hoa"] = "collectors.hoa";
  j["groups"][0].update(extra);
  std::ofstream(dir / "scenario.json", std::ios::binary) << j.dump(2);
  return (dir / "scenario.json").string();
}

std::string load_error(const std::string& path) {
  try {
    const scenario::Scenario s = scenario::load_scenario(path);
    (void)build::classify_propositions(s);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

// Every agent plans in both scenarios, at the same prefix and suffix costs.
void same_plans(const scenario::Scenario& a, const scenario::Scenario& b) {
  const auto pa = build::plan_agents(a, build::build_models(a));
  const auto pb = build::plan_agents(b, build::build_models(b));
  REQUIRE(pa.size() == pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    INFO("agent " << pa[i].agent);
    CHECK(pa[i].agent == pb[i].agent);
    REQUIRE(pa[i].found);
    REQUIRE(pb[i].found);
    CHECK(pb[i].prefix_cost == doctest::Approx(pa[i].prefix_cost));
    CHECK(pb[i].suffix_cost == doctest::Approx(pa[i].suffix_cost));
  }
}

const char* const kHead = "HOA: v1\nStates: 1\nStart: 0\nAP: 2 \"g\" \"o\"\n";

}  // namespace

TEST_CASE("the HOA that translate --hoa prints for the collectors' LTL plans at the same cost") {
  const auto hoa = testing::couplet("translate --hoa '" + kCollectorsLtl + "'");
  REQUIRE(hoa.exit_code == 0);
  const std::string path = depot_variant("translated", hoa.out);
  const scenario::Scenario ltl = scenario::load_scenario(source("configs/warehouse.json"));
  const scenario::Scenario from_hoa = scenario::load_scenario(path);
  REQUIRE(from_hoa.groups[0].automaton.has_value());
  CHECK(from_hoa.groups[0].task.empty());
  CHECK(from_hoa.groups[0].task_hoa == (fs::path(path).parent_path() / "collectors.hoa").string());
  CHECK_FALSE(from_hoa.groups[0].automaton->degeneralized);
  const auto classes = build::classify_propositions(from_hoa);
  const auto expected = build::classify_propositions(ltl);
  CHECK(classes[0].local == expected[0].local);
  CHECK(classes[0].remote == std::vector<std::string>{"o", "o2"});
  CHECK(classes[0].remote == expected[0].remote);
  same_plans(ltl, from_hoa);
}

TEST_CASE("a hand-written generalized Büchi task with transition marks is degeneralized, plans") {
  const std::string path =
      depot_variant("tgba", testing::read_file(source("tests/data/hoa/collectors_tgba.hoa")));
  const scenario::Scenario ltl = scenario::load_scenario(source("configs/warehouse.json"));
  const scenario::Scenario from_hoa = scenario::load_scenario(path);
  REQUIRE(from_hoa.groups[0].automaton.has_value());
  CHECK(from_hoa.groups[0].automaton->degeneralized);
  CHECK(from_hoa.groups[0].automaton->acceptance_sets == 3);
  CHECK(build::classify_propositions(from_hoa)[0].remote == std::vector<std::string>{"o", "o2"});
  same_plans(ltl, from_hoa);
}

TEST_CASE("task and task_hoa: exactly one, and the file must exist") {
  const std::string both = depot_variant("both", "", {{"task", "[]<> g"}});
  CHECK(load_error(both).find("/groups/0: a group has either 'task' (LTL) or 'task_hoa'") !=
        std::string::npos);
  nlohmann::json j = nlohmann::json::parse(testing::read_file(both));
  j["groups"][0].erase("task");
  j["groups"][0].erase("task_hoa");
  const std::string neither = testing::temp_file(j.dump());
  CHECK(load_error(neither).find("/groups/0: missing required key 'task' (or 'task_hoa')") !=
        std::string::npos);
  j["groups"][0]["task_hoa"] = "no-such-file.hoa";
  const std::string missing = testing::temp_file(j.dump());
  const std::string e = load_error(missing);
  CHECK(e.find("/groups/0/task_hoa: ") != std::string::npos);
  CHECK(e.find("no-such-file.hoa") != std::string::npos);
}

TEST_CASE("bad HOA names the scenario key, the HOA file, line and column, and what was expected") {
  struct Row {
    std::string body;
    std::string where_what;
  };
  const Row rows[] = {
      {"Acceptance: 1 Fin(0)\n--BODY--\nState: 0\n[0] 0\n--END--\n",
       ":5:15: unsupported acceptance condition at 'Fin'"},
      {"Acceptance: 2 Fin(0) & Inf(1)\n--BODY--\nState: 0\n[0] 0\n--END--\n",
       ":5:15: unsupported acceptance condition at 'Fin'"},
      {"Acceptance: 2 Inf(0) | Inf(1)\n--BODY--\nState: 0\n[0] 0\n--END--\n",
       ":5:22: unsupported acceptance condition at '|'"},
      {"Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n0\n--END--\n", ":8:1: implicit labels"},
      {"Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0 & ] 0\n--END--\n", ":8:6: expected a label"},
      {"Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[2] 0\n--END--\n",
       ":8:2: proposition index out of range"},
  };
  int k = 0;
  for (const Row& row : rows) {
    CAPTURE(row.body);
    const std::string e = load_error(depot_variant("bad" + std::to_string(k++), kHead + row.body));
    CHECK(e.find("/groups/0/task_hoa: ") != std::string::npos);
    CHECK(e.find("collectors.hoa" + row.where_what) != std::string::npos);
  }
}

TEST_CASE("HOA propositions are checked against the labels as LTL ones are") {
  SUBCASE("a proposition that labels no region") {
    const std::string e = load_error(
        depot_variant("nolabel",
                      "HOA: v1\nStates: 1\nStart: 0\nAP: 2 \"g\" \"zz\"\nAcceptance: 1 Inf(0)\n"
                      "--BODY--\nState: 0 {0}\n[0 & 1] 0\n--END--\n"));
    CHECK(e.find("/groups/0/task_hoa: ") != std::string::npos);
    CHECK(e.find("collectors.hoa:4:11: proposition 'zz' labels no region") != std::string::npos);
  }
  SUBCASE("a remote proposition under a negation, however deep") {
    const std::string e = load_error(depot_variant(
        "negative", std::string(kHead) + "Acceptance: 1 Inf(0)\n--BODY--\nState: 0 {0}\n"
                                         "[0 & !(0 & !!1)] 0\n--END--\n"));
    CHECK(e.find("collectors.hoa:8:14: remote proposition 'o' (it labels only regions outside "
                 "group 'collectors''s partial workspace) occurs negatively") != std::string::npos);
  }
  SUBCASE("a remote proposition under two negations is positive") {
    const std::string path =
        depot_variant("positive", std::string(kHead) +
                                      "Acceptance: 1 Inf(0)\n--BODY--\nState: 0 {0}\n"
                                      "[0 & !!1] 0\n--END--\n");
    const scenario::Scenario s = scenario::load_scenario(path);
    CHECK(build::classify_propositions(s)[0].remote == std::vector<std::string>{"o"});
  }
  SUBCASE("a local proposition may be negated") {
    const std::string path =
        depot_variant("local", std::string(kHead) +
                                   "Acceptance: 1 Inf(0)\n--BODY--\nState: 0 {0}\n"
                                   "[!0 & 1] 0\n--END--\n");
    CHECK(load_error(path).empty());
  }
}

TEST_CASE("couplet check shows the HOA file and exits 2 with one line on a bad one") {
  const auto hoa = testing::couplet("translate --hoa '" + kCollectorsLtl + "'");
  const std::string good = depot_variant("check", hoa.out);
  const auto ok = testing::couplet("check '" + good + "'");
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("task: HOA file ") != std::string::npos);
  CHECK(ok.out.find("remote o, o2") != std::string::npos);
  const std::string bad =
      depot_variant("check-bad", std::string(kHead) + "Acceptance: 1 Fin(0)\n--BODY--\n--END--\n");
  const auto r = testing::couplet("check '" + bad + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find("collectors.hoa:5:15: unsupported acceptance") != std::string::npos);
}
