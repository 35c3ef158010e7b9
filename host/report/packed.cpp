#include "host/report/packed.h"

#include <cmath>
#include <iterator>
#include <map>

#include "host/report/map_svg.h"
#include "host/report/style.h"
#include "host/util/text.h"

namespace couplet::report {
namespace {

using Json = nlohmann::json;

bool whole_ticks(double t, double tick) {
  const double k = t / tick;
  return std::isfinite(k) && std::abs(k - std::round(k)) < 1e-6;
}

// Legs as [gap, duration, to] with `from` the previous leg's `to` (the start for the first) and
// gap the time since the previous arrival; a leg starting elsewhere (a restart) is
// [gap, -duration - 1, from, to].
Json packed_legs(const AgentTimeline& a, double q) {
  Json out = Json::array();
  scenario::RegionId prev_to = a.start;
  long long prev_t1 = 0;
  for (const Leg& l : a.legs) {
    const long long t0 = std::llround(l.t0 / q);
    const long long t1 = std::max(t0, std::llround(l.t1 / q));
    out.push_back(t0 - prev_t1);
    if (l.from == prev_to) {
      out.push_back(t1 - t0);
    } else {
      out.push_back(-(t1 - t0) - 1);
      out.push_back(l.from);
    }
    out.push_back(l.to);
    prev_to = l.to;
    prev_t1 = t1;
  }
  return out;
}

// The group whose model a leg runs, as [leg index, group] at each change from the agent's own.
Json packed_leg_models(const AgentTimeline& a) {
  Json out = Json::array();
  std::size_t model = a.group;
  for (std::size_t k = 0; k < a.legs.size(); ++k)
    if (a.legs[k].model != model) {
      model = a.legs[k].model;
      out.push_back({k, model});
    }
  return out;
}

Json packed_agent(const scenario::Scenario& s, const Timeline& tl, const MapGeometry& geo,
                  std::size_t i, double q) {
  const AgentTimeline& a = tl.agents[i];
  const Eigen::Vector2d off = agent_offset(geo, i, tl.agents.size());
  // Segments as [t0 since the previous t0, state]; each ends where the next begins.
  Json segs = Json::array(), partners = Json::array(), marks = Json::array();
  long long prev = 0;
  for (std::size_t k = 0; k < a.segments.size(); ++k) {
    const auto& sg = a.segments[k];
    const long long t0 = std::llround(sg.t0 / q);
    segs.push_back(t0 - prev);
    segs.push_back(static_cast<int>(sg.state));
    prev = t0;
    if (!sg.partners.empty()) partners.push_back({k, join(sg.partners, ", ")});
  }
  // Marks as [t since the previous mark, kind index, tooltip line].
  prev = 0;
  for (const Mark& m : a.marks) {
    const long long t = std::llround(m.t / q);
    std::size_t kind = 0;
    while (kind < std::size(kMarkKinds) && m.kind != kMarkKinds[kind]) ++kind;
    marks.push_back(t - prev);
    marks.push_back(kind);
    marks.push_back(m.text);
    prev = t;
  }
  return {{"id", a.id},
          {"group", a.group},
          {"color", group_color(s, a.group)},
          {"start", a.start},
          {"off", {off.x(), off.y()}},
          {"legs", packed_legs(a, q)},
          {"lm", packed_leg_models(a)},
          {"segs", segs},
          {"partners", partners},
          {"marks", marks}};
}

// Engagements as [requester, helper, t0 since the previous t0, reply after t0 (-1: none),
// release after t0]; a requester of -1 names an agent the scenario does not know (never shown).
Json packed_links(const Timeline& tl, double q) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < tl.agents.size(); ++i) index[tl.agents[i].id] = i;
  Json out = Json::array();
  long long prev = 0;
  for (const auto& g : tl.engagements) {
    auto r = index.find(g.requester), h = index.find(g.helper);
    const bool known = r != index.end() && h != index.end();
    const long long t0 = std::llround(g.t0 / q);
    out.push_back(known ? static_cast<long long>(r->second) : -1LL);
    out.push_back(known ? static_cast<long long>(h->second) : -1LL);
    out.push_back(t0 - prev);
    out.push_back(g.t_reply == kNever ? -1LL : std::max(0LL, std::llround(g.t_reply / q) - t0));
    out.push_back(std::max(0LL, std::llround(g.t1 / q) - t0));
    prev = t0;
  }
  return out;
}

}  // namespace

double time_quantum(const Timeline& tl) {
  const double tick = tl.tick;
  if (!(tick > 0.0)) return 0.001;
  bool whole = whole_ticks(tl.duration, tick);
  for (const auto& a : tl.agents) {
    for (const Leg& l : a.legs) whole = whole && whole_ticks(l.t0, tick) && whole_ticks(l.t1, tick);
    for (const auto& sg : a.segments) whole = whole && whole_ticks(sg.t0, tick);
    for (const Mark& m : a.marks) whole = whole && whole_ticks(m.t, tick);
  }
  for (const auto& g : tl.engagements)
    whole = whole && whole_ticks(g.t0, tick) && whole_ticks(g.t1, tick) &&
            (g.t_reply == kNever || whole_ticks(g.t_reply, tick));
  return whole ? tick : 0.001;
}

Json replay_data(const scenario::Scenario& s, const Timeline& tl) {
  // The map's drawing units, so the script places markers exactly on the drawn map.
  const scenario::Workspace ws = scaled_workspace(s.workspace, map_scale(s.workspace));
  const MapGeometry geo = map_geometry(ws);
  const double q = time_quantum(tl);
  Json d;
  d["format"] = 2;
  d["q"] = q;
  d["duration"] = tl.duration;
  d["tick"] = tl.tick > 0.0 ? tl.tick : 1.0;
  d["unit"] = geo.unit;
  d["regions"] = Json::array();
  for (const auto& r : ws.regions) d["regions"].push_back({r.id, r.pos.x(), r.pos.y()});
  d["states"] = Json::array();
  for (std::size_t k = 0; k < kStateCount; ++k) {
    const auto st = static_cast<AgentState>(k);
    d["states"].push_back(
        {to_string(st), st == AgentState::kNormal ? std::string() : state_color(s, 0, st)});
  }
  d["groups"] = Json::array();
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    d["groups"].push_back({s.groups[g].name, group_color(s, g)});
  d["kinds"] = Json::array();
  for (const char* kind : kMarkKinds) d["kinds"].push_back({kind, mark_color(kind)});
  d["agents"] = Json::array();
  for (std::size_t i = 0; i < tl.agents.size(); ++i)
    d["agents"].push_back(packed_agent(s, tl, geo, i, q));
  d["links"] = packed_links(tl, q);
  return d;
}

}  // namespace couplet::report
