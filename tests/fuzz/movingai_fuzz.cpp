// libFuzzer harness for the MovingAI map reader (parse_grid_map) and the import of a map as a
// workspace. Bad input must be a UserError; anything else thrown escapes and libFuzzer reports
// it. An accepted map must be the rectangle its header announces, within the size bounds, with
// the free cells counted right; its workspace has one region per free cell and edges only
// between free neighbours.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "host/scenario/grid_map.h"
#include "host/scenario/scenario.h"
#include "host/util/error.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::scenario;
using couplet::fuzz::require;

namespace {

void check(const GridMap& m) {
  require(m.height >= 1 && m.height <= kMaxGridSide && m.width >= 1 && m.width <= kMaxGridSide);
  require(m.rows.size() == static_cast<std::size_t>(m.height));
  require(m.blocked.size() == static_cast<std::size_t>(m.height));
  std::size_t free = 0;
  for (int r = 0; r < m.height; ++r) {
    const std::string& row = m.rows[static_cast<std::size_t>(r)];
    const auto& blocked = m.blocked[static_cast<std::size_t>(r)];
    require(row.size() == static_cast<std::size_t>(m.width) && blocked.size() == row.size());
    for (std::size_t c = 0; c < row.size(); ++c) {
      require(is_map_char(row[c]) && blocked[c] == !is_free_map_char(row[c]));
      free += blocked[c] ? 0 : 1;
    }
  }
  require(free == m.free_cells && free <= kMaxGridFreeCells);
}

void check_workspace(const GridMap& m, int connectivity) {
  Workspace ws;
  grid_to_workspace(m, connectivity, 1.0, ws);
  require(ws.regions.size() == m.free_cells && ws.cells.size() == m.free_cells);
  for (const Edge& e : ws.edges) {
    require(e.from < ws.regions.size() && e.to < ws.regions.size() && e.from != e.to);
    const Workspace::Cell a = ws.cells[e.from];
    const Workspace::Cell b = ws.cells[e.to];
    const int dr = a.row - b.row;
    const int dc = a.col - b.col;
    require(dr >= -1 && dr <= 1 && dc >= -1 && dc <= 1);
    require(connectivity == 8 || dr == 0 || dc == 0);
  }
  for (std::size_t r = 0; r < ws.regions.size(); ++r)
    require(ws.regions[r].id == grid_region_id(ws.cells[r].row, ws.cells[r].col));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  GridMap m;
  try {
    m = parse_grid_map(text, "fuzz.map");
  } catch (const UserError&) {
    return 0;
  }
  check(m);
  check_workspace(m, size % 2 == 0 ? 4 : 8);
  return 0;
}
