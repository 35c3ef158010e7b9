#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/build/centralized.h"
#include "tests/support/process.h"

#if __has_include("host/scenario/loader.h") && __has_include("host/automata/translate.h")
#define COUPLET_TEST_FRONT_END 1
#include "host/automata/translate.h"
#include "host/scenario/loader.h"
#endif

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

#ifdef COUPLET_TEST_FRONT_END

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

#endif
