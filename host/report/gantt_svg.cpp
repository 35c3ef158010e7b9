#include "host/report/gantt_svg.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "host/report/style.h"
#include "host/util/text.h"

namespace couplet::report {
namespace {

constexpr double kLeft = 118.0;     // px: agent names
constexpr double kTop = 30.0;       // px: time axis
constexpr double kRow = 24.0;       // px per agent row
constexpr double kGroupRow = 20.0;  // px per group header
constexpr double kBar = 12.0;       // px bar height
constexpr double kBarTop = 9.0;     // px from the row's top
constexpr double kRight = 24.0;

// 1, 2 or 5 times a power of ten, at least `min`.
double nice_step(double min) {
  const double p = std::pow(10.0, std::floor(std::log10(std::max(min, 1e-9))));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= min) return m * p;
  return 10.0 * p;
}

// A Gantt mark's outline at (x, cy) and its paint.
struct MarkShape {
  std::string d;
  std::string style;
};

MarkShape mark_shape(const std::string& kind, double x, double cy) {
  const std::string colour = mark_color(kind);
  std::ostringstream d, style;
  if (kind == "break" || kind == "crash") {
    d << "M" << num(x - 6) << " " << num(cy - 6) << "l12 12m0 -12l-12 12";
    style << "stroke=\"" << colour << "\" stroke-width=\"3\" stroke-linecap=\"round\"";
  } else if (kind == "repair") {
    d << "M" << num(x - 5) << " " << num(cy) << "l4 4l7 -9";
    style << "fill=\"none\" stroke=\"" << colour
          << "\" stroke-width=\"2.5\" stroke-linecap=\"round\"";
  } else if (kind == "warning") {  // an outlined triangle, as a road sign
    d << "M" << num(x) << " " << num(cy - 7) << "l6 11h-12z";
    style << "fill=\"#fff\" stroke=\"" << colour << "\" stroke-width=\"2\"";
  } else if (kind == "model") {  // the bridge into another model: a diamond
    d << "M" << num(x) << " " << num(cy - 6) << "l5 6l-5 6l-5 -6z";
    style << "fill=\"" << colour << "\" stroke=\"#fff\"";
  } else {
    const double dir = kind == "return" ? 1.0 : -1.0;  // inherit ▲, return ▼
    d << "M" << num(x) << " " << num(cy + dir * 7) << "l6 " << num(-dir * 11) << "h-12z";
    style << "fill=\"" << colour << "\" stroke=\"#fff\"";
  }
  return {d.str(), style.str()};
}

}  // namespace

double gantt_scale(double duration) {
  if (duration <= 0.0) return 10.0;
  return std::max(1200.0 / duration, std::min(4.0, 3600.0 / duration));
}

std::string gantt_svg(const scenario::Scenario& s, const Timeline& tl, const GanttOptions& opt) {
  const double pps = opt.px_per_second > 0.0 ? opt.px_per_second : gantt_scale(tl.duration);
  auto x_of = [&](double t) { return kLeft + t * pps; };

  // Rows: a header per group, then its agents.
  std::vector<double> row_y(tl.agents.size(), 0.0);
  std::vector<std::pair<std::size_t, double>> headers;
  double y = kTop;
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    headers.push_back({g, y});
    y += kGroupRow;
    for (std::size_t i = 0; i < tl.agents.size(); ++i)
      if (tl.agents[i].group == g) {
        row_y[i] = y;
        y += kRow;
      }
  }
  const double rows_end = y;
  const double legend_y = rows_end + 40.0;
  const double height = opt.standalone ? legend_y + 18.0 : rows_end + 26.0;
  const double width = x_of(tl.duration) + kRight;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < tl.agents.size(); ++i) index[tl.agents[i].id] = i;

  std::ostringstream o;
  if (opt.standalone) o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg" << (opt.standalone ? " xmlns=\"http://www.w3.org/2000/svg\"" : "")
    << " class=\"cp-gantt\" width=\"" << num(width) << "\" height=\"" << num(height)
    << "\" viewBox=\"0 0 " << num(width) << " " << num(height) << "\" font-family=\"" << kFont
    << "\" data-left=\"" << num(kLeft) << "\" data-pps=\"" << num(pps) << "\" data-top=\""
    << num(kTop) << "\" data-bottom=\"" << num(rows_end) << "\"";
  if (opt.replay) {
    o << " data-row=\"" << num(kRow) << "\" data-rows=\"";
    for (std::size_t i = 0; i < row_y.size(); ++i) o << (i ? " " : "") << num(row_y[i]);
    o << "\"";
  }
  o << ">\n";
  o << "<title>" << xml_escape(s.name) << ": agent states over time</title>\n";
  o << "<rect width=\"" << num(width) << "\" height=\"" << num(height) << "\" fill=\"#ffffff\"/>\n";

  // Zebra rows and group headers.
  o << "<g class=\"rows\">\n";
  for (std::size_t i = 0; i < tl.agents.size(); ++i)
    if (i % 2 == 1)
      o << "<rect x=\"0\" y=\"" << num(row_y[i]) << "\" width=\"" << num(width) << "\" height=\""
        << num(kRow) << "\" fill=\"#f5f6f8\"/>\n";
  for (const auto& [g, hy] : headers)
    o << "<text class=\"group-name\" x=\"6\" y=\"" << num(hy + 14) << "\" font-size=\"11\" "
      << "font-weight=\"700\" fill=\"" << group_color(s, g) << "\">" << xml_escape(s.groups[g].name)
      << "</text><line x1=\"0\" x2=\"" << num(width) << "\" y1=\"" << num(hy + 0.5) << "\" y2=\""
      << num(hy + 0.5) << "\" stroke=\"#d0d4da\"/>\n";
  o << "</g>\n";

  // Time axis with a grid.
  const double step = nice_step(70.0 / pps);
  o << "<g class=\"axis\" font-size=\"10\" fill=\"#555\" text-anchor=\"middle\">\n";
  for (double t = 0.0; t <= tl.duration + 1e-9; t += step) {
    const double x = x_of(t);
    o << "<line x1=\"" << num(x) << "\" x2=\"" << num(x) << "\" y1=\"" << num(kTop - 4)
      << "\" y2=\"" << num(rows_end) << "\" stroke=\"#e3e6ea\"/><text x=\"" << num(x) << "\" y=\""
      << num(kTop - 9) << "\">" << format_number(t, 2) << "</text><text x=\"" << num(x) << "\" y=\""
      << num(rows_end + 16) << "\">" << format_number(t, 2) << "</text>\n";
  }
  o << "<text x=\"" << num(kLeft - 8) << "\" y=\"" << num(kTop - 9)
    << "\" text-anchor=\"end\">t (s)</text>\n</g>\n";

  // Agent names.
  o << "<g class=\"names\" font-size=\"12\">\n";
  for (std::size_t i = 0; i < tl.agents.size(); ++i) {
    const auto& a = tl.agents[i];
    o << "<rect x=\"14\" y=\"" << num(row_y[i] + kBarTop + 1) << "\" width=\"10\" height=\"10\" "
      << "rx=\"2\" fill=\"" << group_color(s, a.group) << "\"/><text class=\"agent-name\" "
      << "data-agent=\"" << xml_escape(a.id) << "\" x=\"30\" y=\"" << num(row_y[i] + kBarTop + 10)
      << "\" fill=\"#222\">" << xml_escape(a.id) << "</text>\n";
  }
  o << "</g>\n";

  // State segments and their labels. On the page (replay) one path per agent and state, whose
  // tooltips the script writes from its data; in a picture one rect with a title each.
  o << "<g class=\"segments\">\n";
  for (std::size_t i = 0; i < tl.agents.size(); ++i) {
    const auto& a = tl.agents[i];
    if (opt.replay) {
      std::map<AgentState, std::ostringstream> bars;
      for (const auto& sg : a.segments) {
        const double w = std::max((sg.t1 - sg.t0) * pps, 0.0);
        bars[sg.state] << "M" << num(x_of(sg.t0)) << " " << num(row_y[i] + kBarTop) << "h" << num(w)
                       << "v" << num(kBar) << "h" << num(-w) << "z";
      }
      for (const auto& [state, d] : bars)
        o << "<path class=\"segs\" data-agent=\"" << xml_escape(a.id) << "\" data-state=\""
          << to_string(state) << "\" fill=\"" << state_color(s, a.group, state) << "\""
          << (state == AgentState::kNormal ? " fill-opacity=\"0.4\"" : "") << " d=\"" << d.str()
          << "\"/>\n";
      continue;
    }
    for (const auto& sg : a.segments) {
      const bool normal = sg.state == AgentState::kNormal;
      const double x0 = x_of(sg.t0), w = std::max((sg.t1 - sg.t0) * pps, 0.0);
      std::string tip = a.id + " " + to_string(sg.state) + " " + format_number(sg.t0, 2) + "–" +
                        format_seconds(sg.t1);
      if (!sg.partners.empty())
        tip += (sg.state == AgentState::kLocked ? " serving " : " helped by ") +
               join(sg.partners, ", ");
      o << "<rect class=\"seg\" data-agent=\"" << xml_escape(a.id) << "\" data-state=\""
        << to_string(sg.state) << "\" data-t0=\"" << num(sg.t0) << "\" data-t1=\"" << num(sg.t1)
        << "\" x=\"" << num(x0) << "\" y=\"" << num(row_y[i] + kBarTop) << "\" width=\"" << num(w)
        << "\" height=\"" << num(kBar) << "\" fill=\"" << state_color(s, a.group, sg.state) << "\""
        << (normal ? " fill-opacity=\"0.4\"" : "") << "><title>" << xml_escape(tip)
        << "</title></rect>\n";
    }
  }
  o << "</g>\n";

  // Fig. 3's ids, one per collaboration: on a helper's row the requester at its election, on a
  // requester's row the helpers that replied, at the start of that request. A label that would
  // run into the previous one on its row is left to the segment's tooltip.
  struct Label {
    double t;
    std::string text;
    bool helper;
  };
  std::vector<std::vector<Label>> labels(tl.agents.size());
  std::map<std::pair<std::string, long long>, std::pair<double, std::vector<std::string>>> asks;
  for (const auto& g : tl.engagements) {
    auto h = index.find(g.helper);
    if (h != index.end()) labels[h->second].push_back({g.t0, g.requester, true});
    auto& ask =
        asks.try_emplace({g.requester, g.request}, g.t0, std::vector<std::string>{}).first->second;
    ask.first = std::min(ask.first, g.t0);
    if (g.t_reply != kNever &&
        std::find(ask.second.begin(), ask.second.end(), g.helper) == ask.second.end())
      ask.second.push_back(g.helper);
  }
  for (const auto& [key, ask] : asks) {
    auto r = index.find(key.first);
    if (r != index.end() && !ask.second.empty())
      labels[r->second].push_back({ask.first, join(ask.second, ","), false});
  }
  o << "<g class=\"seg-labels\" font-size=\"8.5\">\n";
  for (std::size_t i = 0; i < tl.agents.size(); ++i) {
    auto& row = labels[i];
    std::stable_sort(row.begin(), row.end(),
                     [](const Label& a, const Label& b) { return a.t < b.t; });
    // Labels of one instant become one.
    std::vector<Label> merged;
    for (const auto& l : row) {
      if (!merged.empty() && merged.back().t == l.t && merged.back().helper == l.helper) {
        if (("," + merged.back().text + ",").find("," + l.text + ",") == std::string::npos)
          merged.back().text += "," + l.text;
      } else {
        merged.push_back(l);
      }
    }
    double free_from = -1e9;
    std::ostringstream helpers, requesters;  // the page's compact form: one group per row
    for (const auto& l : merged) {
      const double x = x_of(l.t) + 1;
      if (x < free_from) continue;
      free_from = x + 5.2 * static_cast<double>(l.text.size()) + 3;
      if (opt.replay) {
        (l.helper ? helpers : requesters)
            << "<text x=\"" << num(x) << "\">" << xml_escape(l.text) << "</text>";
        continue;
      }
      o << "<text class=\"seg-label\" data-agent=\"" << xml_escape(tl.agents[i].id)
        << "\" data-t=\"" << num(l.t) << "\" x=\"" << num(x) << "\" y=\""
        << num(row_y[i] + kBarTop - 1.5) << "\" fill=\"" << (l.helper ? "#111" : kRequestingColor)
        << "\">" << xml_escape(l.text) << "</text>\n";
    }
    for (const auto& [texts, fill] :
         {std::pair{helpers.str(), "#111"}, std::pair{requesters.str(), kRequestingColor}})
      if (!texts.empty())
        o << "<g class=\"seg-labels-row\" data-agent=\"" << xml_escape(tl.agents[i].id)
          << "\" transform=\"translate(0 " << num(row_y[i] + kBarTop - 1.5) << ")\" fill=\"" << fill
          << "\">" << texts << "</g>\n";
  }
  o << "</g>\n";

  // Ties at each Reply: helper row to requester row.
  o << "<g class=\"ties\" stroke=\"" << kLinkColor
    << "\" stroke-width=\"1\" stroke-opacity=\"0.6\">\n";
  std::ostringstream ties;
  for (const auto& g : tl.engagements) {
    auto r = index.find(g.requester), h = index.find(g.helper);
    if (r == index.end() || h == index.end() || g.t_reply == kNever) continue;
    const double x = x_of(g.t_reply);
    const double y1 = row_y[h->second] + kBarTop + kBar / 2,
                 y2 = row_y[r->second] + kBarTop + kBar / 2;
    if (opt.replay) {
      ties << "M" << num(x) << " " << num(y1) << "V" << num(y2);
      continue;
    }
    o << "<line class=\"tie\" data-requester=\"" << xml_escape(g.requester) << "\" data-helper=\""
      << xml_escape(g.helper) << "\" x1=\"" << num(x) << "\" x2=\"" << num(x) << "\" y1=\""
      << num(y1) << "\" y2=\"" << num(y2) << "\"><title>" << xml_escape(g.helper) << " replies to "
      << xml_escape(g.requester) << " at " << format_seconds(g.t_reply) << "</title></line>\n";
  }
  if (!ties.str().empty()) o << "<path class=\"ties\" d=\"" << ties.str() << "\"/>\n";
  o << "</g>\n";

  // Failures, warnings, repairs, inheritances, model switches and returns: in a picture one
  // element with a title each, on the page one path per agent and kind.
  o << "<g class=\"marks\">\n";
  for (std::size_t i = 0; i < tl.agents.size(); ++i) {
    std::map<std::string, std::pair<std::string, std::string>> shapes;  // kind → d, style
    for (const auto& m : tl.agents[i].marks) {
      const MarkShape shape = mark_shape(m.kind, x_of(m.t), row_y[i] + kBarTop + kBar / 2);
      if (opt.replay) {
        auto& [d, style] = shapes[m.kind];
        d += shape.d;
        style = shape.style;
        continue;
      }
      o << "<g class=\"mark\" data-kind=\"" << m.kind << "\" data-agent=\""
        << xml_escape(tl.agents[i].id) << "\" data-t=\"" << num(m.t) << "\"><title>"
        << format_seconds(m.t) << ": " << xml_escape(m.text) << "</title><path d=\"" << shape.d
        << "\" " << shape.style << "/></g>\n";
    }
    for (const auto& [kind, shape] : shapes)
      o << "<path class=\"mark\" data-kind=\"" << kind << "\" data-agent=\""
        << xml_escape(tl.agents[i].id) << "\" d=\"" << shape.first << "\" " << shape.second
        << "/>\n";
  }
  o << "</g>\n";

  if (opt.standalone) {
    // A key for the picture on its own (the page has its legend beside the map).
    o << "<g class=\"legend\" font-size=\"11\" fill=\"#333\">";
    double x = 14.0;
    for (std::size_t k = 1; k < kStateCount; ++k) {
      const auto st = static_cast<AgentState>(k);
      o << "<rect x=\"" << num(x) << "\" y=\"" << num(legend_y - 9)
        << "\" width=\"18\" height=\"10\" "
        << "fill=\"" << state_color(s, 0, st) << "\"/><text x=\"" << num(x + 23) << "\" y=\""
        << num(legend_y) << "\">" << state_label(st) << "</text>";
      x += 34.0 + 6.3 * static_cast<double>(std::string(state_label(st)).size());
    }
    o << "<text x=\"" << num(x) << "\" y=\"" << num(legend_y)
      << "\">normal: the group's colour · ids: requester served / helpers that replied · red tie: "
         "a "
         "Reply · ✕ failure △ warning ✓ repair ▲ inherit ◆ model ▼ return</text></g>\n";
  }
  if (opt.replay)
    o << "<rect id=\"cp-gantt-col\" x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\""
      << num(std::max(tl.tick * pps, 2.0)) << "\" height=\"" << num(rows_end - kTop) << "\" fill=\""
      << kLinkColor << "\" fill-opacity=\"0.18\" pointer-events=\"none\"/>"
      << "<line id=\"cp-gantt-cursor\" x1=\"" << num(kLeft) << "\" x2=\"" << num(kLeft)
      << "\" y1=\"" << num(kTop - 4) << "\" y2=\"" << num(rows_end) << "\" stroke=\"" << kLinkColor
      << "\" stroke-width=\"1.5\" pointer-events=\"none\"/>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace couplet::report
