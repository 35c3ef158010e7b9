#include "host/scenario/ros_map.h"

#include <cmath>
#include <filesystem>

#include "host/scenario/yaml_text.h"
#include "host/util/error.h"

namespace couplet::scenario {

namespace {

namespace fs = std::filesystem;

double threshold(const YamlFile& f, const YAML::Node& v, const std::string& key) {
  const double d = f.number(v, key);
  if (d < 0.0 || d > 1.0) {
    f.fail(v, "expected '" + key + "' between 0 and 1, got " + describe_yaml(v));
  }
  return d;
}

}  // namespace

RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& path) {
  const YamlFile f(text, path);
  const YAML::Node& root = f.root();
  f.mapping(root, "a ROS map",
            {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"},
            {"mode"});
  RosMapInfo info;
  const std::string image = f.string(root["image"], "image");
  if (image.empty()) f.fail(root["image"], "expected the image file name for 'image'");
  const fs::path rel(image);
  const std::string dir = fs::path(path).parent_path().string();
  info.image = rel.is_absolute() || dir.empty() ? image : (fs::path(dir) / rel).string();
  info.image_where = yaml_where(path, root["image"]);

  const YAML::Node res = root["resolution"];
  info.resolution = f.number(res, "resolution");
  if (!(info.resolution > 0.0) || info.resolution > 1e3)
    f.fail(res, "expected a resolution > 0 and <= 1000 m per pixel, got " + describe_yaml(res));

  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3)
    f.fail(origin, "expected 'origin' as [x, y, yaw] (3 numbers), got " + describe_yaml(origin));
  info.origin_x = f.number(origin[0], "origin");
  info.origin_y = f.number(origin[1], "origin");
  if (std::abs(info.origin_x) > 1e9 || std::abs(info.origin_y) > 1e9)
    f.fail(origin, "expected an origin within 1e9 m of 0");
  if (f.number(origin[2], "origin") != 0.0)
    f.fail(origin[2], "expected yaw 0 in 'origin' (rotated maps are not supported), got " +
                          describe_yaml(origin[2]));

  info.negate = f.flag(root["negate"], "negate");
  info.occupied_thresh = threshold(f, root["occupied_thresh"], "occupied_thresh");
  info.free_thresh = threshold(f, root["free_thresh"], "free_thresh");
  if (!(info.free_thresh < info.occupied_thresh)) {
    f.fail(root["free_thresh"], "expected 'free_thresh' below 'occupied_thresh' (" +
                                    describe_yaml(root["occupied_thresh"]) + "), got " +
                                    describe_yaml(root["free_thresh"]));
  }
  if (const YAML::Node mode = root["mode"]) {
    const std::string m = f.string(mode, "mode");
    if (m == "trinary") {
      info.mode = RosMapMode::kTrinary;
    } else if (m == "scale") {
      info.mode = RosMapMode::kScale;
    } else if (m == "raw") {
      info.mode = RosMapMode::kRaw;
    } else {
      f.fail(mode, "expected 'mode' trinary, scale or raw, got " + describe_yaml(mode));
    }
  }
  return info;
}

MapImage read_ros_map_image(const RosMapInfo& info) {
  try {
    return read_map_image(info.image);
  } catch (const UserError& e) {
    const std::string what = e.what();
    if (what.rfind("cannot read", 0) == 0 || what.rfind("map image", 0) == 0)
      throw UserError(info.image_where + ": " + what);
    throw;
  }
}

bool is_free_pixel(const MapImage& image, int row, int col, const RosMapInfo& info) {
  const std::uint8_t* p = image.pixel(row, col);
  const int colours = image.has_alpha() ? image.channels - 1 : image.channels;
  const bool alpha_in = info.mode == RosMapMode::kTrinary && image.has_alpha();
  double sum = 0.0;
  for (int k = 0; k < colours; ++k) sum += p[k];
  if (alpha_in) sum += p[image.channels - 1];
  const double grey = sum / (colours + (alpha_in ? 1 : 0));
  if (info.mode == RosMapMode::kRaw) {
    const double percent = std::round(grey);
    return percent <= 100.0 && percent / 100.0 < info.free_thresh;
  }
  if (info.mode == RosMapMode::kScale && image.has_alpha() && p[image.channels - 1] != 255)
    return false;
  const double shade = grey / 255.0;
  const double occupancy = info.negate ? shade : 1.0 - shade;
  return occupancy < info.free_thresh;
}

std::optional<int> pixels_per_cell(double resolution, double cell_size) {
  const double k = std::round(cell_size / resolution);
  if (k < 1.0 || k > kMaxImageSide) return std::nullopt;
  if (std::abs(k * resolution - cell_size) > 1e-6 * cell_size) return std::nullopt;
  return static_cast<int>(k);
}

GridMap ros_region_grid(const MapImage& image, const RosMapInfo& info, int k,
                        double free_fraction) {
  GridMap grid;
  grid.height = (image.height + k - 1) / k;
  grid.width = (image.width + k - 1) / k;
  const auto per_cell = static_cast<double>(k) * static_cast<double>(k);
  const auto need = static_cast<long>(std::ceil(free_fraction * per_cell - 1e-9));
  // Free pixels per cell, counted in one pass over the image.
  std::vector<long> free(
      static_cast<std::size_t>(grid.height) * static_cast<std::size_t>(grid.width), 0);
  for (int py = 0; py < image.height; ++py) {
    const int r = (image.height - 1 - py) / k;  // image row 0 is the top
    for (int px = 0; px < image.width; ++px) {
      if (!is_free_pixel(image, py, px, info)) continue;
      ++free[static_cast<std::size_t>(r) * static_cast<std::size_t>(grid.width) +
             static_cast<std::size_t>(px / k)];
    }
  }
  grid.rows.assign(static_cast<std::size_t>(grid.height),
                   std::string(static_cast<std::size_t>(grid.width), '@'));
  grid.blocked.assign(static_cast<std::size_t>(grid.height),
                      std::vector<bool>(static_cast<std::size_t>(grid.width), true));
  for (std::size_t r = 0; r < grid.rows.size(); ++r) {
    for (std::size_t c = 0; c < grid.rows[r].size(); ++c) {
      if (free[r * static_cast<std::size_t>(grid.width) + c] < need) continue;
      grid.rows[r][c] = '.';
      grid.blocked[r][c] = false;
      ++grid.free_cells;
    }
  }
  return grid;
}

}  // namespace couplet::scenario
