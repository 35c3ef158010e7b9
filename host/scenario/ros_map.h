// ROS map_server maps (a YAML file naming a PGM or PNG occupancy image) and their import as a
// region grid in the map's frame: a region is free when enough of its pixels are free.
#pragma once

#include <optional>
#include <string>

#include "host/scenario/grid_map.h"
#include "host/scenario/map_image.h"

namespace couplet::scenario {

enum class RosMapMode { kTrinary, kScale, kRaw };

// The map's YAML, as map_server reads it.
struct RosMapInfo {
  std::string image;        // resolved against the YAML file's directory
  std::string image_where;  // "file:line:column" of the image key, for messages
  double resolution = 0.0;  // metres per pixel
  double origin_x = 0.0;    // metres: the map frame position of the image's lower-left corner
  double origin_y = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  RosMapMode mode = RosMapMode::kTrinary;
};

// Parses the YAML text. Throws UserError "file:line:column: what was expected".
[[nodiscard]] RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& path);

// Reads the map's image; a file that cannot be read is an error at the YAML's image key.
[[nodiscard]] MapImage read_ros_map_image(const RosMapInfo& info);

// Whether the pixel at image row `row` (0 = top), column `col` is free, by map_server's rules:
// the mean of the colour channels (with alpha in trinary mode) is the shade; occupancy is
// 1 − shade (shade when negated) and free below free_thresh; in scale mode a transparent pixel is
// unknown; in raw mode the grey value is the occupancy in percent.
[[nodiscard]] bool is_free_pixel(const MapImage& image, int row, int col, const RosMapInfo& info);

// Pixels along a cell's side when `cell_size` is a whole multiple of `resolution`.
[[nodiscard]] std::optional<int> pixels_per_cell(double resolution, double cell_size);

// The region grid of a map: square cells of `k` × `k` pixels, row 0 at the bottom of the image
// (the map frame's y grows with the row); a cell is free when at least `free_fraction` of its
// pixels are free (pixels beyond the image's top and right edges count as not free).
[[nodiscard]] GridMap ros_region_grid(const MapImage& image, const RosMapInfo& info, int k,
                                      double free_fraction);

}  // namespace couplet::scenario
