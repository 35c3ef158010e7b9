// MovingAI .map grid maps (the format of the multi-agent path-finding benchmarks) and their
// import as a workspace: one region per free cell, 4- or 8-connected (docs/design.md §3.1).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "host/scenario/scenario.h"

namespace couplet::scenario {

// Bounds that keep a bad header from asking for gigabytes.
inline constexpr int kMaxGridSide = 4096;
inline constexpr std::size_t kMaxGridFreeCells = std::size_t{1} << 20;
static_assert(kMaxGridFreeCells <= kMaxWorkspaceRegions, "every free cell has a global region id");

struct GridMap {
  int height = 0;
  int width = 0;
  std::vector<std::string> rows;           // the map rows as written, `height` × `width`
  std::vector<std::vector<bool>> blocked;  // [row][col]: true = obstacle
  std::size_t free_cells = 0;
};

// `.`, `G` and `S` are free; `@`, `O`, `T` and `W` are blocked.
[[nodiscard]] bool is_free_map_char(char c);
[[nodiscard]] bool is_map_char(char c);

// Parses the text of a .map file. Throws UserError "file:line:column: what was expected".
[[nodiscard]] GridMap parse_grid_map(std::string_view text, const std::string& path_for_messages);
[[nodiscard]] GridMap read_grid_map(const std::string& path);

// "r<row>c<col>", the region id of a grid cell.
[[nodiscard]] std::string grid_region_id(int row, int col);

// Replaces the workspace's regions and edges with the map's free cells and their neighbours.
// With 8-connectivity a diagonal step exists only when both orthogonal cells it passes are free,
// so no path cuts a blocked corner; it weighs √2 · cell_size.
void grid_to_workspace(const GridMap& map, int connectivity, double cell_size, Workspace& ws);

}  // namespace couplet::scenario
