// The loader's counts against their capacities: the groups of one scenario (kMaxScenarioGroups)
// and the free cells of a grid map (kMaxGridFreeCells, within kMaxWorkspaceRegions), one at the
// limit and one above it; and region ids past 16 bits for a grid with more than 65536 cells.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "host/scenario/grid_map.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "shared/core/capacity.h"
#include "shared/core/region_id.h"

using namespace couplet;
using namespace couplet::scenario;

namespace {

std::string error_of(const std::string& text, const std::string& dir = ".") {
  try {
    (void)load_scenario_from_string(text, "t.json", dir);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string with_groups(std::size_t n) {
  std::string groups;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    groups += (i ? ", " : "") + std::string(R"({"name": "g)") + k +
              R"(", "workspace": [{"all": true}], "task": "[]<> a", "agents": [{"id": "x)" + k +
              R"(", "start": "a"}]})";
  }
  return R"({"name": "t", "workspace": {"regions": [{"id": "a", "pos": [0, 0], "labels": ["a"]}]},
             "groups": [)" +
         groups + "]}";
}

// A directory holding an all-free `rows` x `cols` map "m.map".
std::string map_dir(const std::string& name, int rows, int cols) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-counts-test-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::create_directories(dir);
  std::ofstream map(dir / "m.map");
  map << "type octile\nheight " << rows << "\nwidth " << cols << "\nmap\n";
  for (int r = 0; r < rows; ++r) map << std::string(static_cast<std::size_t>(cols), '.') << "\n";
  return dir.string();
}

std::string grid_scenario(const std::string& start) {
  return R"({"name": "t", "workspace": {"map": "m.map", "connectivity": 4, "cell_size": 1.0,
             "labels": [{"cell": [0, 0], "labels": ["a"]}]},
             "groups": [{"name": "g", "workspace": [{"rect": [0, 0, 2, 1]}], "task": "[]<> a",
                         "agents": [{"id": "x", "start": ")" +
         start + R"("}]}]})";
}

}  // namespace

TEST_CASE("kMaxScenarioGroups groups load; one more is refused") {
  CHECK(error_of(with_groups(kMaxScenarioGroups)) == "");
  const std::string over = error_of(with_groups(kMaxScenarioGroups + 1));
  CHECK(over.find("/groups: too many groups: 65 (at most 64)") != std::string::npos);
}

TEST_CASE("a grid of more than 65536 cells gives region ids past 16 bits") {
  const std::string dir = map_dir("wide", 17, 4096);
  const Scenario s = load_scenario_from_string(grid_scenario("r0c1"), "t.json", dir);
  REQUIRE(s.workspace.regions.size() == 17u * 4096u);
  const std::optional<RegionId> id = s.workspace.find("r16c4");
  REQUIRE(id.has_value());
  CHECK(*id == 16u * 4096u + 4u);
  CHECK(s.workspace.regions[*id].id == "r16c4");
  std::filesystem::remove_all(dir);
}

TEST_CASE("kMaxGridFreeCells free cells load; a map with one row more is refused") {
  static_assert(kMaxGridFreeCells <= kMaxWorkspaceRegions);
  const int rows = static_cast<int>(kMaxGridFreeCells / kMaxGridSide);  // 256 full rows
  const std::string at = map_dir("at", rows, kMaxGridSide);
  const Scenario s = load_scenario_from_string(grid_scenario("r0c1"), "t.json", at);
  CHECK(s.workspace.regions.size() == kMaxGridFreeCells);
  std::filesystem::remove_all(at);
  const std::string over = map_dir("over", rows + 1, kMaxGridSide);
  CHECK(error_of(grid_scenario("r0c1"), over).find("more than 1048576 free cells") !=
        std::string::npos);
  std::filesystem::remove_all(over);
}
