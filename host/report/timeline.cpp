#include "host/report/timeline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>

namespace couplet::report {
namespace {

using scenario::RegionId;

struct Pending {
  double t = 0.0;
  RegionId from = 0;
};

// Per agent, what the trace has said so far.
struct Tracker {
  trace::Mode mode = trace::Mode::kNormal;
  bool broken = false;
  bool crashed = false;
  bool inheriting = false;
  RegionId at = 0;
  std::optional<Pending> moving;

  [[nodiscard]] AgentState shown() const {
    if (crashed || mode == trace::Mode::kCrashed) return AgentState::kCrashed;
    if (broken || mode == trace::Mode::kBroken) return AgentState::kBroken;
    if (mode == trace::Mode::kRequesting) return AgentState::kRequesting;
    if (mode == trace::Mode::kLocked) return AgentState::kLocked;
    if (inheriting || mode == trace::Mode::kInheriting) return AgentState::kInheriting;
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

long long request_of(const std::optional<std::uint32_t>& r) {
  return r ? *r : -1;
}

// Reads the events into a timeline, one agent's event at a time.
class Builder {
 public:
  Builder(const scenario::Scenario& sc, Timeline& tl) : sc_(sc), tl_(tl) {
    for (std::size_t g = 0; g < sc.groups.size(); ++g)
      for (const auto& a : sc.groups[g].agents) {
        index_[a.id] = tl.agents.size();
        AgentTimeline at;
        at.id = a.id;
        at.group = g;
        at.start = a.start;
        tl.agents.push_back(std::move(at));
      }
    track_.resize(tl.agents.size());
    for (std::size_t i = 0; i < tl.agents.size(); ++i) {
      track_[i].at = tl.agents[i].start;
      tl.agents[i].segments.push_back({0.0, 0.0, AgentState::kNormal, {}});
      tl.agents[i].models.push_back({0.0, tl.agents[i].group, tl.agents[i].id});
    }
  }

  void read(const trace::Event& e) {
    auto ai = index_.find(e.agent);
    if (ai == index_.end()) return;
    AgentTimeline& a = tl_.agents[ai->second];
    Tracker& tr = track_[ai->second];
    std::visit([&](const auto& b) { on(e.t, a, tr, b); }, e.body);
    const AgentState now = tr.shown();
    StateSegment& cur = a.segments.back();
    if (now != cur.state) {
      cur.t1 = e.t;
      a.segments.push_back({e.t, e.t, now, {}});
    }
  }

 private:
  std::optional<std::size_t> group_named(const std::string& name) const {
    for (std::size_t g = 0; g < sc_.groups.size(); ++g)
      if (sc_.groups[g].name == name) return g;
    return std::nullopt;
  }

  // (requester, helper, request) → engagement; open ones have t1 = NaN.
  Engagement& engagement(const std::string& r, const std::string& h, long long req, double t) {
    auto key = std::make_tuple(r, h, req);
    auto it = engaged_.find(key);
    if (it == engaged_.end() || !std::isnan(tl_.engagements[it->second].t1)) {
      tl_.engagements.push_back({r, h, req, {}, t, kNever, std::nan("")});
      engaged_[key] = tl_.engagements.size() - 1;
      return tl_.engagements.back();
    }
    return tl_.engagements[it->second];
  }

  template <class Match>
  void release(double t, const Match& match) {
    for (auto& g : tl_.engagements)
      if (std::isnan(g.t1) && match(g)) g.t1 = t;
  }

  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Boot& b) {
    const auto region = sc_.workspace.find(b.region);
    if (region) {
      tr.at = *region;
      if (!b.restart) a.start = *region;
    }
    tr.mode = b.mode;
    if (b.restart) {
      // A restart runs its own model again (failures contract).
      tr.crashed = tr.broken = tr.inheriting = false;
      a.models.push_back({t, a.group, a.id});
    }
  }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::ModelSwitch& m) {
    const auto g = group_named(m.model);
    if (!g) return;
    std::string task = m.task.value_or("");
    if (task.empty()) task = *g == a.group ? a.id : a.models.back().task;
    a.models.push_back({t, *g, task});
    const bool own = task == a.id;
    std::string text =
        a.id + (own ? " is back in its own model (" + sc_.groups[*g].name + ")"
                    : " enters the " + sc_.groups[*g].name + " model to run " + task + "'s task");
    a.marks.push_back({t, "model", text});
    if (!own) tr.inheriting = true;
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Warning& w) {
    // One mark per failure: the broadcaster's (every agent traces the Warning it received).
    if (!w.sent) return;
    const std::string failed = w.failed.value_or("");
    std::string text = failed == a.id || failed.empty()
                           ? a.id + " broadcasts a Warning: it is down"
                           : a.id + " broadcasts a Warning for " + failed;
    text += std::string(" (") + wire::to_string(w.kind) + ")";
    a.marks.push_back({t, "warning", text});
  }
  void on(double t, AgentTimeline&, Tracker& tr, const trace::Depart& d) {
    tr.moving = Pending{t, sc_.workspace.find(d.region).value_or(tr.at)};
  }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Arrive& r) {
    const RegionId to = sc_.workspace.find(r.region).value_or(tr.at);
    const std::size_t model = a.models.back().group;
    if (tr.moving)
      a.legs.push_back({tr.moving->t, t, tr.moving->from, to, model});
    else if (to != tr.at)
      a.legs.push_back({t, t, tr.at, to, model});
    tr.moving.reset();
    tr.at = to;
    if (r.accepting) ++a.accepting_visits;
  }
  void on(double, AgentTimeline&, Tracker& tr, const trace::ModeChange& m) { tr.mode = m.mode; }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Break&) {
    tr.broken = true;
    a.marks.push_back({t, "break", a.id + " breaks down"});
  }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Crash&) {
    tr.crashed = true;
    a.marks.push_back({t, "crash", a.id + " crashes"});
    release(t, [&](const Engagement& g) { return g.helper == a.id; });
  }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Repair&) {
    tr.broken = tr.crashed = false;
    a.marks.push_back({t, "repair", a.id + " is repaired"});
  }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Inherit& i) {
    tr.inheriting = true;
    const std::string task = i.task.value_or(i.failed.value_or(""));
    std::string text = a.id + " inherits the task of " + task;
    if (!i.model.empty()) text += " (" + i.model + ")";
    a.marks.push_back({t, "inherit", text});
  }
  void on(double t, AgentTimeline& a, Tracker& tr, const trace::Return& r) {
    tr.inheriting = false;
    const bool repaired = r.role == wire::ReturnRole::kRepaired;
    std::string text =
        repaired ? a.id + " announces its return to its own task" : a.id + " returns";
    if (!repaired && !r.model.empty()) text += " to " + r.model;
    a.marks.push_back({t, "return", text});
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Elected& e) {
    if (!e.requester) return;
    Engagement& g = engagement(*e.requester, a.id, request_of(e.request), t);
    g.t0 = std::min(g.t0, t);
    add_unique(g.props, e.prop);
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Reply& r) {
    if (!r.requester) return;
    Engagement& g = engagement(*r.requester, a.id, request_of(r.request), t);
    g.t_reply = std::min(g.t_reply, t);
    add_unique(g.props, r.prop);
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Replied& r) {
    if (!r.helper) return;
    Engagement& g = engagement(a.id, *r.helper, request_of(r.request), t);
    g.t_reply = std::min(g.t_reply, t);
    add_unique(g.props, r.prop);
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Confirm& c) {
    const long long req = request_of(c.request);
    release(t, [&](const Engagement& g) {
      return g.requester == a.id && (req < 0 || g.request == req);
    });
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Confirmed& c) {
    const long long req = request_of(c.request);
    const std::string r = c.requester.value_or("");
    release(t, [&](const Engagement& g) {
      return g.helper == a.id && (r.empty() || g.requester == r) && (req < 0 || g.request == req);
    });
  }
  void on(double t, AgentTimeline& a, Tracker&, const trace::Unlock&) {
    release(t, [&](const Engagement& g) { return g.helper == a.id; });
  }
  // Events that draw nothing: plans, bids, requests, waits, links, counters.
  template <class Other>
  void on(double, AgentTimeline&, Tracker&, const Other&) {}

  const scenario::Scenario& sc_;
  Timeline& tl_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<Tracker> track_;
  std::map<std::tuple<std::string, std::string, long long>, std::size_t> engaged_;
};

// Several changes at one instant leave empty segments: the state after the instant counts.
// The last one stays even when empty, so the state at the end of the run is known.
void merge_segments(AgentTimeline& a, double duration) {
  a.segments.back().t1 = std::max(duration, a.segments.back().t0);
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

Timeline build_timeline(const scenario::Scenario& sc, const std::vector<trace::Event>& events) {
  Timeline tl;
  tl.tick = sc.run.tick;
  for (const auto& e : events) tl.duration = std::max(tl.duration, e.t);
  Builder builder(sc, tl);
  for (const auto& e : events) builder.read(e);
  for (auto& a : tl.agents) merge_segments(a, tl.duration);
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
