// `couplet bench union`: the sizes it prints are the union store's, for every pair `inherits`
// allows, and usage errors exit 2.
#include <doctest/doctest.h>

#include <string>

#include "shared/model/union_model.h"
#include "tests/shared/union/support.h"
#include "tests/support/process.h"

using namespace couplet;
using namespace couplet::testing;

namespace {
model::UnionStore<> g_store;
}

TEST_CASE("bench union prints each inheriting pair's union size and every candidate") {
  const Built& b = depot();
  const auto r = couplet::testing::couplet("bench union " + std::string(COUPLET_SOURCE_DIR) +
                                           "/configs/warehouse.json --repeat 3");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::size_t collectors = b.group("collectors");
  for (const char* name : {"belt_t", "belt_m"}) {
    const std::size_t own = b.group(name);
    REQUIRE(g_store.build(b.images[own], b.images[collectors]) == Status::kOk);
    const auto& st = g_store.stats();
    CHECK(r.out.find(std::string(name) + " inherits collectors") != std::string::npos);
    const std::string sizes =
        std::to_string(st.states) + " states (" + std::to_string(st.own_states) + " + " +
        std::to_string(st.inherited_states) + "), " + std::to_string(st.edges) + " edges";
    CHECK(r.out.find(sizes) != std::string::npos);
    for (const auto& agent : b.scenario.groups[own].agents)
      CHECK(r.out.find("  " + agent.id + " ") != std::string::npos);
  }
  CHECK(r.out.find("no inheritance plan") == std::string::npos);
  CHECK(r.out.find("over 10 candidates") != std::string::npos);
}

TEST_CASE("bench union: usage errors exit 2 with one line") {
  const auto missing = couplet::testing::couplet("bench union /nonexistent/scenario.json");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("/nonexistent/scenario.json") != std::string::npos);
  const auto bad = couplet::testing::couplet("bench union " + std::string(COUPLET_SOURCE_DIR) +
                                             "/configs/warehouse.json --repeat -1");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--repeat") != std::string::npos);
  const auto none = couplet::testing::couplet("bench union");
  CHECK(none.exit_code == 2);
}
