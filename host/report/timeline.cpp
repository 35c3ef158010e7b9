#include "host/report/timeline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>

namespace couplet::report {
namespace {

using Json = nlohmann::json;
using scenario::RegionId;

const std::string& str(const Json& e, const char* key) {
  static const std::string empty;
  auto it = e.find(key);
  return (it != e.end() && it->is_string()) ? it->get_ref<const std::string&>() : empty;
}

long long integer(const Json& e, const char* key, long long fallback) {
  auto it = e.find(key);
  return (it != e.end() && it->is_number_integer()) ? it->get<long long>() : fallback;
}

std::vector<std::string> strings(const Json& e, const char* key) {
  std::vector<std::string> out;
  auto it = e.find(key);
  if (it == e.end()) return out;
  if (it->is_string()) out.push_back(it->get<std::string>());
  if (it->is_array())
    for (const auto& v : *it)
      if (v.is_string()) out.push_back(v.get<std::string>());
  return out;
}

struct Pending {
  double t = 0.0;
  RegionId from = 0;
};

// Per agent, what the trace has said so far.
struct Tracker {
  std::string mode = "normal";
  bool broken = false;
  bool crashed = false;
  bool inheriting = false;
  RegionId at = 0;
  std::optional<Pending> moving;

  [[nodiscard]] AgentState shown() const {
    if (crashed || mode == "crashed") return AgentState::kCrashed;
    if (broken || mode == "broken") return AgentState::kBroken;
    if (mode == "requesting") return AgentState::kRequesting;
    if (mode == "locked") return AgentState::kLocked;
    if (inheriting || mode == "inheriting") return AgentState::kInheriting;
    return AgentState::kNormal;
  }
};

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (!s.empty() && std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

// The segment of `a` containing t, preferring one in `state` when t is on a boundary.
StateSegment* segment_for(AgentTimeline& a, double t, AgentState state) {
  for (auto& s : a.segments)
    if (s.state == state && s.t0 <= t && t <= s.t1) return &s;
  return nullptr;
}

}  // namespace

const char* to_string(AgentState state) {
  switch (state) {
    case AgentState::kNormal:
      return "normal";
    case AgentState::kRequesting:
      return "requesting";
    case AgentState::kLocked:
      return "locked";
    case AgentState::kBroken:
      return "broken";
    case AgentState::kInheriting:
      return "inheriting";
    case AgentState::kCrashed:
      return "crashed";
  }
  return "normal";
}

Timeline build_timeline(const scenario::Scenario& sc, const std::vector<Json>& events) {
  Timeline tl;
  tl.tick = sc.run.tick;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t g = 0; g < sc.groups.size(); ++g)
    for (const auto& a : sc.groups[g].agents) {
      index[a.id] = tl.agents.size();
      AgentTimeline at;
      at.id = a.id;
      at.group = g;
      at.start = a.start;
      tl.agents.push_back(std::move(at));
    }
  std::vector<Tracker> track(tl.agents.size());
  for (std::size_t i = 0; i < tl.agents.size(); ++i) {
    track[i].at = tl.agents[i].start;
    tl.agents[i].segments.push_back({0.0, 0.0, AgentState::kNormal, {}});
    tl.agents[i].models.push_back({0.0, tl.agents[i].group, tl.agents[i].id});
  }
  auto group_named = [&](const Json& e) -> std::optional<std::size_t> {
    auto it = e.find("model");
    if (it == e.end()) return std::nullopt;
    if (it->is_number_integer() && it->get<long long>() >= 0 &&
        static_cast<std::size_t>(it->get<long long>()) < sc.groups.size())
      return static_cast<std::size_t>(it->get<long long>());
    if (it->is_string())
      for (std::size_t g = 0; g < sc.groups.size(); ++g)
        if (sc.groups[g].name == it->get<std::string>()) return g;
    return std::nullopt;
  };
  for (const auto& e : events) {
    if (e.is_object() && e.contains("t") && e["t"].is_number())
      tl.duration = std::max(tl.duration, e["t"].get<double>());
  }

  // (requester, helper, request) → engagement; open ones have t1 = NaN.
  std::map<std::tuple<std::string, std::string, long long>, std::size_t> engaged;
  auto engagement = [&](const std::string& r, const std::string& h, long long req,
                        double t) -> Engagement& {
    auto key = std::make_tuple(r, h, req);
    auto it = engaged.find(key);
    if (it == engaged.end() || !std::isnan(tl.engagements[it->second].t1)) {
      tl.engagements.push_back({r, h, req, {}, t, kNever, std::nan("")});
      engaged[key] = tl.engagements.size() - 1;
      return tl.engagements.back();
    }
    return tl.engagements[it->second];
  };
  auto release = [&](double t, const auto& match) {
    for (auto& g : tl.engagements)
      if (std::isnan(g.t1) && match(g)) g.t1 = t;
  };

  for (const auto& e : events) {
    if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) continue;
    auto ai = index.find(str(e, "agent"));
    if (ai == index.end()) continue;
    const double t = e["t"].get<double>();
    AgentTimeline& a = tl.agents[ai->second];
    Tracker& tr = track[ai->second];
    const std::string& ev = str(e, "event");
    const auto region = sc.workspace.find(str(e, "region"));
    if (ev == "boot") {
      const bool restart = e.value("restart", false) == true;
      if (region) {
        tr.at = *region;
        if (!restart) a.start = *region;
      }
      if (!str(e, "mode").empty()) tr.mode = str(e, "mode");
      if (restart) {
        // A restart runs its own model again (failures contract).
        tr.crashed = tr.broken = tr.inheriting = false;
        a.models.push_back({t, a.group, a.id});
      }
    } else if (ev == "model") {
      if (const auto g = group_named(e)) {
        std::string task = str(e, "task");
        if (task.empty()) task = *g == a.group ? a.id : a.models.back().task;
        a.models.push_back({t, *g, task});
        const bool own = task == a.id;
        std::string text = a.id + (own ? " is back in its own model (" + sc.groups[*g].name + ")"
                                       : " enters the " + sc.groups[*g].name + " model to run " +
                                             task + "'s task");
        a.marks.push_back({t, "model", text});
        if (!own) tr.inheriting = true;
      }
    } else if (ev == "warning") {
      // One mark per failure: the broadcaster's (every agent traces the Warning it received).
      if (e.value("sent", true) == true) {
        const std::string& failed = str(e, "failed");
        std::string text = failed == a.id || failed.empty()
                               ? a.id + " broadcasts a Warning: it is down"
                               : a.id + " broadcasts a Warning for " + failed;
        if (!str(e, "kind").empty()) text += " (" + str(e, "kind") + ")";
        a.marks.push_back({t, "warning", text});
      }
    } else if (ev == "depart") {
      tr.moving = Pending{t, region.value_or(tr.at)};
    } else if (ev == "arrive") {
      const RegionId to = region.value_or(tr.at);
      const std::size_t model = a.models.back().group;
      if (tr.moving)
        a.legs.push_back({tr.moving->t, t, tr.moving->from, to, model});
      else if (to != tr.at)
        a.legs.push_back({t, t, tr.at, to, model});
      tr.moving.reset();
      tr.at = to;
      if (e.value("accepting", false) == true) ++a.accepting_visits;
    } else if (ev == "mode") {
      if (!str(e, "mode").empty()) tr.mode = str(e, "mode");
    } else if (ev == "break") {
      tr.broken = true;
      a.marks.push_back({t, "break", a.id + " breaks down"});
    } else if (ev == "crash") {
      tr.crashed = true;
      a.marks.push_back({t, "crash", a.id + " crashes"});
      release(t, [&](const Engagement& g) { return g.helper == a.id; });
    } else if (ev == "repair") {
      tr.broken = tr.crashed = false;
      a.marks.push_back({t, "repair", a.id + " is repaired"});
    } else if (ev == "inherit") {
      tr.inheriting = true;
      const std::string& task = str(e, "task").empty() ? str(e, "failed") : str(e, "task");
      std::string text = a.id + " inherits the task of " + task;
      if (!str(e, "model").empty()) text += " (" + str(e, "model") + ")";
      a.marks.push_back({t, "inherit", text});
    } else if (ev == "return") {
      tr.inheriting = false;
      const bool repaired = str(e, "role") == "repaired";
      std::string text =
          repaired ? a.id + " announces its return to its own task" : a.id + " returns";
      if (!repaired && !str(e, "model").empty()) text += " to " + str(e, "model");
      a.marks.push_back({t, "return", text});
    } else if (ev == "elected") {
      if (!str(e, "requester").empty()) {
        Engagement& g = engagement(str(e, "requester"), a.id, integer(e, "request", -1), t);
        g.t0 = std::min(g.t0, t);
        for (const auto& p : strings(e, "prop")) add_unique(g.props, p);
      }
    } else if (ev == "reply") {
      if (!str(e, "requester").empty()) {
        Engagement& g = engagement(str(e, "requester"), a.id, integer(e, "request", -1), t);
        g.t_reply = std::min(g.t_reply, t);
        for (const auto& p : strings(e, "prop")) add_unique(g.props, p);
      }
    } else if (ev == "replied") {
      if (!str(e, "helper").empty()) {
        Engagement& g = engagement(a.id, str(e, "helper"), integer(e, "request", -1), t);
        g.t_reply = std::min(g.t_reply, t);
        for (const auto& p : strings(e, "prop")) add_unique(g.props, p);
      }
    } else if (ev == "confirm") {
      const long long req = integer(e, "request", -1);
      release(t, [&](const Engagement& g) {
        return g.requester == a.id && (req < 0 || g.request == req);
      });
    } else if (ev == "confirmed") {
      const long long req = integer(e, "request", -1);
      const std::string& r = str(e, "requester");
      release(t, [&](const Engagement& g) {
        return g.helper == a.id && (r.empty() || g.requester == r) && (req < 0 || g.request == req);
      });
    } else if (ev == "unlock") {
      release(t, [&](const Engagement& g) { return g.helper == a.id; });
    }
    const AgentState now = tr.shown();
    StateSegment& cur = a.segments.back();
    if (now != cur.state) {
      cur.t1 = t;
      a.segments.push_back({t, t, now, {}});
    }
  }

  for (auto& a : tl.agents) {
    a.segments.back().t1 = std::max(tl.duration, a.segments.back().t0);
    // Several changes at one instant leave empty segments: the state after the instant counts.
    // The last one stays even when empty, so the state at the end of the run is known.
    std::vector<StateSegment> merged;
    for (std::size_t k = 0; k < a.segments.size(); ++k) {
      const StateSegment& s = a.segments[k];
      if (s.t1 <= s.t0 && k + 1 < a.segments.size()) continue;
      if (!merged.empty() && merged.back().state == s.state)
        merged.back().t1 = s.t1;
      else
        merged.push_back(s);
    }
    for (std::size_t k = 1; k < merged.size(); ++k) merged[k].t0 = merged[k - 1].t1;
    a.segments = std::move(merged);
  }
  for (auto& g : tl.engagements)
    if (std::isnan(g.t1)) g.t1 = tl.duration;

  // Fig. 3's labels: whom each locked section serves, who answered each requesting section.
  std::unordered_map<std::string, AgentTimeline*> by_id;
  for (auto& a : tl.agents) by_id[a.id] = &a;
  for (const auto& g : tl.engagements) {
    auto h = by_id.find(g.helper);
    if (h != by_id.end())
      if (StateSegment* s = segment_for(*h->second, g.t0, AgentState::kLocked))
        add_unique(s->partners, g.requester);
    auto r = by_id.find(g.requester);
    if (r != by_id.end() && g.t_reply != kNever)
      if (StateSegment* s = segment_for(*r->second, g.t_reply, AgentState::kRequesting))
        add_unique(s->partners, g.helper);
  }
  return tl;
}

Eigen::Vector2d position_at(const AgentTimeline& a, const scenario::Workspace& ws, double t) {
  auto it = std::upper_bound(a.legs.begin(), a.legs.end(), t,
                             [](double x, const Leg& l) { return x < l.t0; });
  if (it == a.legs.begin()) return ws.regions[a.start].pos;
  const Leg& l = *std::prev(it);
  if (t >= l.t1 || l.t1 <= l.t0) return ws.regions[l.to].pos;
  const double f = (t - l.t0) / (l.t1 - l.t0);
  return ws.regions[l.from].pos + f * (ws.regions[l.to].pos - ws.regions[l.from].pos);
}

AgentState state_at(const AgentTimeline& a, double t) {
  auto it = std::upper_bound(a.segments.begin(), a.segments.end(), t,
                             [](double x, const StateSegment& s) { return x < s.t0; });
  if (it == a.segments.begin()) return AgentState::kNormal;
  return std::prev(it)->state;
}

const ModelSpan& model_at(const AgentTimeline& a, double t) {
  auto it = std::upper_bound(a.models.begin(), a.models.end(), t,
                             [](double x, const ModelSpan& m) { return x < m.t; });
  return it == a.models.begin() ? a.models.front() : *std::prev(it);
}

}  // namespace couplet::report
