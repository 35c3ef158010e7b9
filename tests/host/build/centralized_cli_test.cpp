#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/build/centralized.h"
#include "tests/support/process.h"

#include "host/automata/translate.h"
#include "host/build/plan.h"
#include "host/scenario/loader.h"

namespace ct = couplet::testing;

TEST_CASE("couplet centralized: --help, and usage errors exit 2 with one message") {
  const auto help = ct::couplet("centralized --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("usage: couplet centralized SCENARIO") != std::string::npos);
  CHECK(help.out.find("--max-states") != std::string::npos);

  const auto missing = ct::couplet("centralized");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("missing SCENARIO") != std::string::npos);

  for (const char* bad : {"abc", "1e7", "99999999999999999999999"}) {
    const auto r =
        ct::couplet(std::string("centralized configs/door-small.json --max-states ") + bad);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--max-states: expected a whole number") != std::string::npos);
  }
  CHECK(ct::couplet("centralized a.json b.json").exit_code == 2);
}

namespace {
std::string config(const std::string& name) {
  return std::string(COUPLET_SOURCE_DIR) + "/configs/" + name;
}
}  // namespace

TEST_CASE("couplet centralized finds the optimum of the shipped small scenarios") {
  for (const char* name : {"door-small.json", "relay-small.json"}) {
    CAPTURE(name);
    const auto sc = couplet::scenario::load_scenario(config(name));
    std::vector<couplet::automata::Buchi> nbas;
    for (const auto& g : sc.groups) nbas.push_back(couplet::automata::translate(g.task));
    const auto expected = couplet::build::solve_centralized(sc, nbas);
    REQUIRE(expected.found);

    const auto text = ct::couplet("centralized " + config(name));
    CHECK(text.exit_code == 0);
    CHECK(text.out.find("joint states: " + expected.joint_states.decimal) != std::string::npos);
    CHECK(text.out.find("optimal joint lasso") != std::string::npos);

    const auto json = ct::couplet("centralized " + config(name) + " --json");
    REQUIRE(json.exit_code == 0);
    const auto j = nlohmann::json::parse(json.out);
    CHECK(j["found"] == true);
    CHECK(j["cost"].get<double>() == doctest::Approx(expected.cost));
    CHECK(j["agents"].size() == sc.agent_count());
  }
}

TEST_CASE("couplet centralized refuses above --max-states with the exact joint state count") {
  const auto r = ct::couplet("centralized " + config("door-small.json") + " --max-states 100");
  CHECK(r.exit_code == 2);
  CHECK(r.out.find("joint states: ") != std::string::npos);  // printed before refusing
  CHECK(r.err.find("states, above the limit of 100 (--max-states)") != std::string::npos);

  // The paper's depot, when the scenario is in the tree: far beyond any limit.
  if (std::filesystem::exists(config("warehouse.json"))) {
    const auto w = ct::couplet("centralized " + config("warehouse.json"));
    CHECK(w.exit_code == 2);
    CHECK(w.err.find("× 10^") != std::string::npos);
  } else {
    MESSAGE("configs/warehouse.json is not in this tree: depot refusal not checked");
  }

  CHECK(ct::couplet("centralized /nonexistent/scenario.json").exit_code == 2);
}

// Lemma 2 in practice: on the shipped small scenarios, when the centralized planner finds a joint
// plan, every agent's decentralized initial plan exists; both costs are reported side by side.
TEST_CASE("Lemma 2: a joint plan implies every agent's decentralized plan, costs side by side") {
  for (const char* name : {"door-small.json", "relay-small.json"}) {
    INFO(name);
    const auto s =
        couplet::scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/" + name);
    std::vector<couplet::automata::Buchi> per_group;
    for (const auto& g : s.groups) per_group.push_back(couplet::automata::translate(g.task));
    const auto central = couplet::build::solve_centralized(s, per_group);
    REQUIRE(central.found);
    const auto models = couplet::build::build_models(s);
    const auto plans = couplet::build::plan_agents(s, models);
    REQUIRE(plans.size() == s.agent_count());
    double decentralized = 0.0;
    for (const auto& p : plans) {
      INFO(p.agent);
      CHECK(p.found);
      decentralized += p.prefix_cost + s.run.suffix_weight * p.suffix_cost;
    }
    MESSAGE(std::string(name) << ": centralized optimum " << central.cost << " ("
                              << central.reachable_states
                              << " reachable joint states), decentralized initial plans "
                              << decentralized);
    const auto r = couplet::testing::couplet(std::string("centralized ") + COUPLET_SOURCE_DIR +
                                             "/configs/" + name + " --json");
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["decentralized"]["all_found"] == true);
    CHECK(j["decentralized"]["cost"].get<double>() == doctest::Approx(decentralized));
  }
}
