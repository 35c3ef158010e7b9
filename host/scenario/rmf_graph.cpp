#include "host/scenario/rmf_graph.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "host/scenario/loader.h"
#include "host/scenario/yaml_text.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::scenario {

namespace {

// Vertex properties naming a thing with a kind: each gives the labels `kind` and `kind_<name>`.
struct NamedKind {
  const char* property;
  const char* kind;
};
constexpr NamedKind kVertexKinds[] = {{"lift", "lift"},
                                      {"dock_name", "dock"},
                                      {"pickup_dispenser", "pickup"},
                                      {"dropoff_ingestor", "dropoff"}};
constexpr NamedKind kLaneKinds[] = {{"door_name", "door"}, {"demo_mock_lift_name", "lift"}};

class NavGraphReader {
 public:
  NavGraphReader(const std::string& text, const std::string& path) : f_(text, path) {}

  NavGraphLevel read(const std::optional<std::string>& level) {
    const YAML::Node& root = f_.root();
    f_.mapping(root, "an Open-RMF nav graph", {"levels"},
               {"building_name", "lifts", "doors", "crs_name", "offset"});
    const YAML::Node levels = root["levels"];
    if (!levels.IsMap() || levels.size() == 0)
      f_.fail(levels,
              "expected 'levels' as a mapping of level names, got " + describe_yaml(levels));
    NavGraphLevel out;
    YAML::Node chosen;
    for (const auto& kv : levels) {
      const std::string name = f_.string(kv.first, "levels");
      out.levels.push_back(name);
      if (level ? name == *level : levels.size() == 1) {
        chosen = kv.second;
        out.level = name;
        out.found = true;
      }
    }
    if (!out.found) return out;
    f_.mapping(chosen, "level '" + out.level + "'", {"vertices"}, {"lanes"});
    vertices(chosen["vertices"], out.ws);
    if (chosen["lanes"]) lanes(chosen["lanes"], out.ws);
    return out;
  }

 private:
  void add_label(Region& r, const std::string& label, const YAML::Node& at) const {
    if (std::find(r.labels.begin(), r.labels.end(), label) != r.labels.end()) return;
    r.labels.push_back(label);
    if (r.labels.size() > kMaxLabelsPerRegion) {
      f_.fail(at, "vertex '" + r.id + "' gets more than " + std::to_string(kMaxLabelsPerRegion) +
                      " labels");
    }
  }

  void add_kind(Region& r, const char* kind, const YAML::Node& v, const std::string& key) const {
    const std::string name = f_.string(v, key);
    if (name.empty()) return;
    add_label(r, kind, v);
    add_label(r, std::string(kind) + "_" + proposition_of(name), v);
  }

  void vertices(const YAML::Node& v, Workspace& ws) const {
    if (!v.IsSequence() || v.size() == 0)
      f_.fail(v, "expected 'vertices' as a non-empty list of [x, y, {properties}]");
    if (v.size() > kMaxWorkspaceRegions) {
      f_.fail(v, "more than " + std::to_string(kMaxWorkspaceRegions) + " vertices");
    }
    std::unordered_map<std::string, std::size_t> first;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const YAML::Node vx = v[i];
      const std::string what = "vertex " + std::to_string(i);
      if (!vx.IsSequence() || vx.size() < 2 || vx.size() > 3)
        f_.fail(vx, "expected " + what + " as [x, y, {properties}], got " + describe_yaml(vx));
      Region r;
      r.pos = {f_.number(vx[0], "x"), f_.number(vx[1], "y")};
      if (std::abs(r.pos.x()) > kMaxCoordinate || std::abs(r.pos.y()) > kMaxCoordinate)
        f_.fail(vx, "expected " + what + " within 1e9 m of 0");
      std::string id = "v";  // built piecewise: GCC 12 warns falsely on "v" + to_string(...)
      id += std::to_string(i);
      r.id = std::move(id);
      if (vx.size() == 3) properties(vx[2], what, r);
      if (const auto it = first.find(r.id); it != first.end()) {
        f_.fail(vx, "duplicate vertex name '" + r.id + "' (first at vertex " +
                        std::to_string(it->second) + ")");
      }
      first.emplace(r.id, i);
      ws.index.emplace(r.id, static_cast<RegionId>(ws.regions.size()));
      ws.regions.push_back(std::move(r));
    }
  }

  void properties(const YAML::Node& p, const std::string& what, Region& r) const {
    if (!p.IsMap()) f_.fail(p, "expected the properties of " + what + " (a mapping)");
    if (const YAML::Node name = p["name"]) {
      const std::string n = f_.string(name, "name");
      if (!n.empty()) {
        if (!is_region_id(n)) {
          f_.fail(name,
                  "expected a vertex name matching [A-Za-z0-9_.-]+ (it becomes a region id), "
                  "got " +
                      describe_yaml(name));
        }
        r.id = n;
        add_label(r, proposition_of(n), name);
      }
    }
    for (const auto& kv : p) {
      const std::string key = kv.first.Scalar();
      bool on = false;
      if (key == "name" || !kv.second.IsScalar()) continue;
      if (const auto* k = std::find_if(std::begin(kVertexKinds), std::end(kVertexKinds),
                                       [&](const NamedKind& n) { return key == n.property; });
          k != std::end(kVertexKinds)) {
        add_kind(r, k->kind, kv.second, key);
      } else if (YAML::convert<bool>::decode(kv.second, on) && on) {
        // A flag such as is_charger: true gives the label "charger".
        const std::string flag = key.rfind("is_", 0) == 0 ? key.substr(3) : key;
        add_label(r, proposition_of(flag), kv.first);
      }
    }
  }

  RegionId vertex_ref(const YAML::Node& v, const Workspace& ws) const {
    long long i = -1;
    if (!v.IsScalar() || !YAML::convert<long long>::decode(v, i) || i < 0 ||
        static_cast<std::size_t>(i) >= ws.regions.size()) {
      f_.fail(v, "expected a vertex index between 0 and " + std::to_string(ws.regions.size() - 1) +
                     ", got " + describe_yaml(v));
    }
    return static_cast<RegionId>(i);
  }

  void lanes(const YAML::Node& v, Workspace& ws) const {
    if (!v.IsSequence()) f_.fail(v, "expected 'lanes' as a list of [v0, v1, {properties}]");
    // Per unordered vertex pair: bit 0 undirected, bit 1 low→high, bit 2 high→low.
    std::unordered_map<std::uint64_t, unsigned> seen;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const YAML::Node lane = v[i];
      const std::string what = "lane " + std::to_string(i);
      if (!lane.IsSequence() || lane.size() < 2 || lane.size() > 3)
        f_.fail(lane,
                "expected " + what + " as [v0, v1, {properties}], got " + describe_yaml(lane));
      Edge e;
      e.from = vertex_ref(lane[0], ws);
      e.to = vertex_ref(lane[1], ws);
      e.directed = true;
      Region& a = ws.regions[e.from];
      Region& b = ws.regions[e.to];
      if (e.from == e.to) f_.fail(lane, what + " leads from vertex '" + a.id + "' to itself");
      if (lane.size() == 3) {
        const YAML::Node p = lane[2];
        if (!p.IsMap()) f_.fail(p, "expected the properties of " + what + " (a mapping)");
        if (const YAML::Node bi = p["is_bidirectional"])
          e.directed = !f_.flag(bi, "is_bidirectional");
        for (const NamedKind& k : kLaneKinds) {
          if (const YAML::Node n = p[k.property]) {
            add_kind(a, k.kind, n, k.property);
            add_kind(b, k.kind, n, k.property);
          }
        }
      }
      e.weight = (a.pos - b.pos).norm();
      if (!(e.weight > 0.0)) {
        f_.fail(lane, what + " joins vertices '" + a.id + "' and '" + b.id +
                          "' at the same position (its length would be 0)");
      }
      const RegionId lo = std::min(e.from, e.to);
      const RegionId hi = std::max(e.from, e.to);
      const unsigned bit = !e.directed ? 1u : (e.from == lo ? 2u : 4u);
      const unsigned clash = !e.directed ? 7u : (bit | 1u);
      unsigned& mask = seen[(std::uint64_t{lo} << 32) | hi];
      if ((mask & clash) != 0) {
        f_.fail(lane, what + " repeats a lane between '" + a.id + "' and '" + b.id + "'");
      }
      mask |= bit;
      ws.edges.push_back(e);
    }
  }

  YamlFile f_;
};

}  // namespace

std::string proposition_of(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    out += ok ? c : '_';
  }
  if (out.empty() || (out[0] >= '0' && out[0] <= '9') || out == "true" || out == "false")
    out.insert(out.begin(), '_');
  return out;
}

NavGraphLevel parse_rmf_nav_graph(const std::string& text, const std::string& path,
                                  const std::optional<std::string>& level) {
  return NavGraphReader(text, path).read(level);
}

}  // namespace couplet::scenario
