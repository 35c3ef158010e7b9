// Partial workspace sizes and connectivity, task propositions and bordering between groups.
#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

#include "host/scenario/analysis.h"
#include "host/scenario/loader.h"

using namespace couplet::scenario;

namespace {

Scenario small() {
  return load_scenario(std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario/small.json");
}

std::vector<std::string> ids(const Scenario& s, const std::vector<RegionId>& rs) {
  std::vector<std::string> out;
  for (auto r : rs) out.push_back(s.workspace.regions[r].id);
  return out;
}

}  // namespace

TEST_CASE("partial workspace size counts induced edges only") {
  const Scenario s = small();
  const auto c = partial_workspace_size(s.workspace, s.groups[0]);
  CHECK(c.regions == 3);
  CHECK(c.edges == 3);
  const auto h = partial_workspace_size(s.workspace, s.groups[1]);
  CHECK(h.regions == 4);
  CHECK(h.edges == 3);  // c-d, e-f, f->d; b-e leaves the workspace
}

TEST_CASE("unreachable regions treat directed edges as undirected") {
  const Scenario s = small();
  CHECK(unreachable_regions(s.workspace, s.groups[0]).empty());
  CHECK(unreachable_regions(s.workspace, s.groups[1]).empty());
  // Without c-d and e-f, only the directed f->d ties {e, f} to d.
  Workspace ws = s.workspace;
  const RegionId d = *ws.find("d");
  std::erase_if(ws.edges, [&](const Edge& e) { return e.to == d && !e.directed; });
  CHECK(unreachable_regions(ws, s.groups[1]) == std::vector<RegionId>{*ws.find("c")});
  CHECK(ids(s, unreachable_regions(ws, s.groups[1].regions, *ws.find("c"))) ==
        std::vector<std::string>{"d", "e", "f"});
}

TEST_CASE("bordering finds the edge-joined pairs and the shared regions") {
  const Scenario s = small();
  const auto b = bordering(s);
  REQUIRE(b.size() == 1);
  CHECK(b[0].a == 0);
  CHECK(b[0].b == 1);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (auto [u, v] : b[0].pairs) {
    pairs.emplace_back(s.workspace.regions[u].id, s.workspace.regions[v].id);
  }
  CHECK(pairs == std::vector<std::pair<std::string, std::string>>{
                     {"a", "c"}, {"b", "c"}, {"b", "e"}, {"c", "d"}});
  CHECK(ids(s, b[0].shared) == std::vector<std::string>{"c"});
}

TEST_CASE("bordering lists every pair of groups, in order, also those that do not meet") {
  Scenario s = small();
  Group far = s.groups[1];
  far.name = "far";
  far.regions = {*s.workspace.find("f")};
  far.agents = {{"z1", *s.workspace.find("f")}};
  s.groups.push_back(far);
  const auto b = bordering(s);
  REQUIRE(b.size() == 3);
  CHECK((b[0].a == 0 && b[0].b == 1));
  CHECK((b[1].a == 0 && b[1].b == 2));
  CHECK((b[2].a == 1 && b[2].b == 2));
  CHECK(b[1].pairs.empty());
  CHECK(b[1].shared.empty());
  // helpers {c, d, e, f} and far {f}: e-f joins them, and f->d; f is shared.
  std::vector<std::pair<std::string, std::string>> pairs;
  for (auto [u, v] : b[2].pairs) {
    pairs.emplace_back(s.workspace.regions[u].id, s.workspace.regions[v].id);
  }
  CHECK(pairs == std::vector<std::pair<std::string, std::string>>{{"d", "f"}, {"e", "f"}});
  CHECK(ids(s, b[2].shared) == std::vector<std::string>{"f"});
}
