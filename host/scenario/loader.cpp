#include "host/scenario/loader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/automata/hoa.h"
#include "host/scenario/analysis.h"
#include "host/scenario/grid_map.h"
#include "host/scenario/input_file.h"
#include "host/scenario/json_text.h"
#include "host/scenario/key_set.h"
#include "host/scenario/rmf_graph.h"
#include "host/scenario/ros_map.h"
#include "host/scenario/yaml_text.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::scenario {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr std::size_t kMaxListedRegions = 10;  // in warnings about unreachable regions
// Work bounds against inputs built to be slow: point-in-rectangle tests for rectangle selectors,
// labels a grid rectangle may hand out in all.
constexpr std::size_t kMaxRectTests = std::size_t{1} << 28;
constexpr std::size_t kMaxLabelAssignments = std::size_t{1} << 22;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A short rendering of a JSON value for "got …" in messages.
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      return "string " + json(s).dump(-1, ' ', false, json::error_handler_t::replace);
    }
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "number " + v.dump();
  }
}

// A name from the input as a message shows it: control characters escaped (the message stays one
// line), long names cut at a character boundary.
std::string printable(const std::string& s, std::size_t max_bytes) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  for (; i < s.size() && i < max_bytes; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < s.size()) {
    // Drop a UTF-8 sequence the cut left incomplete.
    std::size_t lead = out.size();
    while (lead > 0 && (static_cast<unsigned char>(out[lead - 1]) & 0xC0) == 0x80) --lead;
    if (lead > 0) {
      const auto c = static_cast<unsigned char>(out[lead - 1]);
      const std::size_t need = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
      if (out.size() - (lead - 1) < need) out.resize(lead - 1);
    }
    out += "...";
  }
  return out;
}

std::string quote(const std::string& s) {
  return "'" + printable(s, 60) + "'";
}

bool is_group_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool is_proposition(const std::string& s) {
  if (s.empty()) return false;
  if (!((s[0] >= 'a' && s[0] <= 'z') || s[0] == '_')) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return s != "true" && s != "false";  // LTL constants
}

bool is_color(const std::string& s) {
  if (s.size() != 7 || s[0] != '#') return false;
  for (std::size_t i = 1; i < 7; ++i) {
    const char c = s[i];
    const bool hex = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
    if (!hex) return false;
  }
  return true;
}

void add_unique(std::vector<std::string>& to, const std::string& s) {
  if (std::find(to.begin(), to.end(), s) == to.end()) to.push_back(s);
}

class Loader {
 public:
  Loader(std::string file, std::string base_dir)
      : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  Scenario load(const std::string& text) {
    const json root = parse_json_text(text, file_);
    sc_.path = file_;
    object(root, "", "the scenario", {"name", "workspace", "groups"},
           {"description", "run", "failures"});
    sc_.name = string(root.at("name"), "/name", false);
    if (root.contains("description")) {
      sc_.description = string(root.at("description"), "/description", true);
    }
    workspace(root.at("workspace"), "/workspace");
    groups(root.at("groups"), "/groups");
    if (root.contains("run")) run(root.at("run"), "/run");
    if (root.contains("failures")) failures(root.at("failures"), "/failures");
    connectivity_warnings();
    return std::move(sc_);
  }

 private:
  // ---- messages and typed access ------------------------------------------------------------

  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw UserError(file_ + ": " + where(ptr) + ": " + what);
  }

  void warn(const std::string& ptr, const std::string& what) {
    sc_.warnings.push_back(file_ + ": " + where(ptr) + ": " + what);
  }

  // Pointers can hold keys from the input: keep them printable and of sane length.
  static std::string where(const std::string& ptr) {
    return ptr.empty() ? std::string("(top level)") : printable(ptr, 200);
  }

  // Checks that `v` is an object with all `required` keys and no key outside both lists.
  void object(const json& v, const std::string& ptr, const std::string& what,
              std::initializer_list<const char*> required,
              std::initializer_list<const char*> optional) const {
    if (!v.is_object()) fail(ptr, "expected " + what + " (a JSON object), got " + describe(v));
    const KeySet keys{required, optional};
    for (const auto& [key, value] : v.items()) {
      if (!keys.has(key)) {
        fail(json_child(ptr, key), "unknown key " + quote(key) + " in " + what +
                                       " (expected one of: " + keys.listed() + ")");
      }
    }
    for (const char* k : required) {
      if (!v.contains(k)) fail(ptr, "missing required key " + quote(k) + " in " + what);
    }
  }

  std::string string(const json& v, const std::string& ptr, bool allow_empty) const {
    if (!v.is_string()) fail(ptr, "expected a string, got " + describe(v));
    std::string s = v.get<std::string>();
    if (!allow_empty && s.empty()) fail(ptr, "expected a non-empty string");
    return s;
  }

  const json::array_t& array(const json& v, const std::string& ptr, std::size_t min_size,
                             const std::string& of) const {
    if (!v.is_array()) fail(ptr, "expected an array of " + of + ", got " + describe(v));
    const auto& a = v.get_ref<const json::array_t&>();
    if (a.size() < min_size && min_size == 1) fail(ptr, "expected a non-empty array of " + of);
    if (a.size() < min_size) {
      fail(ptr, "expected at least " + std::to_string(min_size) + " " + of + ", got " +
                    std::to_string(a.size()));
    }
    return a;
  }

  double number(const json& v, const std::string& ptr, const std::string& what = "a number") const {
    if (!v.is_number()) fail(ptr, "expected " + what + ", got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(ptr, "expected a finite number");  // JSON cannot say NaN/inf
    return d;
  }

  // A number in [lo, hi] (lo excluded when `lo_open`), with the quantity named in messages.
  double bounded(const json& v, const std::string& ptr, const std::string& what, double lo,
                 bool lo_open, double hi, const std::string& unit = "") const {
    const double d = number(v, ptr, what + " (a number)");
    const std::string u = unit.empty() ? "" : " " + unit;
    if (lo_open ? !(d > lo) : !(d >= lo)) {
      fail(ptr, "expected " + what + (lo_open ? " > " : " >= ") + num(lo) + u + ", got " + num(d));
    }
    if (d > hi) fail(ptr, "expected " + what + " <= " + num(hi) + u + ", got " + num(d));
    return d;
  }

  long long integer(const json& v, const std::string& ptr, const std::string& what, long long lo,
                    long long hi) const {
    if (!v.is_number()) fail(ptr, "expected " + what + " (an integer), got " + describe(v));
    const std::string range = "between " + std::to_string(lo) + " and " + std::to_string(hi);
    long long out = 0;
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::floor(d) != d) fail(ptr, "expected " + what + " (an integer), got " + num(d));
      if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
        fail(ptr, "expected " + what + " " + range + ", got " + num(d));
      }
      out = static_cast<long long>(d);
    } else if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(hi)) {
        fail(ptr, "expected " + what + " " + range + ", got " + v.dump());
      }
      out = static_cast<long long>(u);
    } else {
      out = v.get<std::int64_t>();
    }
    if (out < lo || out > hi) fail(ptr, "expected " + what + " " + range + ", got " + v.dump());
    return out;
  }

  bool boolean(const json& v, const std::string& ptr) const {
    if (!v.is_boolean()) fail(ptr, "expected true or false, got " + describe(v));
    return v.get<bool>();
  }

  std::vector<std::string> labels(const json& v, const std::string& ptr) const {
    std::vector<std::string> out;
    const auto& a = array(v, ptr, 0, "propositions");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      const std::string s = string(a[i], p, false);
      if (!is_proposition(s)) {
        fail(p,
             "expected a proposition name matching [a-z_][a-z0-9_]* other than true/false, "
             "got " +
                 describe(a[i]));
      }
      add_unique(out, s);
      if (out.size() > kMaxLabelsPerRegion) {
        fail(p, "more than " + std::to_string(kMaxLabelsPerRegion) + " distinct labels");
      }
    }
    return out;
  }

  RegionId region_ref(const json& v, const std::string& ptr) const {
    const std::string id = string(v, ptr, false);
    const auto r = sc_.workspace.find(id);
    if (!r) fail(ptr, "unknown region " + quote(id) + " (not in the workspace)");
    return *r;
  }

  // ---- workspace ----------------------------------------------------------------------------

  void workspace(const json& v, const std::string& ptr) {
    if (!v.is_object()) fail(ptr, "expected the workspace (a JSON object), got " + describe(v));
    const bool grid = v.contains("map");
    if (grid && (v.contains("regions") || v.contains("edges"))) {
      fail(ptr, "a workspace is either explicit ('regions', 'edges') or a grid ('map'), not both");
    }
    if (grid) {
      grid_workspace(v, ptr);
      return;
    }
    if (!v.contains("regions")) {
      object(v, ptr, "the workspace", {},
             {"regions", "edges", "map", "connectivity", "cell_size", "labels", "free_fraction",
              "level"});
      if (v.contains("connectivity") || v.contains("cell_size") || v.contains("labels") ||
          v.contains("free_fraction") || v.contains("level")) {
        fail(ptr, "missing required key 'map' in a grid workspace");
      }
      fail(ptr, "missing required key 'regions' in the workspace (or 'map' for a grid workspace)");
    }
    object(v, ptr, "an explicit workspace", {"regions"}, {"edges"});
    regions(v.at("regions"), json_child(ptr, "regions"));
    if (v.contains("edges")) edges(v.at("edges"), json_child(ptr, "edges"));
  }

  void regions(const json& v, const std::string& ptr) {
    Workspace& ws = sc_.workspace;
    const auto& a = array(v, ptr, 1, "regions");
    ws.regions.reserve(a.size());
    std::unordered_map<std::string, std::size_t> first;  // id → index in the array
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      object(a[i], p, "a region", {"id", "pos"}, {"labels", "tags"});
      Region r;
      r.id = string(a[i].at("id"), json_child(p, "id"), false);
      if (!is_region_id(r.id)) {
        fail(json_child(p, "id"),
             "expected a region id matching [A-Za-z0-9_.-]+, got " + describe(a[i].at("id")));
      }
      if (const auto it = first.find(r.id); it != first.end()) {
        fail(json_child(p, "id"), "duplicate region id " + quote(r.id) + " (first at " +
                                      json_child(ptr, it->second) + ")");
      }
      first.emplace(r.id, i);
      const std::string pp = json_child(p, "pos");
      const auto& pos = array(a[i].at("pos"), pp, 2, "coordinates [x, y]");
      if (pos.size() != 2) {
        fail(pp, "expected a position [x, y] (2 numbers), got " + std::to_string(pos.size()) +
                     " elements");
      }
      for (std::size_t k = 0; k < 2; ++k) {
        r.pos[static_cast<Eigen::Index>(k)] = bounded(pos[k], json_child(pp, k), k == 0 ? "x" : "y",
                                                      -kMaxCoordinate, false, kMaxCoordinate, "m");
      }
      if (a[i].contains("labels")) r.labels = labels(a[i].at("labels"), json_child(p, "labels"));
      if (a[i].contains("tags")) {
        const std::string tp = json_child(p, "tags");
        const auto& tags = array(a[i].at("tags"), tp, 0, "tags");
        for (std::size_t k = 0; k < tags.size(); ++k) {
          add_unique(r.tags, string(tags[k], json_child(tp, k), false));
          if (r.tags.size() > kMaxTagsPerRegion) {
            fail(json_child(tp, k),
                 "more than " + std::to_string(kMaxTagsPerRegion) + " distinct tags on one region");
          }
        }
      }
      ws.index.emplace(r.id, static_cast<RegionId>(ws.regions.size()));
      ws.regions.push_back(std::move(r));
    }
  }

  void edges(const json& v, const std::string& ptr) {
    Workspace& ws = sc_.workspace;
    const auto& a = array(v, ptr, 0, "edges");
    ws.edges.reserve(a.size());
    // Per unordered region pair: which edges exist (bit 0 undirected, bit 1 low→high, bit 2
    // high→low) and where the first was given.
    struct Seen {
      unsigned mask = 0;
      std::size_t first = 0;
    };
    std::unordered_map<std::uint64_t, Seen> seen;
    seen.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      const json& e = a[i];
      Edge edge;
      std::optional<double> weight;
      std::string from_ptr, to_ptr;
      if (e.is_array()) {
        if (e.size() != 2) {
          fail(p, "expected an edge [from, to] (2 region ids), got " + std::to_string(e.size()) +
                      " elements");
        }
        from_ptr = json_child(p, 0);
        to_ptr = json_child(p, 1);
        edge.from = region_ref(e[0], from_ptr);
        edge.to = region_ref(e[1], to_ptr);
      } else if (e.is_object()) {
        object(e, p, "an edge", {"from", "to"}, {"weight", "directed"});
        from_ptr = json_child(p, "from");
        to_ptr = json_child(p, "to");
        edge.from = region_ref(e.at("from"), from_ptr);
        edge.to = region_ref(e.at("to"), to_ptr);
        if (e.contains("weight")) {
          weight = bounded(e.at("weight"), json_child(p, "weight"), "an edge weight", 0.0, true,
                           kMaxWeight, "m");
        }
        if (e.contains("directed"))
          edge.directed = boolean(e.at("directed"), json_child(p, "directed"));
      } else {
        fail(p,
             "expected an edge: [from, to] or {\"from\", \"to\", \"weight\", \"directed\"}, got " +
                 describe(e));
      }
      const Region& from = ws.regions[edge.from];
      const Region& to = ws.regions[edge.to];
      if (edge.from == edge.to) {
        fail(to_ptr, "self-loop on region " + quote(from.id) +
                         " (waiting self-loops are added automatically; do not list them)");
      }
      if (weight) {
        edge.weight = *weight;
      } else {
        edge.weight = (from.pos - to.pos).norm();
        if (!(edge.weight > 0.0)) {
          fail(p, "regions " + quote(from.id) + " and " + quote(to.id) +
                      " are at the same position, so the Euclidean weight is 0: give a weight > 0");
        }
      }
      const RegionId lo = std::min(edge.from, edge.to);
      const RegionId hi = std::max(edge.from, edge.to);
      const unsigned bit = !edge.directed ? 1u : (edge.from == lo ? 2u : 4u);
      const unsigned clash = !edge.directed ? 7u : (bit | 1u);
      const std::uint64_t key = (std::uint64_t{lo} << 32) | hi;
      auto [it, inserted] = seen.try_emplace(key, Seen{0, i});
      if (!inserted && (it->second.mask & clash) != 0) {
        fail(p, "duplicate edge between " + quote(from.id) + " and " + quote(to.id) +
                    " (first at " + json_child(ptr, it->second.first) + ")");
      }
      it->second.mask |= bit;
      ws.edges.push_back(edge);
    }
  }

  // A group's task: LTL in "task", or an automaton in the HOA file "task_hoa" names (relative to
  // the scenario file); exactly one of the two.
  void task(const json& v, const std::string& ptr, Group& g) const {
    const bool ltl = v.contains("task"), hoa = v.contains("task_hoa");
    if (ltl == hoa) {
      fail(ptr, ltl ? "a group has either 'task' (LTL) or 'task_hoa' (an HOA file), not both"
                    : "missing required key 'task' (or 'task_hoa') in a group");
    }
    if (ltl) {
      g.task = string(v.at("task"), json_child(ptr, "task"), false);
      return;
    }
    const std::string hp = json_child(ptr, "task_hoa");
    const std::string path = string(v.at("task_hoa"), hp, false);
    const fs::path rel(path);
    g.task_hoa =
        rel.is_absolute() || base_dir_.empty() ? path : (fs::path(base_dir_) / rel).string();
    try {
      g.automaton =
          automata::read_hoa_automaton(read_input_file(g.task_hoa, "HOA file"), g.task_hoa);
    } catch (const UserError& e) {
      fail(hp, e.what());
    }
  }

  void grid_workspace(const json& v, const std::string& ptr) {
    object(v, ptr, "a map workspace", {"map"},
           {"connectivity", "cell_size", "labels", "free_fraction", "level"});
    Workspace& ws = sc_.workspace;
    const std::string mp = json_child(ptr, "map");
    const std::string map = string(v.at("map"), mp, false);
    const fs::path rel(map);
    const std::string resolved =
        rel.is_absolute() || base_dir_.empty() ? map : (fs::path(base_dir_) / rel).string();
    const MapKind kind = map_kind(resolved, mp);
    only_for(v, ptr, "level", kind == MapKind::kNavGraph, "an Open-RMF nav graph");
    only_for(v, ptr, "free_fraction", kind == MapKind::kRosMap, "a ROS map");
    if (kind == MapKind::kNavGraph) {
      only_for(v, ptr, "connectivity", false, "a grid map");
      only_for(v, ptr, "cell_size", false, "a grid map");
      nav_graph_workspace(v, ptr, resolved);
      return;
    }
    int connectivity = 4;
    if (v.contains("connectivity")) {
      const std::string cp = json_child(ptr, "connectivity");
      const long long c = integer(v.at("connectivity"), cp, "connectivity 4 or 8", 4, 8);
      if (c != 4 && c != 8) fail(cp, "expected connectivity 4 or 8, got " + std::to_string(c));
      connectivity = static_cast<int>(c);
    }
    if (kind == MapKind::kRosMap && !v.contains("cell_size")) {
      fail(ptr,
           "missing required key 'cell_size' for a ROS map (the side of a region in metres, "
           "a whole multiple of the map's resolution)");
    }
    double cell_size = 1.0;
    if (v.contains("cell_size")) {
      cell_size = bounded(v.at("cell_size"), json_child(ptr, "cell_size"), "a cell size", 0.0, true,
                          kMaxCellSize, "m");
    }
    GridMap grid;
    Eigen::Vector2d origin{0.0, 0.0};
    if (kind == MapKind::kRosMap) {
      grid = ros_grid(v, ptr, resolved, cell_size, origin);
    } else {
      try {
        grid = read_grid_map(resolved);
      } catch (const UserError& e) {
        // Syntax errors already name the map file with line:column; say which scenario key led
        // there only for files that cannot be opened at all.
        const std::string what = e.what();
        if (what.rfind("cannot read", 0) == 0 || what.rfind("map file", 0) == 0) fail(mp, what);
        throw;
      }
    }
    if (grid.free_cells == 0) fail(mp, "the map " + quote(resolved) + " has no free cell");
    grid_to_workspace(grid, connectivity, cell_size, ws);
    for (auto& r : ws.regions) r.pos += origin;
    ws.grid_origin = origin;
    ws.map_path = resolved;
    ws.connectivity = connectivity;
    if (v.contains("labels")) grid_labels(v.at("labels"), json_child(ptr, "labels"), grid);
  }

  // ---- ROS maps and Open-RMF nav graphs (host/scenario/ros_map.h, rmf_graph.h) ---------------

  enum class MapKind { kMovingAi, kRosMap, kNavGraph };

  // A YAML map is a nav graph when it has 'levels', else a ROS map; anything else is MovingAI.
  MapKind map_kind(const std::string& resolved, const std::string& mp) const {
    const std::string ext = fs::path(resolved).extension().string();
    if (ext != ".yaml" && ext != ".yml") return MapKind::kMovingAi;
    const std::string text = map_text(resolved, mp);
    if (yaml_has_top_key(text, resolved, "levels")) return MapKind::kNavGraph;
    if (yaml_has_top_key(text, resolved, "image")) return MapKind::kRosMap;
    fail(mp, "expected " + quote(resolved) +
                 " to be a ROS map_server map (with 'image') or an Open-RMF nav graph (with "
                 "'levels')");
  }

  std::string map_text(const std::string& resolved, const std::string& mp) const {
    try {
      return read_input_file(resolved, "map file");
    } catch (const UserError& e) {
      fail(mp, e.what());
    }
  }

  void only_for(const json& v, const std::string& ptr, const char* key, bool applies,
                const std::string& kind) const {
    if (v.contains(key) && !applies) {
      fail(json_child(ptr, key), quote(key) + " applies to " + kind + " only");
    }
  }

  GridMap ros_grid(const json& v, const std::string& ptr, const std::string& resolved,
                   double cell_size, Eigen::Vector2d& origin) const {
    const RosMapInfo info =
        parse_ros_map_yaml(map_text(resolved, json_child(ptr, "map")), resolved);
    double free_fraction = 1.0;
    if (v.contains("free_fraction")) {
      free_fraction = bounded(v.at("free_fraction"), json_child(ptr, "free_fraction"),
                              "a free fraction", 0.0, true, 1.0);
    }
    const auto k = pixels_per_cell(info.resolution, cell_size);
    if (!k) {
      fail(json_child(ptr, "cell_size"),
           "expected a cell size that is a whole multiple of the map's resolution (" +
               num(info.resolution) + " m), got " + num(cell_size));
    }
    const MapImage image = read_ros_map_image(info);
    const int rows = (image.height + *k - 1) / *k;
    const int cols = (image.width + *k - 1) / *k;
    if (rows > kMaxGridSide || cols > kMaxGridSide) {
      fail(json_child(ptr, "cell_size"), "a cell size of " + num(cell_size) +
                                             " m makes a grid of " + std::to_string(cols) + " x " +
                                             std::to_string(rows) + " cells (at most " +
                                             std::to_string(kMaxGridSide) + " a side)");
    }
    GridMap grid = ros_region_grid(image, info, *k, free_fraction);
    if (grid.free_cells > kMaxGridFreeCells) {
      fail(json_child(ptr, "cell_size"),
           "the grid has more than " + std::to_string(kMaxGridFreeCells) + " free cells");
    }
    origin = {info.origin_x, info.origin_y};
    return grid;
  }

  void nav_graph_workspace(const json& v, const std::string& ptr, const std::string& resolved) {
    std::optional<std::string> level;
    const std::string lp = json_child(ptr, "level");
    if (v.contains("level")) level = string(v.at("level"), lp, false);
    NavGraphLevel g =
        parse_rmf_nav_graph(map_text(resolved, json_child(ptr, "map")), resolved, level);
    if (!g.found && level) {
      fail(lp, "no level " + quote(*level) + " in " + quote(resolved) +
                   " (levels: " + join(g.levels, ", ") + ")");
    }
    if (!g.found) {
      fail(ptr, "the nav graph " + quote(resolved) + " has levels " + join(g.levels, ", ") +
                    ": choose one with 'level'");
    }
    g.ws.map_path = resolved;
    sc_.workspace = std::move(g.ws);
    if (v.contains("labels")) region_labels(v.at("labels"), json_child(ptr, "labels"));
  }

  // Labels added to named regions: [{"region": id, "labels": [...]}].
  void region_labels(const json& v, const std::string& ptr) {
    const auto& a = array(v, ptr, 0, "region labels");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      object(a[i], p, "a region label", {"region", "labels"}, {});
      const RegionId r = region_ref(a[i].at("region"), json_child(p, "region"));
      auto& to = sc_.workspace.regions[r].labels;
      for (const auto& l : labels(a[i].at("labels"), json_child(p, "labels"))) add_unique(to, l);
      if (to.size() > kMaxLabelsPerRegion) {
        fail(p, "region " + quote(sc_.workspace.regions[r].id) + " gets more than " +
                    std::to_string(kMaxLabelsPerRegion) + " distinct labels");
      }
    }
  }

  int cell_coord(const json& v, const std::string& ptr, bool row, const GridMap& grid) const {
    const int limit = row ? grid.height : grid.width;
    return static_cast<int>(integer(v, ptr, row ? "a row" : "a column", 0, limit - 1));
  }

  void label_cell(int r, int c, const std::vector<std::string>& props, const std::string& ptr,
                  const GridMap& grid) {
    Workspace& ws = sc_.workspace;
    if (grid.blocked[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) {
      fail(ptr, "cell [" + std::to_string(r) + ", " + std::to_string(c) + "] is blocked ('" +
                    grid.rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] + "' in " +
                    ws.map_path + "): only free cells can carry labels");
    }
    const RegionId id = *ws.find(grid_region_id(r, c));
    auto& to = ws.regions[id].labels;
    for (const auto& p : props) add_unique(to, p);
    if (to.size() > kMaxLabelsPerRegion) {
      fail(ptr, "cell [" + std::to_string(r) + ", " + std::to_string(c) + "] gets more than " +
                    std::to_string(kMaxLabelsPerRegion) + " distinct labels");
    }
    label_assignments_ += props.size();
    if (label_assignments_ > kMaxLabelAssignments) {
      fail(ptr, "the cell labels assign more than " + std::to_string(kMaxLabelAssignments) +
                    " labels in all (label fewer or smaller rectangles)");
    }
  }

  void grid_labels(const json& v, const std::string& ptr, const GridMap& grid) {
    const auto& a = array(v, ptr, 0, "cell labels");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      object(a[i], p, "a cell label", {"labels"}, {"cell", "rect", "area"});
      const bool cell = a[i].contains("cell");
      if (int{cell} + int{a[i].contains("rect")} + int{a[i].contains("area")} != 1) {
        fail(p,
             "expected exactly one of 'cell' ([row, col]), 'rect' ([row0, col0, row1, col1]) or "
             "'area' ([x0, y0, x1, y1] in metres)");
      }
      const auto props = labels(a[i].at("labels"), json_child(p, "labels"));
      if (a[i].contains("area")) {
        area_labels(a[i].at("area"), json_child(p, "area"), props, grid);
      } else if (cell) {
        const std::string cp = json_child(p, "cell");
        const auto& rc = array(a[i].at("cell"), cp, 2, "cell coordinates [row, col]");
        if (rc.size() != 2) fail(cp, "expected a cell [row, col] (2 integers)");
        const int r = cell_coord(rc[0], json_child(cp, 0), true, grid);
        const int c = cell_coord(rc[1], json_child(cp, 1), false, grid);
        label_cell(r, c, props, cp, grid);
      } else {
        const std::string rp = json_child(p, "rect");
        const auto& rc =
            array(a[i].at("rect"), rp, 4, "rectangle corners [row0, col0, row1, col1]");
        if (rc.size() != 4) fail(rp, "expected a rectangle [row0, col0, row1, col1] (4 integers)");
        const int r0 = cell_coord(rc[0], json_child(rp, 0), true, grid);
        const int c0 = cell_coord(rc[1], json_child(rp, 1), false, grid);
        const int r1 = cell_coord(rc[2], json_child(rp, 2), true, grid);
        const int c1 = cell_coord(rc[3], json_child(rp, 3), false, grid);
        if (r1 < r0) fail(json_child(rp, 2), "expected row1 >= row0 (" + std::to_string(r0) + ")");
        if (c1 < c0) fail(json_child(rp, 3), "expected col1 >= col0 (" + std::to_string(c0) + ")");
        for (int r = r0; r <= r1; ++r)
          for (int c = c0; c <= c1; ++c) label_cell(r, c, props, rp, grid);
      }
    }
  }

  // Labels on every free cell whose centre lies in a rectangle given in metres (the map's frame).
  void area_labels(const json& v, const std::string& ptr, const std::vector<std::string>& props,
                   const GridMap& grid) {
    const auto& rc = array(v, ptr, 4, "area corners [x0, y0, x1, y1]");
    if (rc.size() != 4) fail(ptr, "expected an area [x0, y0, x1, y1] in metres (4 numbers)");
    double c[4];
    for (std::size_t k = 0; k < 4; ++k) c[k] = number(rc[k], json_child(ptr, k));
    if (c[2] < c[0]) fail(json_child(ptr, 2), "expected x1 >= x0 (" + num(c[0]) + ")");
    if (c[3] < c[1]) fail(json_child(ptr, 3), "expected y1 >= y0 (" + num(c[1]) + ")");
    bool any = false;
    for (std::size_t r = 0; r < sc_.workspace.regions.size(); ++r) {
      const auto& pos = sc_.workspace.regions[r].pos;
      if (pos.x() < c[0] || pos.x() > c[2] || pos.y() < c[1] || pos.y() > c[3]) continue;
      const auto cell = sc_.workspace.cells[r];
      label_cell(cell.row, cell.col, props, ptr, grid);
      any = true;
    }
    if (!any) fail(ptr, "the area holds no free cell's centre");
  }

  // ---- groups -------------------------------------------------------------------------------

  void groups(const json& v, const std::string& ptr) {
    const auto& a = array(v, ptr, 1, "groups");
    if (a.size() > kMaxScenarioGroups) {
      fail(ptr, "too many groups: " + std::to_string(a.size()) + " (at most " +
                    std::to_string(kMaxScenarioGroups) + ")");
    }
    std::unordered_map<std::string, std::size_t> names;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      object(a[i], p, "a group", {"name", "workspace", "agents"},
             {"task", "task_hoa", "speed", "importance", "inherits", "color"});
      Group g;
      const std::string np = json_child(p, "name");
      g.name = string(a[i].at("name"), np, false);
      if (!is_group_name(g.name)) {
        fail(np, "expected a group name matching [A-Za-z0-9_-]+, got " + describe(a[i].at("name")));
      }
      if (const auto it = names.find(g.name); it != names.end()) {
        fail(np, "duplicate group name " + quote(g.name) + " (first at " +
                     json_child(json_child(ptr, it->second), "name") + ")");
      }
      names.emplace(g.name, i);
      g.regions = partial_workspace(a[i].at("workspace"), json_child(p, "workspace"));
      task(a[i], p, g);
      if (a[i].contains("speed")) {
        g.speed = speed(a[i].at("speed"), json_child(p, "speed"));
      }
      if (a[i].contains("importance")) {
        g.importance = static_cast<int>(integer(a[i].at("importance"), json_child(p, "importance"),
                                                "an importance", -kMaxImportance, kMaxImportance));
      }
      if (a[i].contains("color")) {
        const std::string cp = json_child(p, "color");
        g.color = string(a[i].at("color"), cp, false);
        if (!is_color(g.color))
          fail(cp, "expected a colour #rrggbb, got " + describe(a[i].at("color")));
      }
      agents(a[i].at("agents"), json_child(p, "agents"), g);
      sc_.groups.push_back(std::move(g));
    }
    // Inheritance may name groups further down the list, so resolve it once all are known.
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].contains("inherits")) continue;
      const std::string ip = json_child(json_child(ptr, i), "inherits");
      const auto& list = array(a[i].at("inherits"), ip, 0, "group names");
      Group& g = sc_.groups[i];
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string p = json_child(ip, k);
        const std::string name = string(list[k], p, false);
        if (!names.count(name)) {
          std::vector<std::string> all;
          for (const auto& grp : sc_.groups) all.push_back(grp.name);
          fail(p, "unknown group " + quote(name) + " (groups: " + join(all, ", ") + ")");
        }
        if (name == g.name) fail(p, "group " + quote(name) + " cannot inherit its own task");
        if (std::find(g.inherits.begin(), g.inherits.end(), name) != g.inherits.end()) {
          fail(p, "group " + quote(name) + " is listed twice");
        }
        g.inherits.push_back(name);
      }
    }
  }

  double speed(const json& v, const std::string& ptr) const {
    const double s = number(v, ptr, "a speed in m/s (a number)");
    if (!(s > 0.0)) fail(ptr, "expected a speed > 0 m/s, got " + num(s));
    if (s < kMinSpeed || s > kMaxSpeed) {
      fail(ptr, "expected a speed between " + num(kMinSpeed) + " and " + num(kMaxSpeed) +
                    " m/s, got " + num(s));
    }
    return s;
  }

  std::vector<RegionId> partial_workspace(const json& v, const std::string& ptr) {
    const Workspace& ws = sc_.workspace;
    const auto& a = array(v, ptr, 1, "region ids or selectors ({rect}, {tag}, {all})");
    std::vector<char> in(ws.regions.size(), 0);
    bool all = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      const json& item = a[i];
      if (item.is_string()) {
        in[region_ref(item, p)] = 1;
        continue;
      }
      if (!item.is_object()) {
        fail(p,
             "expected a region id or a selector {\"rect\": [x0, y0, x1, y1]}, {\"tag\": …} "
             "or {\"all\": true}, got " +
                 describe(item));
      }
      object(item, p, "a region selector", {}, {"rect", "tag", "all"});
      if (item.size() != 1) {
        fail(p, "expected exactly one of 'rect', 'tag' or 'all' in a region selector");
      }
      if (item.contains("all")) {
        if (!boolean(item.at("all"), json_child(p, "all"))) {
          fail(json_child(p, "all"), "expected true ({\"all\": false} selects nothing)");
        }
        if (!all) std::fill(in.begin(), in.end(), 1);
        all = true;
      } else if (item.contains("tag")) {
        const std::string tp = json_child(p, "tag");
        const std::string tag = string(item.at("tag"), tp, false);
        if (!tags_indexed_) {
          for (std::size_t r = 0; r < ws.regions.size(); ++r)
            for (const auto& t : ws.regions[r].tags) tagged_[t].push_back(static_cast<RegionId>(r));
          tags_indexed_ = true;
        }
        const auto it = tagged_.find(tag);
        if (it == tagged_.end()) fail(tp, "no region has the tag " + quote(tag));
        for (RegionId r : it->second) in[r] = 1;
      } else {
        const std::string rp = json_child(p, "rect");
        const auto& rc = array(item.at("rect"), rp, 4, "rectangle corners [x0, y0, x1, y1]");
        if (rc.size() != 4) fail(rp, "expected a rectangle [x0, y0, x1, y1] in metres (4 numbers)");
        double c[4];
        for (std::size_t k = 0; k < 4; ++k) c[k] = number(rc[k], json_child(rp, k));
        if (c[2] < c[0]) fail(json_child(rp, 2), "expected x1 >= x0 (" + num(c[0]) + ")");
        if (c[3] < c[1]) fail(json_child(rp, 3), "expected y1 >= y0 (" + num(c[1]) + ")");
        rect_tests_ += ws.regions.size();
        if (rect_tests_ > kMaxRectTests) {
          fail(rp, "too many rectangle selectors for a workspace of " +
                       std::to_string(ws.regions.size()) + " regions (use tags instead)");
        }
        bool any = false;
        for (std::size_t r = 0; r < ws.regions.size(); ++r) {
          const auto& pos = ws.regions[r].pos;
          if (pos.x() >= c[0] && pos.x() <= c[2] && pos.y() >= c[1] && pos.y() <= c[3]) {
            in[r] = 1;
            any = true;
          }
        }
        if (!any) warn(rp, "the rectangle contains no region");
      }
    }
    std::vector<RegionId> out;
    for (std::size_t r = 0; r < in.size(); ++r)
      if (in[r]) out.push_back(static_cast<RegionId>(r));
    if (out.empty()) fail(ptr, "the partial workspace selects no region");
    return out;
  }

  void agents(const json& v, const std::string& ptr, Group& g) {
    const auto& a = array(v, ptr, 1, "agents");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      object(a[i], p, "an agent", {"id", "start"}, {});
      Agent agent;
      const std::string ip = json_child(p, "id");
      agent.id = string(a[i].at("id"), ip, false);
      if (!is_region_id(agent.id)) {
        fail(ip, "expected an agent id matching [A-Za-z0-9_.-]+, got " + describe(a[i].at("id")));
      }
      if (const auto it = agent_at_.find(agent.id); it != agent_at_.end()) {
        fail(ip, "duplicate agent id " + quote(agent.id) + " (first at " + it->second +
                     "; agent ids are unique across all groups)");
      }
      agent_at_.emplace(agent.id, ip);
      const std::string sp = json_child(p, "start");
      agent.start = region_ref(a[i].at("start"), sp);
      if (!std::binary_search(g.regions.begin(), g.regions.end(), agent.start)) {
        fail(sp, "region " + quote(sc_.workspace.regions[agent.start].id) +
                     " is not in the partial workspace of group " + quote(g.name));
      }
      g.agents.push_back(std::move(agent));
    }
  }

  // ---- run parameters and failures -----------------------------------------------------------

  void run(const json& v, const std::string& ptr) {
    object(v, ptr, "the run parameters", {},
           {"horizon", "ultimate_time", "suffix_weight", "help_weight", "tick", "self_loop_weight",
            "couple_weight"});
    RunParams& r = sc_.run;
    auto get = [&](const char* key, double& out, const std::string& what, bool open, double hi,
                   const char* unit) {
      if (v.contains(key))
        out = bounded(v.at(key), json_child(ptr, key), what, 0.0, open, hi, unit);
    };
    get("horizon", r.horizon, "a horizon T_H", true, kMaxTime, "s");
    get("ultimate_time", r.ultimate_time, "an ultimate time T_u", true, kMaxTime, "s");
    get("suffix_weight", r.suffix_weight, "a suffix weight", false, kMaxFactor, "");
    get("help_weight", r.help_weight, "a help weight", false, kMaxFactor, "");
    get("tick", r.tick, "a tick length", true, kMaxTime, "s");
    get("self_loop_weight", r.self_loop_weight, "a self-loop weight", false, kMaxWeight, "m");
    get("couple_weight", r.couple_weight, "a couple-edge weight", false, kMaxWeight, "m");
  }

  void failures(const json& v, const std::string& ptr) {
    const auto& a = array(v, ptr, 0, "failures");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = json_child(ptr, i);
      object(a[i], p, "a failure", {"agent", "at", "kind"}, {"repair_at"});
      Failure f;
      const std::string ap = json_child(p, "agent");
      f.agent = string(a[i].at("agent"), ap, false);
      if (!agent_at_.count(f.agent)) fail(ap, "unknown agent " + quote(f.agent));
      f.at =
          bounded(a[i].at("at"), json_child(p, "at"), "a failure time", 0.0, false, kMaxTime, "s");
      const std::string kp = json_child(p, "kind");
      const std::string kind = string(a[i].at("kind"), kp, false);
      if (kind == "break") {
        f.kind = FailureKind::kBreak;
      } else if (kind == "crash") {
        f.kind = FailureKind::kCrash;
      } else {
        fail(kp, "expected \"break\" or \"crash\", got " + describe(a[i].at("kind")));
      }
      if (a[i].contains("repair_at")) {
        const std::string rp = json_child(p, "repair_at");
        const double t =
            bounded(a[i].at("repair_at"), rp, "a repair time", 0.0, false, kMaxTime, "s");
        if (!(t > f.at))
          fail(rp,
               "expected a repair time after the failure (at " + num(f.at) + " s), got " + num(t));
        f.repair_at = t;
      }
      sc_.failures.push_back(std::move(f));
    }
  }

  // ---- warnings -----------------------------------------------------------------------------

  void connectivity_warnings() {
    for (std::size_t i = 0; i < sc_.groups.size(); ++i) {
      const Group& g = sc_.groups[i];
      const auto unreachable = unreachable_regions(sc_.workspace, g);
      if (unreachable.empty()) continue;
      std::vector<std::string> ids;
      for (std::size_t k = 0; k < unreachable.size() && k < kMaxListedRegions; ++k) {
        ids.push_back(sc_.workspace.regions[unreachable[k]].id);
      }
      if (unreachable.size() > kMaxListedRegions) {
        ids.push_back("and " + std::to_string(unreachable.size() - kMaxListedRegions) + " more");
      }
      const Agent& first = g.agents.front();
      warn(json_child(json_child("/groups", i), "workspace"),
           "the partial workspace of group " + quote(g.name) + " is not connected: " +
               std::to_string(unreachable.size()) + " of " + std::to_string(g.regions.size()) +
               " regions cannot be reached from " + quote(sc_.workspace.regions[first.start].id) +
               " (start of agent " + quote(first.id) + "): " + join(ids, ", "));
    }
  }

  std::string file_;
  std::string base_dir_;
  Scenario sc_;
  std::unordered_map<std::string, std::string> agent_at_;  // agent id → JSON path of its id
  std::unordered_map<std::string, std::vector<RegionId>> tagged_;  // built on first {tag}
  bool tags_indexed_ = false;
  std::size_t rect_tests_ = 0;
  std::size_t label_assignments_ = 0;
};

}  // namespace

bool is_region_id(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

Scenario load_scenario_from_string(const std::string& text, const std::string& path_for_messages,
                                   const std::string& base_dir) {
  return Loader(path_for_messages, base_dir).load(text);
}

Scenario load_scenario(const std::string& path) {
  const std::string text = read_input_file(path, "scenario file");
  const std::string dir = fs::path(path).parent_path().string();
  return load_scenario_from_string(text, path, dir);
}

}  // namespace couplet::scenario
