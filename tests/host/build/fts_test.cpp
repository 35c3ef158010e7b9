#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "host/build/fts.h"
#include "host/util/error.h"
#include "tests/host/build/fixtures.h"

using namespace couplet;
using couplet::testing::ScenarioBuilder;

namespace {

// a, b, c belong to the collectors; e to the switches; f to nobody.
ScenarioBuilder two_groups() {
  ScenarioBuilder b;
  b.path("test.json")
      .region("a", 0, 0, {"g"})
      .region("b", 3, 0)
      .region("c", 3, 4, {"d"})
      .region("e", 10, 0, {"o"})
      .region("f", 20, 0, {"z"})
      .edge("a", "b", 3.0)
      .edge("a", "b", 2.5, true)  // parallel and lighter one way only
      .edge("b", "c", 4.0, true)
      .edge("c", "a", 5.0)
      .edge("b", "e", 7.0)
      .edge("c", "e", 1.0, true)
      .edge("e", "a", 2.0, true)
      .edge("e", "f", 1.0)
      .self_loop_weight(0.5)
      .group("collectors", {"a", "b", "c"}, "task", {{"c1", "a"}, {"c2", "c"}})
      .group("switches", {"e"}, "task", {{"s1", "e"}});
  return b;
}

struct Out {
  std::uint32_t to;
  double weight;
  bool operator==(const Out&) const = default;
};

std::vector<Out> out_of(const build::Fts& fts, std::uint32_t r) {
  std::vector<Out> v;
  for (const auto& e : fts.out[r]) v.push_back({e.to, e.weight});
  return v;
}

std::string error_of(const scenario::Scenario& s, std::size_t group,
                     const std::vector<std::string>& props) {
  try {
    (void)build::build_fts(s, group, props);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("FTS is the induced subgraph with both directions of undirected edges") {
  const auto s = two_groups().build();
  const build::Fts fts = build::build_fts(s, 0, std::vector<std::string>{"g", "d", "o"});
  REQUIRE(fts.region_count() == 3);
  CHECK(fts.regions == std::vector<scenario::RegionId>{0, 1, 2});
  // a→b keeps the lighter parallel edge; b→a only has the undirected one; b→c is directed.
  CHECK(out_of(fts, 0) == std::vector<Out>{{0, 0.5}, {1, 2.5}, {2, 5.0}});
  CHECK(out_of(fts, 1) == std::vector<Out>{{0, 3.0}, {1, 0.5}, {2, 4.0}});
  CHECK(out_of(fts, 2) == std::vector<Out>{{0, 5.0}, {2, 0.5}});
  CHECK(fts.edge_count() == 8);
  CHECK(fts.initial == std::vector<std::uint32_t>{0, 2});
  CHECK(fts.context == "test.json: group 'collectors'");
}

TEST_CASE("every FTS region has exactly one waiting self-loop of run.self_loop_weight") {
  for (double w : {0.0, 0.5, 2.0}) {
    auto s = two_groups().self_loop_weight(w).build();
    for (std::size_t g = 0; g < 2; ++g) {
      const build::Fts fts = build::build_fts(s, g, std::vector<std::string>{"o"});
      for (std::uint32_t r = 0; r < fts.region_count(); ++r) {
        int loops = 0;
        for (const auto& e : fts.out[r])
          if (e.to == r) {
            ++loops;
            CHECK(e.weight == w);
          }
        CHECK(loops == 1);
      }
    }
  }
}

TEST_CASE("input self-loops are replaced by the waiting loop") {
  auto b = two_groups();
  b.edge("b", "b", 9.0);
  const build::Fts fts = build::build_fts(b.build(), 0, std::vector<std::string>{"g"});
  CHECK(out_of(fts, 1) == std::vector<Out>{{0, 3.0}, {1, 0.5}, {2, 4.0}});
}

TEST_CASE("border edges lead from the partial workspace to regions outside it") {
  const auto s = two_groups().build();
  const build::Fts collectors = build::build_fts(s, 0, std::vector<std::string>{"g"});
  REQUIRE(collectors.border.size() == 2);
  CHECK(collectors.border[0].from == 1);  // b → e
  CHECK(collectors.border[0].to_global == 3);
  CHECK(collectors.border[0].weight == 7.0);
  CHECK(collectors.border[1].from == 2);  // c → e
  CHECK(collectors.border[1].to_global == 3);
  CHECK(collectors.border[1].weight == 1.0);

  const build::Fts switches = build::build_fts(s, 1, std::vector<std::string>{"o"});
  // e → a (directed), e → b (undirected), e → f (undirected); not c → e (directed the other way).
  REQUIRE(switches.border.size() == 3);
  CHECK(switches.border[0].to_global == 0);
  CHECK(switches.border[0].weight == 2.0);
  CHECK(switches.border[1].to_global == 1);
  CHECK(switches.border[2].to_global == 4);
  CHECK(switches.out[0].size() == 1);  // only its waiting loop
}

TEST_CASE("labels are PropSets over the task's propositions, in their order") {
  const auto s = two_groups().build();
  const build::Fts fts = build::build_fts(s, 0, std::vector<std::string>{"o", "d", "g"});
  CHECK(fts.labels == std::vector<PropSet>{0b100, 0b000, 0b010});
}

TEST_CASE("local and remote propositions follow docs/design.md §3.3") {
  const auto s = two_groups().build();
  const build::Fts collectors = build::build_fts(s, 0, std::vector<std::string>{"g", "d", "o"});
  CHECK(collectors.local == 0b011);
  CHECK(collectors.remote == 0b100);
  const build::Fts switches = build::build_fts(s, 1, std::vector<std::string>{"g", "o", "d"});
  CHECK(switches.local == 0b010);
  CHECK(switches.remote == 0b101);
}

TEST_CASE("a proposition that labels no reachable region is a user error naming it") {
  const auto s = two_groups().build();
  const std::string nowhere = error_of(s, 0, {"g", "zz"});
  CHECK(nowhere.find("test.json: /groups/0/task") != std::string::npos);
  CHECK(nowhere.find("'zz'") != std::string::npos);
  CHECK(nowhere.find("no region of the workspace") != std::string::npos);
  const std::string unowned = error_of(s, 1, {"z"});
  CHECK(unowned.find("/groups/1/task") != std::string::npos);
  CHECK(unowned.find("'z'") != std::string::npos);
  CHECK(unowned.find("only regions outside every group's partial workspace") != std::string::npos);
}

TEST_CASE("other malformed inputs are user errors with a JSON path") {
  SUBCASE("more than 64 propositions") {
    std::vector<std::string> props;
    for (int i = 0; i < 65; ++i) props.push_back("g");
    CHECK(error_of(two_groups().build(), 0, props).find("65 propositions") != std::string::npos);
  }
  SUBCASE("an agent starting outside its partial workspace") {
    auto b = two_groups();
    b.group("strays", {"a"}, "task", {{"x1", "b"}});
    const std::string e = error_of(b.build(), 2, {"g"});
    CHECK(e.find("/groups/2/agents/0/start") != std::string::npos);
    CHECK(e.find("'x1'") != std::string::npos);
  }
  SUBCASE("a negative weight") {
    auto b = two_groups();
    b.edge("a", "c", -1.0);
    CHECK(error_of(b.build(), 0, {"g"}).find("/workspace/edges/8") != std::string::npos);
  }
  SUBCASE("a negative self-loop weight") {
    CHECK(error_of(two_groups().self_loop_weight(-1).build(), 0, {"g"})
              .find("/run/self_loop_weight") != std::string::npos);
  }
}
