// ROS map_server maps: the YAML's keys, map_server's pixel rules, the region grid in the map's
// frame, and the errors of malformed maps (each message exact).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "host/scenario/grid_map.h"
#include "host/scenario/input_file.h"
#include "host/scenario/loader.h"
#include "host/scenario/map_image.h"
#include "host/scenario/ros_map.h"
#include "host/util/error.h"
#include "tests/host/scenario/load_text.h"

using namespace couplet::scenario;
using couplet::scenario::testing::data_dir;
using couplet::scenario::testing::error_of;
using couplet::scenario::testing::load_text;

namespace {

std::string maps() {
  return data_dir() + "/maps/";
}

std::string ros_scenario(const std::string& map, const std::string& extra) {
  return R"({"name": "t", "workspace": {"map": "maps/)" + map + R"(")" + extra +
         R"(}, "groups": [{"name": "g", "workspace": [{"all": true}], "task": "[]<> a",
             "agents": [{"id": "x", "start": "r0c0"}]}]})";
}

std::string yaml_error(const std::string& text) {
  try {
    (void)parse_ros_map_yaml(text, "m.yaml");
  } catch (const couplet::UserError& e) {
    return e.what();
  }
  return "";
}

const std::string kKeys =
    "image: m.pgm\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

MapImage grey(int w, int h, std::initializer_list<int> values) {
  std::string pgm = "P2\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int v : values) pgm += std::to_string(v) + " ";
  return parse_pgm(pgm, "g.pgm");
}

}  // namespace

TEST_CASE("a map YAML with every key reads as map_server reads it") {
  const RosMapInfo info = parse_ros_map_yaml(kKeys + "mode: scale\n", "dir/m.yaml");
  CHECK(info.image == "dir/m.pgm");
  CHECK(info.image_where == "dir/m.yaml:1:8");
  CHECK(info.resolution == 0.05);
  CHECK(info.origin_x == 1.0);
  CHECK(info.origin_y == 2.0);
  CHECK(!info.negate);
  CHECK(info.occupied_thresh == 0.65);
  CHECK(info.free_thresh == 0.196);
  CHECK(info.mode == RosMapMode::kScale);
  CHECK(parse_ros_map_yaml(kKeys, "m.yaml").mode == RosMapMode::kTrinary);
  CHECK(parse_ros_map_yaml("image: /abs/m.png\n" + kKeys.substr(13), "d/m.yaml").image ==
        "/abs/m.png");
}

TEST_CASE("malformed map YAML is an error at its line and column") {
  CHECK(yaml_error(kKeys + "mode: ternary\n") ==
        "m.yaml:7:7: expected 'mode' trinary, scale or raw, got 'ternary'");
  CHECK(yaml_error(kKeys + "modes: raw\n") ==
        "m.yaml:7:1: unknown key 'modes' in a ROS map (expected one of: image, resolution, "
        "origin, negate, occupied_thresh, free_thresh, mode)");
  CHECK(yaml_error("image: m.pgm\n") ==
        "m.yaml:1:1: missing required key 'resolution' in a ROS map");
  CHECK(yaml_error("image: [m.pgm\n") ==
        "m.yaml:2:1: YAML syntax error: end of sequence flow not found");
  std::string bad = kKeys;
  bad.replace(bad.find("0.05"), 4, "fine");
  CHECK(yaml_error(bad) == "m.yaml:2:13: expected a number for 'resolution', got 'fine'");
  bad = kKeys;
  bad.replace(bad.find("0.0]"), 3, "0.5");
  CHECK(yaml_error(bad) ==
        "m.yaml:3:20: expected yaw 0 in 'origin' (rotated maps are not supported), got '0.5'");
  bad = kKeys;
  bad.replace(bad.find("negate: 0"), 9, "negate: 2");
  CHECK(yaml_error(bad) == "m.yaml:4:9: expected true or false (or 1 or 0) for 'negate', got '2'");
  bad = kKeys;
  bad.replace(bad.find("0.65"), 4, "1.5");
  CHECK(yaml_error(bad) == "m.yaml:5:18: expected 'occupied_thresh' between 0 and 1, got '1.5'");
}

TEST_CASE("pixels are free by map_server's rules in each mode") {
  RosMapInfo info;  // trinary, 0.65 / 0.196
  const MapImage g = grey(4, 1, {254, 205, 0, 100});
  CHECK(is_free_pixel(g, 0, 0, info));
  CHECK(!is_free_pixel(g, 0, 1, info));  // occupancy 0.196: unknown, not free
  CHECK(!is_free_pixel(g, 0, 2, info));
  info.negate = true;  // black is free
  CHECK(!is_free_pixel(g, 0, 0, info));
  CHECK(is_free_pixel(g, 0, 2, info));
  info = {};
  info.mode = RosMapMode::kRaw;          // the grey value is the occupancy in percent
  CHECK(!is_free_pixel(g, 0, 0, info));  // 254: unknown
  CHECK(is_free_pixel(g, 0, 2, info));
  CHECK(!is_free_pixel(g, 0, 3, info));  // 100 % occupied
  MapImage rgba;
  rgba.width = 2;
  rgba.height = 1;
  rgba.channels = 4;
  rgba.data = {255, 255, 255, 128, 255, 255, 255, 255};
  info = {};
  info.mode = RosMapMode::kScale;  // a transparent pixel is unknown
  CHECK(!is_free_pixel(rgba, 0, 0, info));
  CHECK(is_free_pixel(rgba, 0, 1, info));
  info.mode = RosMapMode::kTrinary;  // alpha joins the mean: (3·255 + 128) / 4 is still light
  CHECK(is_free_pixel(rgba, 0, 0, info));
}

TEST_CASE("plain and binary PGM read alike; 16-bit samples scale to 8 bits") {
  const MapImage a = parse_pgm("P2\n# a comment\n2 1\n15\n0 15\n", "a.pgm");
  CHECK(a.data == std::vector<std::uint8_t>{0, 255});
  const MapImage b =
      parse_pgm(std::string("P5 2 1 65535\n") + '\xff' + '\xff' + '\x00' + '\x00', "b.pgm");
  CHECK(b.data == std::vector<std::uint8_t>{255, 0});
  auto err = [](const std::string& bytes) {
    try {
      (void)parse_pgm(bytes, "p.pgm");
    } catch (const couplet::UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(err("P6\n1 1\n255\n") == "p.pgm: expected a PGM image (magic number P5 or P2)");
  CHECK(err("P2\n2 2\n255\n1 2 3") == "p.pgm: expected 4 pixels, found 3 before the end of file");
  CHECK(err("P2\n0 2\n255\n") == "p.pgm: expected a positive width in the PGM header, got 0");
  CHECK(err("P2\n1 1\n255\n300") == "p.pgm: the pixel 0 is above 255");
}

TEST_CASE("the ROS map becomes regions in the map's frame, row 0 at the image's bottom") {
  const Scenario s = load_text(ros_scenario("ros_small.yaml", R"(, "cell_size": 1.0)"));
  const Workspace& ws = s.workspace;
  CHECK(ws.grid_width == 4);
  CHECK(ws.grid_height == 3);
  CHECK(ws.grid_origin == Eigen::Vector2d(-2.0, -1.0));
  CHECK(ws.regions.size() == 9);
  CHECK(ws.map_path == data_dir() + "/maps/ros_small.yaml");
  // Row 0 is the bottom pair of image rows, all free; the occupied block is in the upper rows.
  for (const char* id : {"r0c0", "r0c1", "r0c2", "r0c3", "r1c0", "r1c3", "r2c0", "r2c1", "r2c3"})
    CHECK_MESSAGE(ws.find(id).has_value(), id);
  CHECK(!ws.find("r1c1"));  // one unknown pixel of four
  CHECK(!ws.find("r1c2"));  // occupied
  CHECK(ws.regions[*ws.find("r0c0")].pos == Eigen::Vector2d(-1.5, -0.5));
  CHECK(ws.regions[*ws.find("r2c3")].pos == Eigen::Vector2d(1.5, 1.5));
  CHECK(ws.edges.size() == 8);
}

TEST_CASE("free_fraction admits a region with some pixels not free") {
  const Scenario s =
      load_text(ros_scenario("ros_small.yaml", R"(, "cell_size": 1.0, "free_fraction": 0.75)"));
  CHECK(s.workspace.regions.size() == 10);
  CHECK(s.workspace.find("r1c1").has_value());
  CHECK(!s.workspace.find("r1c2"));  // two of four pixels occupied
}

TEST_CASE("the PNG map (RGBA) gives the same grid as the PGM map") {
  const Scenario pgm = load_text(ros_scenario("ros_small.yaml", R"(, "cell_size": 1.0)"));
  const Scenario png = load_text(ros_scenario("ros_small_png.yaml", R"(, "cell_size": 1.0)"));
  REQUIRE(png.workspace.regions.size() == pgm.workspace.regions.size());
  for (std::size_t i = 0; i < pgm.workspace.regions.size(); ++i) {
    CHECK(png.workspace.regions[i].id == pgm.workspace.regions[i].id);
    CHECK(png.workspace.regions[i].pos == pgm.workspace.regions[i].pos);
  }
}

TEST_CASE("round trip: with one pixel per region, the free pixels are exactly the regions") {
  for (const std::string yaml : {"ros_small.yaml", "ros_small_png.yaml"}) {
    const Scenario s = load_text(ros_scenario(yaml, R"(, "cell_size": 0.5)"));
    const RosMapInfo info =
        parse_ros_map_yaml(read_input_file(maps() + yaml, "map"), maps() + yaml);
    const MapImage image = read_map_image(info.image);
    std::size_t free = 0;
    for (int py = 0; py < image.height; ++py) {
      for (int px = 0; px < image.width; ++px) {
        const int row = image.height - 1 - py;
        const auto r = s.workspace.find(grid_region_id(row, px));
        CHECK(r.has_value() == is_free_pixel(image, py, px, info));
        if (!r) continue;
        ++free;
        const Eigen::Vector2d want{info.origin_x + (px + 0.5) * info.resolution,
                                   info.origin_y + (row + 0.5) * info.resolution};
        CHECK((s.workspace.regions[*r].pos - want).norm() < 1e-12);
      }
    }
    CHECK(free == s.workspace.regions.size());
    CHECK(free == 43);  // 48 pixels, 4 occupied, 1 unknown
  }
}

TEST_CASE("a label area in metres labels the free cells whose centres it holds") {
  const Scenario s = load_text(ros_scenario(
      "ros_small.yaml",
      R"(, "cell_size": 1.0, "labels": [{"area": [0.0, 0.0, 2.0, 2.0], "labels": ["a"]}])"));
  for (const auto& r : s.workspace.regions) {
    const bool want = r.id == "r1c3" || r.id == "r2c3";
    CHECK_MESSAGE((r.labels == std::vector<std::string>{"a"}) == want, r.id);
  }
  CHECK(error_of(ros_scenario(
            "ros_small.yaml",
            R"(, "cell_size": 1.0, "labels": [{"area": [10, 10, 11, 11], "labels": ["a"]}])")) ==
        "t.json: /workspace/labels/0/area: the area holds no free cell's centre");
}

TEST_CASE("malformed ROS maps and workspaces fail with their exact messages") {
  const std::string m = maps();
  CHECK(error_of(ros_scenario("ros_missing_key.yaml", R"(, "cell_size": 1)")) ==
        m + "ros_missing_key.yaml:1:1: missing required key 'resolution' in a ROS map");
  CHECK(error_of(ros_scenario("ros_bad_threshold.yaml", R"(, "cell_size": 1)")) ==
        m + "ros_bad_threshold.yaml:6:14: expected 'free_thresh' below 'occupied_thresh' "
            "('0.65'), got '0.8'");
  CHECK(error_of(ros_scenario("ros_bad_mode.yaml", R"(, "cell_size": 1)")) ==
        m + "ros_bad_mode.yaml:2:7: expected 'mode' trinary, scale or raw, got 'ternary'");
  CHECK(error_of(ros_scenario("ros_missing_image.yaml", R"(, "cell_size": 1)")) ==
        m + "ros_missing_image.yaml:1:8: cannot read map image '" + m +
            "nope.pgm': No such file or directory");
  CHECK(error_of(ros_scenario("ros_short_image.yaml", R"(, "cell_size": 1)")) ==
        m + "ros_short.pgm: expected 48 bytes of pixels (8 x 6), found 40");
  CHECK(error_of(ros_scenario("ros_small.yaml", "")) ==
        "t.json: /workspace: missing required key 'cell_size' for a ROS map (the side of a "
        "region in metres, a whole multiple of the map's resolution)");
  CHECK(error_of(ros_scenario("ros_small.yaml", R"(, "cell_size": 0.7)")) ==
        "t.json: /workspace/cell_size: expected a cell size that is a whole multiple of the "
        "map's resolution (0.5 m), got 0.7");
  CHECK(error_of(ros_scenario("ros_small.yaml", R"(, "cell_size": 1, "free_fraction": 0)")) ==
        "t.json: /workspace/free_fraction: expected a free fraction > 0, got 0");
  CHECK(error_of(ros_scenario("ros_small.yaml", R"(, "cell_size": 1, "level": "L1")")) ==
        "t.json: /workspace/level: 'level' applies to an Open-RMF nav graph only");
  CHECK(error_of(ros_scenario("small.map", R"(, "free_fraction": 0.5)")) ==
        "t.json: /workspace/free_fraction: 'free_fraction' applies to a ROS map only");
  CHECK(error_of(ros_scenario("nope.yaml", R"(, "cell_size": 1)")) ==
        "t.json: /workspace/map: cannot read map file '" + m +
            "nope.yaml': No such file or directory");
}
