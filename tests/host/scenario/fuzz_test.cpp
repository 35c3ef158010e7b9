// Robustness: random mutations of valid inputs either load or fail with a UserError, never with
// another exception or a crash (run under COUPLET_SANITIZE to catch memory errors as well).
#include <doctest/doctest.h>

#include <exception>
#include <random>
#include <string>

#include "host/scenario/analysis.h"
#include "host/scenario/grid_map.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "tests/support/process.h"

using namespace couplet::scenario;

namespace {

const std::string kDir = std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario";

// One random edit: flip a byte, overwrite with a JSON-significant character, truncate, delete a
// range or duplicate a range.
std::string mutate(std::string s, std::mt19937& rng) {
  static const std::string kSignificant = "{}[]\",:-+.eE0123456789 \\/\nabtrufnl\x80\xff";
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n)(rng); };
  const int edits = 1 + static_cast<int>(pick(3));
  for (int k = 0; k < edits && !s.empty(); ++k) {
    const std::size_t i = pick(s.size() - 1);
    switch (pick(4)) {
      case 0:
        s[i] = static_cast<char>(s[i] ^ (1 << pick(7)));
        break;
      case 1:
        s[i] = kSignificant[pick(kSignificant.size() - 1)];
        break;
      case 2:
        s.resize(i);
        break;
      case 3:
        s.erase(i, pick(20));
        break;
      default:
        s.insert(i, s.substr(i, pick(40)));
        break;
    }
  }
  return s;
}

struct Outcome {
  int loaded = 0;
  int refused = 0;
};

void try_scenario(const std::string& text, Outcome& o) {
  try {
    const Scenario s = load_scenario_from_string(text, "fuzz.json", kDir);
    // What check computes must hold up on whatever loaded.
    for (const auto& g : s.groups) {
      (void)partial_workspace_size(s.workspace, g);
      (void)unreachable_regions(s.workspace, g);
    }
    (void)bordering(s);
    ++o.loaded;
  } catch (const couplet::UserError& e) {
    CHECK(std::string(e.what()).find("fuzz.json") != std::string::npos);
    ++o.refused;
  } catch (const std::exception& e) {
    FAIL("unexpected exception " << e.what() << " for input:\n" << text);
  }
}

}  // namespace

TEST_CASE("mutated explicit scenarios load or fail with a UserError") {
  const std::string base = couplet::testing::read_file(kDir + "/small.json");
  REQUIRE(!base.empty());
  std::mt19937 rng(20240501);
  Outcome o;
  for (int i = 0; i < 600; ++i) try_scenario(mutate(base, rng), o);
  CHECK(o.refused > 300);  // most edits break something
  CHECK(o.loaded > 0);     // and some (inside strings, numbers) do not
}

TEST_CASE("mutated grid scenarios load or fail with a UserError") {
  const std::string base = couplet::testing::read_file(kDir + "/grid.json");
  std::mt19937 rng(7);
  Outcome o;
  for (int i = 0; i < 300; ++i) try_scenario(mutate(base, rng), o);
  CHECK(o.refused > 100);
}

TEST_CASE("mutated maps parse or fail with a UserError naming the map") {
  const std::string base = couplet::testing::read_file(kDir + "/maps/small.map");
  std::mt19937 rng(99);
  int parsed = 0;
  int refused = 0;
  for (int i = 0; i < 600; ++i) {
    const std::string text = mutate(base, rng);
    try {
      const GridMap m = parse_grid_map(text, "fuzz.map");
      Workspace ws;
      grid_to_workspace(m, 8, 1.0, ws);
      CHECK(ws.regions.size() == m.free_cells);
      ++parsed;
    } catch (const couplet::UserError& e) {
      CHECK(std::string(e.what()).rfind("fuzz.map:", 0) == 0);
      ++refused;
    } catch (const std::exception& e) {
      FAIL("unexpected exception " << e.what() << " for map:\n" << text);
    }
  }
  CHECK(refused > 300);
  CHECK(parsed > 0);
}
