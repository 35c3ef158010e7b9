#include "host/report/map_svg.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "host/report/style.h"

namespace couplet::report {
namespace {

using scenario::RegionId;
using scenario::Scenario;
using scenario::Workspace;

constexpr const char* kWall = "#3c4048";
constexpr const char* kFloor = "#f6f3ec";
constexpr const char* kFloorLine = "#dcd6c8";
constexpr const char* kDoor = "#c8864a";
constexpr const char* kBelt = "#2f6db5";
constexpr const char* kBeltRoller = "#8db8ec";
constexpr double kTargetPixels = 1100.0;  // longer side of a standalone map
constexpr double kUnitSize = 40.0;        // drawing units per cell

bool has_label(const scenario::Region& r, const std::string& l) {
  return std::find(r.labels.begin(), r.labels.end(), l) != r.labels.end();
}
bool is_belt(const scenario::Region& r) {
  return has_label(r, "b");
}

// Labels worth writing on the map: everything but the belt marker.
std::string shown_labels(const scenario::Region& r) {
  std::string out;
  for (const auto& l : r.labels) {
    if (l == "b") continue;
    if (!out.empty()) out += ",";
    out += l;
  }
  return out;
}

std::string pt(const Eigen::Vector2d& p) {
  return num(p.x()) + "," + num(p.y());
}

// Key of a lattice cell.
std::pair<long long, long long> cell_key(const Eigen::Vector2d& p, double unit) {
  return {std::llround(p.x() / unit), std::llround(p.y() / unit)};
}

struct Writer {
  const Scenario& s;
  const MapOptions& opt;
  MapGeometry geo;
  std::ostringstream o;
  std::map<std::pair<long long, long long>, RegionId> cell_of;

  [[nodiscard]] double u() const { return geo.unit; }

  void defs() {
    const double u4 = u() / 4.0;
    o << "<defs>"
      << "<pattern id=\"cp-belt-h\" patternUnits=\"userSpaceOnUse\" width=\"" << num(u4)
      << "\" height=\"" << num(u()) << "\"><rect width=\"" << num(u4) << "\" height=\"" << num(u())
      << "\" fill=\"" << kBelt << "\"/><rect width=\"" << num(u() / 14) << "\" height=\""
      << num(u()) << "\" fill=\"" << kBeltRoller << "\"/></pattern>"
      << "<pattern id=\"cp-belt-v\" patternUnits=\"userSpaceOnUse\" width=\"" << num(u())
      << "\" height=\"" << num(u4) << "\"><rect width=\"" << num(u()) << "\" height=\"" << num(u4)
      << "\" fill=\"" << kBelt << "\"/><rect width=\"" << num(u()) << "\" height=\""
      << num(u() / 14) << "\" fill=\"" << kBeltRoller << "\"/></pattern>"
      << "<pattern id=\"cp-hatch\" patternUnits=\"userSpaceOnUse\" width=\"" << num(u() / 3)
      << "\" height=\"" << num(u() / 3)
      << "\" patternTransform=\"rotate(45)\"><rect width=\"100%\" height=\"100%\" fill=\"" << kWall
      << "\"/><rect width=\"" << num(u() / 12) << "\" height=\"" << num(u() / 3)
      << "\" fill=\"#555a63\"/></pattern>"
      << "<marker id=\"cp-arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"6\" "
         "markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M0 0L10 5L0 10z\" "
         "fill=\"#8f969e\"/></marker>"
      << "</defs>\n";
  }

  // A square cell or a circle around region r, as an element opening (attributes follow).
  void shape(RegionId r, double inset, const std::string& attrs) {
    const auto& p = s.workspace.regions[r].pos;
    if (geo.cells) {
      const double h = u() / 2.0 - inset;
      o << "<rect x=\"" << num(p.x() - h) << "\" y=\"" << num(p.y() - h) << "\" width=\""
        << num(2 * h) << "\" height=\"" << num(2 * h) << "\" " << attrs;
    } else {
      o << "<circle cx=\"" << num(p.x()) << "\" cy=\"" << num(p.y()) << "\" r=\""
        << num(u() * 0.32 - inset) << "\" " << attrs;
    }
  }

  // One path of many cells (far fewer elements than a rect each), or circles.
  std::string cells_path(const std::vector<RegionId>& regions) {
    std::ostringstream d;
    for (RegionId r : regions) {
      const auto& p = s.workspace.regions[r].pos;
      if (geo.cells) {
        d << "M" << num(p.x() - u() / 2) << " " << num(p.y() - u() / 2) << "h" << num(u()) << "v"
          << num(u()) << "h" << num(-u()) << "z";
      } else {
        const double rr = u() * 0.32;
        d << "M" << num(p.x() - rr) << " " << num(p.y()) << "a" << num(rr) << " " << num(rr)
          << " 0 1 0 " << num(2 * rr) << " 0a" << num(rr) << " " << num(rr) << " 0 1 0 "
          << num(-2 * rr) << " 0z";
      }
    }
    return d.str();
  }

  void floor() {
    const Workspace& ws = s.workspace;
    if (geo.cells) {
      // Everything that is not a region is wall (holes of a lattice depot, blocked grid cells).
      double x0 = geo.min_x + u() * 0.3, y0 = geo.min_y + u() * 0.3;
      double x1 = geo.max_x - u() * 0.3, y1 = geo.max_y - u() * 0.3;
      o << "<rect class=\"wall\" x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\""
        << num(x1 - x0) << "\" height=\"" << num(y1 - y0) << "\" rx=\"" << num(u() * 0.15)
        << "\" fill=\"" << kWall << "\"/>\n";
    }
    if (ws.connectivity != 0 && !ws.blocked.empty()) {
      std::ostringstream d;
      std::size_t n = 0;
      const double cs = ws.cell_size;
      for (std::size_t r = 0; r < ws.blocked.size(); ++r)
        for (std::size_t c = 0; c < ws.blocked[r].size(); ++c)
          if (ws.blocked[r][c]) {
            d << "M" << num(ws.grid_origin.x() + static_cast<double>(c) * cs) << " "
              << num(ws.grid_origin.y() + static_cast<double>(r) * cs) << "h" << num(cs) << "v"
              << num(cs) << "h" << num(-cs) << "z";
            ++n;
          }
      if (n > 0)
        o << "<path class=\"blocked\" data-cells=\"" << n << "\" fill=\"url(#cp-hatch)\" d=\""
          << d.str() << "\"/>\n";
    }
    o << "<g class=\"regions\" fill=\"" << kFloor << "\" stroke=\"" << kFloorLine
      << "\" stroke-width=\"" << num(u() * 0.03) << "\">\n";
    for (RegionId r = 0; r < ws.regions.size(); ++r) {
      shape(r, 0.0, "class=\"region\" data-region=\"" + xml_escape(ws.regions[r].id) + "\">");
      o << "<title>" << xml_escape(ws.regions[r].id) << "</title>"
        << (geo.cells ? "</rect>" : "</circle>") << "\n";
    }
    o << "</g>\n";
  }

  void tints() {
    for (std::size_t g = 0; g < s.groups.size(); ++g) {
      o << "<path class=\"tint\" data-group=\"" << xml_escape(s.groups[g].name) << "\" fill=\""
        << group_color(s, g) << "\" fill-opacity=\"0.26\" d=\"" << cells_path(s.groups[g].regions)
        << "\"><title>partial workspace of " << xml_escape(s.groups[g].name) << "</title></path>\n";
    }
  }

  void edges() {
    const Workspace& ws = s.workspace;
    std::ostringstream d, directed, walls;
    std::set<std::pair<RegionId, RegionId>> linked;
    for (const auto& e : ws.edges) {
      const auto& a = ws.regions[e.from].pos;
      const auto& b = ws.regions[e.to].pos;
      linked.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
      // Diagonals of an 8-connected tiling only hatch the picture; the cells imply them.
      if (geo.cells && !e.directed && std::abs(a.x() - b.x()) > 1e-9 &&
          std::abs(a.y() - b.y()) > 1e-9)
        continue;
      (e.directed ? directed : d) << "M" << pt(a) << "L" << pt(b);
    }
    // On a tiling the cells show adjacency; what matters is where neighbours are not connected.
    if (geo.cells)
      for (const auto& [key, r] : cell_of)
        for (const auto& [dx, dy] : {std::pair{1LL, 0LL}, std::pair{0LL, 1LL}}) {
          auto it = cell_of.find({key.first + dx, key.second + dy});
          if (it == cell_of.end() ||
              linked.count({std::min(r, it->second), std::max(r, it->second)}))
            continue;
          const Eigen::Vector2d m = (ws.regions[r].pos + ws.regions[it->second].pos) / 2;
          const Eigen::Vector2d half =
              dx ? Eigen::Vector2d(0, u() / 2) : Eigen::Vector2d(u() / 2, 0);
          walls << "M" << pt(m - half) << "L" << pt(m + half);
        }
    const std::string colour = geo.cells ? "#8a8272" : "#8f969e";
    const double width = geo.cells ? u() * 0.02 : u() * 0.06;
    o << "<path class=\"edges\" data-count=\"" << ws.edges.size() << "\" fill=\"none\" stroke=\""
      << colour << "\" stroke-opacity=\"" << (geo.cells ? "0.3" : "0.9") << "\" stroke-width=\""
      << num(width) << "\" d=\"" << d.str() << "\"/>\n";
    if (!directed.str().empty())
      o << "<path class=\"edges directed\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"" << num(width) << "\" marker-end=\"url(#cp-arrow)\" d=\""
        << directed.str() << "\"/>\n";
    if (!walls.str().empty())
      o << "<path class=\"walls\" fill=\"none\" stroke=\"" << kWall << "\" stroke-width=\""
        << num(u() * 0.08) << "\" stroke-linecap=\"round\" d=\"" << walls.str() << "\"/>\n";
  }

  void belts() {
    const Workspace& ws = s.workspace;
    o << "<g class=\"belts\">\n";
    for (RegionId r = 0; r < ws.regions.size(); ++r) {
      if (!is_belt(ws.regions[r])) continue;
      bool horizontal = true;
      if (geo.cells) {
        const auto k = cell_key(ws.regions[r].pos, u());
        auto belt_at = [&](long long dx, long long dy) {
          auto it = cell_of.find({k.first + dx, k.second + dy});
          return it != cell_of.end() && is_belt(ws.regions[it->second]);
        };
        horizontal = belt_at(-1, 0) || belt_at(1, 0) || !(belt_at(0, -1) || belt_at(0, 1));
      }
      shape(r, 0.0,
            std::string("class=\"belt\" data-region=\"") + xml_escape(ws.regions[r].id) +
                "\" fill=\"url(#cp-belt-" + (horizontal ? "h" : "v") + ")\" stroke=\"#1d4f8a\"" +
                " stroke-width=\"" + num(u() * 0.04) + "\"><title>" + xml_escape(ws.regions[r].id) +
                ": belt (b)</title>");
      o << (geo.cells ? "</rect>" : "</circle>") << "\n";
    }
    o << "</g>\n";
  }

  void labels() {
    const Workspace& ws = s.workspace;
    o << "<g class=\"labels\" font-family=\"" << kFont << "\" text-anchor=\"middle\">\n";
    for (RegionId r = 0; r < ws.regions.size(); ++r) {
      const std::string text = shown_labels(ws.regions[r]);
      if (text.empty()) continue;
      const bool door = has_label(ws.regions[r], "d");
      const auto& p = ws.regions[r].pos;
      shape(r, geo.cells ? u() * 0.1 : 0.0,
            "class=\"label-cell\" data-region=\"" + xml_escape(ws.regions[r].id) +
                "\" data-labels=\"" + xml_escape(text) + "\" fill=\"" + (door ? kDoor : "#ffffff") +
                "\" stroke=\"#2b2b2b\" stroke-width=\"" + num(u() * 0.04) + "\"" +
                (geo.cells ? " rx=\"" + num(u() * 0.12) + "\"" : "") + "><title>" +
                xml_escape(ws.regions[r].id) + ": " + xml_escape(text) + "</title>");
      o << (geo.cells ? "</rect>" : "</circle>");
      const double len = static_cast<double>(std::max<std::size_t>(text.size(), 1));
      const double size = u() * (geo.cells ? std::min(0.46, 1.3 / len) : std::min(0.3, 0.75 / len));
      o << "<text class=\"region-label\" x=\"" << num(p.x()) << "\" y=\""
        << num(p.y() + size * 0.36) << "\" font-size=\"" << num(size)
        << "\" font-weight=\"700\" fill=\"" << (door ? "#ffffff" : "#1b1b1b") << "\">"
        << xml_escape(text) << "</text>\n";
    }
    o << "</g>\n";
  }

  [[nodiscard]] std::vector<std::pair<std::size_t, const scenario::Agent*>> agents() const {
    std::vector<std::pair<std::size_t, const scenario::Agent*>> out;
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      for (const auto& a : s.groups[g].agents) out.push_back({g, &a});
    return out;
  }

  // Before a run (Fig. 1b) agents sit on their start cells like badges, clear of the label;
  // with paths, a dashed ring marks where each path begins.
  void starts() {
    const auto all = agents();
    const bool hollow = opt.timeline != nullptr;
    std::map<RegionId, std::size_t> sharing;
    o << "<g class=\"starts\" font-family=\"" << kFont << "\" text-anchor=\"middle\">\n";
    for (std::size_t i = 0; i < all.size(); ++i) {
      const auto [g, a] = all[i];
      RegionId start = a->start;
      if (opt.timeline != nullptr && i < opt.timeline->agents.size())
        start = opt.timeline->agents[i].start;
      Eigen::Vector2d p = s.workspace.regions[start].pos;
      if (hollow) {
        p += agent_offset(geo, i, all.size());
      } else {
        const std::size_t k = sharing[start]++;
        const bool labelled = !shown_labels(s.workspace.regions[start]).empty();
        if (labelled) p += Eigen::Vector2d(u() * 0.3, -u() * 0.3);
        p.x() += static_cast<double>(k) * u() * 0.3;
      }
      const std::string colour = group_color(s, g);
      const double radius = u() * (hollow ? 0.3 : 0.27);
      o << "<g class=\"start\" data-agent=\"" << xml_escape(a->id) << "\"><title>"
        << xml_escape(a->id) << " (" << xml_escape(s.groups[g].name) << ") starts at "
        << xml_escape(s.workspace.regions[start].id) << "</title><circle cx=\"" << num(p.x())
        << "\" cy=\"" << num(p.y()) << "\" r=\"" << num(radius) << "\" fill=\""
        << (hollow ? "none" : colour) << "\" stroke=\"" << (hollow ? colour : "#ffffff")
        << "\" stroke-width=\"" << num(u() * (hollow ? 0.05 : 0.06)) << "\""
        << (hollow ? " stroke-dasharray=\"" + num(u() * 0.12) + " " + num(u() * 0.06) + "\"" : "")
        << "/>";
      if (!opt.replay) {
        const double len = static_cast<double>(std::max<std::size_t>(a->id.size(), 1));
        const double size = u() * std::min(0.26, 0.6 / len);
        o << "<text x=\"" << num(p.x()) << "\" y=\"" << num(p.y() + size * 0.36)
          << "\" font-size=\"" << num(size) << "\" font-weight=\"700\" fill=\""
          << (hollow ? colour : "#ffffff") << "\">" << xml_escape(a->id) << "</text>";
      }
      o << "</g>\n";
    }
    o << "</g>\n";
  }

  void paths() {
    const Timeline& tl = *opt.timeline;
    const std::size_t n = tl.agents.size();
    o << "<g class=\"paths\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    for (std::size_t i = 0; i < n; ++i) {
      const AgentTimeline& a = tl.agents[i];
      const Eigen::Vector2d off = agent_offset(geo, i, n);
      // Cut every leg at the state changes inside it; join pieces of one state into a polyline.
      // A leg after a `model` event belongs to the model the agent then runs: drawn in that
      // group's colour (an inheritor walking the inherited task's regions), named in data-model.
      struct Piece {
        AgentState state;
        std::size_t model;
        std::vector<Eigen::Vector2d> points;
      };
      std::vector<Piece> pieces;
      auto add = [&](AgentState st, std::size_t model, const Eigen::Vector2d& p0,
                     const Eigen::Vector2d& p1) {
        if (pieces.empty() || pieces.back().state != st || pieces.back().model != model ||
            (pieces.back().points.back() - p0).norm() > 1e-9)
          pieces.push_back({st, model, {p0}});
        pieces.back().points.push_back(p1);
      };
      for (const Leg& l : a.legs) {
        std::vector<double> cuts{l.t0};
        for (const auto& sg : a.segments)
          if (sg.t0 > l.t0 && sg.t0 < l.t1) cuts.push_back(sg.t0);
        cuts.push_back(l.t1);
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
          const AgentState st = state_at(a, cuts[k]);
          add(st, l.model, position_at(a, s.workspace, cuts[k]) + off,
              k + 2 == cuts.size() ? s.workspace.regions[l.to].pos + off
                                   : position_at(a, s.workspace, cuts[k + 1]) + off);
        }
      }
      for (const auto& pc : pieces) {
        const bool normal = pc.state == AgentState::kNormal;
        o << "<polyline class=\"path\" data-agent=\"" << xml_escape(a.id) << "\" data-state=\""
          << to_string(pc.state) << "\"";
        if (pc.model != a.group)
          o << " data-model=\"" << xml_escape(s.groups[pc.model].name) << "\"";
        o << " stroke=\"" << state_color(s, pc.model, pc.state) << "\" stroke-width=\""
          << num(u() * (normal ? 0.09 : 0.13)) << "\" stroke-opacity=\""
          << (normal ? "0.75" : "0.9") << "\" points=\"";
        for (std::size_t k = 0; k < pc.points.size(); ++k) o << (k ? " " : "") << pt(pc.points[k]);
        o << "\"/>\n";
      }
    }
    o << "</g>\n";
  }

  void marks() {
    const Timeline& tl = *opt.timeline;
    const std::size_t n = tl.agents.size();
    o << "<g class=\"marks\">\n";
    for (std::size_t i = 0; i < n; ++i) {
      const AgentTimeline& a = tl.agents[i];
      for (const Mark& m : a.marks) {
        const Eigen::Vector2d p = position_at(a, s.workspace, m.t) + agent_offset(geo, i, n);
        const double r = u() * 0.28;
        const bool failure = m.kind == "break" || m.kind == "crash";
        const std::string colour = mark_color(m.kind);
        o << "<g class=\"mark\" data-kind=\"" << m.kind << "\" data-agent=\"" << xml_escape(a.id)
          << "\"><title>t=" << num(m.t) << " s: " << xml_escape(m.text) << "</title>";
        if (failure)
          o << "<path d=\"M" << num(p.x() - r) << " " << num(p.y() - r) << "L" << num(p.x() + r)
            << " " << num(p.y() + r) << "M" << num(p.x() + r) << " " << num(p.y() - r) << "L"
            << num(p.x() - r) << " " << num(p.y() + r) << "\" stroke=\"" << colour
            << "\" stroke-width=\"" << num(u() * 0.12) << "\" stroke-linecap=\"round\"/>";
        else
          o << "<path d=\"M" << num(p.x()) << " " << num(p.y() - r) << "L" << num(p.x() + r) << " "
            << num(p.y()) << "L" << num(p.x()) << " " << num(p.y() + r) << "L" << num(p.x() - r)
            << " " << num(p.y()) << "z\" fill=\"" << colour
            << "\" stroke=\"#ffffff\" stroke-width=\"" << num(u() * 0.04) << "\"/>";
        o << "</g>\n";
      }
    }
    o << "</g>\n";
  }

  [[nodiscard]] std::size_t agent_index(const std::string& id) const {
    const Timeline& tl = *opt.timeline;
    for (std::size_t i = 0; i < tl.agents.size(); ++i)
      if (tl.agents[i].id == id) return i;
    return tl.agents.size();
  }

  // Fig. 2: a red line between a requester and each helper at the moment the helper replied.
  void static_links() {
    const Timeline& tl = *opt.timeline;
    const std::size_t n = tl.agents.size();
    o << "<g class=\"links\" stroke=\"" << kLinkColor << "\" stroke-width=\"" << num(u() * 0.05)
      << "\" stroke-opacity=\"0.45\">\n";
    for (const auto& g : tl.engagements) {
      const std::size_t r = agent_index(g.requester), h = agent_index(g.helper);
      if (r >= n || h >= n || g.t_reply == kNever) continue;
      const Eigen::Vector2d a =
          position_at(tl.agents[r], s.workspace, g.t_reply) + agent_offset(geo, r, n);
      const Eigen::Vector2d b =
          position_at(tl.agents[h], s.workspace, g.t_reply) + agent_offset(geo, h, n);
      o << "<line class=\"link\" data-requester=\"" << xml_escape(g.requester)
        << "\" data-helper=\"" << xml_escape(g.helper) << "\" x1=\"" << num(a.x()) << "\" y1=\""
        << num(a.y()) << "\" x2=\"" << num(b.x()) << "\" y2=\"" << num(b.y()) << "\"/>\n";
    }
    o << "</g>\n";
  }

  // Under the start rings, the layers the page's script fills from the packed data: motion paths
  // (recent trails or the whole run) and every Reply link.
  void replay_under_layers() {
    o << "<g class=\"paths\" id=\"cp-path-layer\" fill=\"none\" stroke-linecap=\"round\" "
         "stroke-linejoin=\"round\"></g>\n"
      << "<g class=\"links\" id=\"cp-links-all\" stroke=\"" << kLinkColor << "\" stroke-width=\""
      << num(u() * 0.05) << "\" stroke-opacity=\"0.45\"></g>\n";
  }

  // Above them: failure marks and the engaged links (built by the script), and one marker per
  // agent that the script moves.
  void replay_layers() {
    const Timeline& tl = *opt.timeline;
    o << "<g class=\"marks\" id=\"cp-mark-layer\"></g>\n"
      << "<g id=\"cp-link-layer\" stroke=\"" << kLinkColor << "\" stroke-width=\""
      << num(u() * 0.08) << "\" stroke-linecap=\"round\"></g>\n";
    o << "<g id=\"cp-agent-layer\" font-family=\"" << kFont << "\" text-anchor=\"middle\">\n";
    for (std::size_t i = 0; i < tl.agents.size(); ++i) {
      const AgentTimeline& a = tl.agents[i];
      const Eigen::Vector2d p =
          s.workspace.regions[a.start].pos + agent_offset(geo, i, tl.agents.size());
      const double font =
          u() * std::min(0.3, 0.78 / static_cast<double>(std::max<std::size_t>(a.id.size(), 1)));
      o << "<g class=\"cp-agent\" data-agent=\"" << xml_escape(a.id) << "\" transform=\"translate("
        << num(p.x()) << " " << num(p.y()) << ")\"><title>" << xml_escape(a.id)
        << "</title><circle r=\"" << num(u() * 0.36) << "\" fill=\""
        << state_color(s, a.group, AgentState::kNormal) << "\" stroke=\"#ffffff\" stroke-width=\""
        << num(u() * 0.07) << "\"/><text y=\"" << num(font * 0.36) << "\" font-size=\"" << num(font)
        << "\" font-weight=\"700\" fill=\"#ffffff\">" << xml_escape(a.id) << "</text></g>\n";
    }
    o << "</g>\n";
  }

  // Below a standalone map: groups, states and symbols, in map units.
  double legend(double y0) {
    const double width = geo.max_x - geo.min_x;
    const double fs = std::max(width, geo.max_y - geo.min_y) / 46.0;
    double x = geo.min_x + u() * 0.3, y = y0 + fs;
    auto item = [&](const std::string& swatch, const std::string& text) {
      const double w = fs * 1.6 + fs * 0.6 * static_cast<double>(text.size()) + fs;
      if (x + w > geo.min_x + width && x > geo.min_x + u()) {
        x = geo.min_x + u() * 0.3;
        y += fs * 1.6;
      }
      o << "<g transform=\"translate(" << num(x) << " " << num(y) << ")\">" << swatch
        << "<text x=\"" << num(fs * 1.5) << "\" y=\"" << num(fs * 0.35) << "\" font-size=\""
        << num(fs) << "\">" << xml_escape(text) << "</text></g>";
      x += w;
    };
    auto box = [&](const std::string& fill, double opacity = 1.0) {
      return "<rect x=\"0\" y=\"" + num(-fs * 0.5) + "\" width=\"" + num(fs * 1.2) +
             "\" height=\"" + num(fs) + "\" fill=\"" + fill + "\" fill-opacity=\"" + num(opacity) +
             "\" stroke=\"#555\" stroke-width=\"" + num(fs * 0.05) + "\"/>";
    };
    o << "<g class=\"legend\" font-family=\"" << kFont << "\" fill=\"#222\">";
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      item(box(group_color(s, g), 0.45), s.groups[g].name);
    if (opt.timeline != nullptr) {
      for (AgentState st : {AgentState::kRequesting, AgentState::kLocked, AgentState::kBroken,
                            AgentState::kInheriting}) {
        item("<line x1=\"0\" y1=\"0\" x2=\"" + num(fs * 1.2) + "\" y2=\"0\" stroke=\"" +
                 state_color(s, 0, st) + "\" stroke-width=\"" + num(fs * 0.3) + "\"/>",
             state_label(st));
      }
      item("<line x1=\"0\" y1=\"0\" x2=\"" + num(fs * 1.2) + "\" y2=\"0\" stroke=\"" + kLinkColor +
               "\" stroke-width=\"" + num(fs * 0.15) + "\"/>",
           "request-reply link");
    }
    bool belt = false, door = false;
    for (const auto& r : s.workspace.regions) {
      belt = belt || is_belt(r);
      door = door || has_label(r, "d");
    }
    if (belt) item(box("url(#cp-belt-h)"), "belt (b)");
    if (door) item(box(kDoor), "door (d)");
    if (geo.cells) item(box(kWall), "wall / blocked");
    o << "</g>\n";
    return y + fs;
  }
};

}  // namespace

MapGeometry map_geometry(const Workspace& ws) {
  MapGeometry g;
  if (ws.regions.empty()) return g;
  if (ws.connectivity != 0) {
    g.unit = ws.cell_size;
    g.cells = true;
    g.min_x = ws.grid_origin.x() - 0.3 * g.unit;
    g.min_y = ws.grid_origin.y() - 0.3 * g.unit;
    g.max_x = ws.grid_origin.x() + ws.grid_width * ws.cell_size + 0.3 * g.unit;
    g.max_y = ws.grid_origin.y() + ws.grid_height * ws.cell_size + 0.3 * g.unit;
    return g;
  }
  // The typical spacing: the shortest edge lengths, or the nearest neighbours without edges.
  std::vector<double> lengths;
  for (const auto& e : ws.edges) {
    const double d = (ws.regions[e.from].pos - ws.regions[e.to].pos).norm();
    if (d > 1e-9) lengths.push_back(d);
  }
  if (lengths.empty() && ws.regions.size() <= 4000) {
    for (std::size_t i = 0; i < ws.regions.size(); ++i) {
      double best = kNever;
      for (std::size_t j = 0; j < ws.regions.size(); ++j) {
        const double d = (ws.regions[i].pos - ws.regions[j].pos).norm();
        if (j != i && d > 1e-9) best = std::min(best, d);
      }
      if (best != kNever) lengths.push_back(best);
    }
  }
  if (!lengths.empty()) {
    std::sort(lengths.begin(), lengths.end());
    g.unit = lengths[lengths.size() / 4];
  }
  // A lattice: every position a whole number of units from the first, no edge longer than a
  // diagonal.
  bool lattice = !lengths.empty();
  const Eigen::Vector2d origin = ws.regions.front().pos;
  for (const auto& r : ws.regions) {
    for (double c : {r.pos.x() - origin.x(), r.pos.y() - origin.y()})
      if (std::abs(c / g.unit - std::round(c / g.unit)) > 1e-6) lattice = false;
  }
  for (double d : lengths)
    if (d > g.unit * std::numbers::sqrt2 + 1e-6) lattice = false;
  g.cells = lattice;
  g.min_x = g.max_x = ws.regions.front().pos.x();
  g.min_y = g.max_y = ws.regions.front().pos.y();
  for (const auto& r : ws.regions) {
    g.min_x = std::min(g.min_x, r.pos.x());
    g.max_x = std::max(g.max_x, r.pos.x());
    g.min_y = std::min(g.min_y, r.pos.y());
    g.max_y = std::max(g.max_y, r.pos.y());
  }
  const double pad = g.unit * 0.8;
  g.min_x -= pad;
  g.min_y -= pad;
  g.max_x += pad;
  g.max_y += pad;
  return g;
}

Eigen::Vector2d agent_offset(const MapGeometry& geo, std::size_t i, std::size_t n) {
  if (n <= 1) return {0.0, 0.0};
  // Golden-angle spiral: neighbours in the agent list land far apart.
  const double angle = static_cast<double>(i) * 2.399963229728653;
  const double radius = geo.unit * 0.17;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

double map_scale(const Workspace& ws) {
  return kUnitSize / map_geometry(ws).unit;
}

Workspace scaled_workspace(const Workspace& ws, double scale) {
  Workspace out = ws;
  for (auto& r : out.regions) r.pos *= scale;
  for (auto& e : out.edges) e.weight *= scale;
  out.cell_size *= scale;
  out.grid_origin *= scale;
  return out;
}

std::string map_svg(const Scenario& original, const MapOptions& opt) {
  Scenario s = original;
  s.workspace = scaled_workspace(original.workspace, map_scale(original.workspace));
  Writer w{s, opt, map_geometry(s.workspace), {}, {}};
  if (w.geo.cells)
    for (RegionId r = 0; r < s.workspace.regions.size(); ++r)
      w.cell_of[cell_key(s.workspace.regions[r].pos, w.geo.unit)] = r;

  w.defs();
  if (w.geo.cells) {
    w.floor();
    w.tints();
    w.edges();
  } else {
    w.edges();  // under the circles
    w.floor();
    w.tints();
  }
  w.belts();
  w.labels();
  // A picture draws every path, link and mark; the page's replay draws them from its data.
  const bool picture = opt.timeline != nullptr && !opt.replay;
  const bool replay = opt.timeline != nullptr && opt.replay;
  if (picture) {
    w.paths();
    w.static_links();
  }
  if (replay) w.replay_under_layers();
  w.starts();
  if (picture) w.marks();
  if (replay) w.replay_layers();
  double height = w.geo.max_y - w.geo.min_y;
  if (opt.standalone) height = w.legend(w.geo.max_y) - w.geo.min_y;

  const double width = w.geo.max_x - w.geo.min_x;
  const double scale = kTargetPixels / std::max(width, height);
  std::ostringstream out;
  if (opt.standalone) out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  // Inline in HTML the namespace is implied (and the page stays free of any URL).
  out << "<svg" << (opt.standalone ? " xmlns=\"http://www.w3.org/2000/svg\"" : "")
      << " class=\"cp-map\" viewBox=\"" << num(w.geo.min_x) << " " << num(w.geo.min_y) << " "
      << num(width) << " " << num(height) << "\"";
  if (opt.standalone)
    out << " width=\"" << std::lround(width * scale) << "\" height=\""
        << std::lround(height * scale) << "\"";
  out << " data-unit=\"" << num(w.geo.unit) << "\">\n";
  out << "<title>" << xml_escape(s.name) << ": workspace"
      << (opt.timeline ? " and motion paths" : "") << "</title>\n";
  if (opt.standalone)
    out << "<rect x=\"" << num(w.geo.min_x) << "\" y=\"" << num(w.geo.min_y) << "\" width=\""
        << num(width) << "\" height=\"" << num(height) << "\" fill=\"#ffffff\"/>\n";
  out << w.o.str() << "</svg>\n";
  return out.str();
}

}  // namespace couplet::report
