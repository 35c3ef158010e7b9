#include "host/verify/verifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::verify {
namespace {

using scenario::RegionId;
using scenario::Scenario;
using Json = nlohmann::json;

constexpr int kDead = -1;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
// Times are multiples of the tick written as decimals: compare them with a little slack.
constexpr double kEps = 1e-9;

// Where an agent is from time t on (kDead after a crash).
struct Occupancy {
  double t;
  int region;
};

// How a segment of an agent's run began (docs/design.md §3.10–3.11: a run is split by model
// switches and restarts; each piece is a run of its model's true product).
enum class SegmentStart { kBoot, kRestart, kModel };

struct Segment {
  std::size_t group;  // whose model (product) the states refer to
  std::size_t task;   // agent index of the task's owner
  SegmentStart start;
};

struct Stay {
  double t;  // arrival
  RegionId region;
  std::uint32_t q;
  std::size_t line;     // trace line, for messages
  std::size_t segment;  // index into the agent's segments
  double since;         // arrival in this region in body (a restart stays where it crashed)
  // Its automaton state no longer binds the next step: an inheritor leaves from any state of its
  // region when it inherits (into the inherited task) and when it returns (back to its own), as
  // the union searches start from every state at the agent's region (Sec. VI, Algorithm 4).
  bool q_free = false;
};

// Sorted, disjoint half-open intervals [from, to).
using Intervals = std::vector<std::pair<double, double>>;

Intervals merged(Intervals v) {
  std::sort(v.begin(), v.end());
  Intervals out;
  for (const auto& [a, b] : v) {
    if (b <= a) continue;
    if (!out.empty() && a <= out.back().second + kEps)
      out.back().second = std::max(out.back().second, b);
    else
      out.emplace_back(a, b);
  }
  return out;
}

Intervals intersect(const Intervals& x, const Intervals& y) {
  Intervals out;
  std::size_t i = 0, j = 0;
  while (i < x.size() && j < y.size()) {
    const double a = std::max(x[i].first, y[j].first);
    const double b = std::min(x[i].second, y[j].second);
    if (a < b) out.emplace_back(a, b);
    (x[i].second < y[j].second ? i : j)++;
  }
  return out;
}

Intervals subtract(const Intervals& x, const Intervals& y) {
  Intervals out;
  for (auto [a, b] : x) {
    for (const auto& [c, d] : y) {
      if (d <= a || c >= b) continue;
      if (c > a) out.emplace_back(a, c);
      a = std::max(a, d);
      if (a >= b) break;
    }
    if (a < b) out.emplace_back(a, b);
  }
  return out;
}

bool contains(const Intervals& v, double t) {
  for (const auto& [a, b] : v)
    if (a <= t + kEps && t < b - kEps) return true;
  return false;
}

// Per group: the label of each region over the NBA's propositions (local ones label regions of
// the group's workspace; reading all regions lets a bridge be checked on the region it leaves,
// which may lie outside the workspace of the model it enters) and which propositions are remote.
struct GroupModel {
  const automata::Buchi* nba = nullptr;
  std::vector<bool> in_workspace;  // by global region id
  PropSet local = 0;               // NBA bits that are local propositions
  PropSet remote = 0;
  std::vector<PropSet> region_label;  // by global region id, over NBA bits
  std::vector<int> global_bit;        // NBA bit → bit in the run-wide proposition set
};

// "q" + std::to_string(n) trips a GCC 12 -Wrestrict false positive; appending does not.
std::string numbered(const char* prefix, std::size_t n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

std::string state_text(const Scenario& s, RegionId r, std::uint32_t q) {
  return s.workspace.regions[r].id + ":q" + std::to_string(q);
}

std::string props_text(PropSet set, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (set & (PropSet{1} << i)) out.push_back(names[i]);
  return out.empty() ? "{}" : "{" + join(out, ", ") + "}";
}

std::string guard_text(const std::vector<Cube>& guard, const std::vector<std::string>& names) {
  std::vector<std::string> cubes;
  for (const Cube& c : guard) {
    std::vector<std::string> lits;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (c.pos & (PropSet{1} << i)) lits.push_back(names[i]);
      if (c.neg & (PropSet{1} << i)) lits.push_back("!" + names[i]);
    }
    cubes.push_back(lits.empty() ? "true" : join(lits, " & "));
  }
  return cubes.empty() ? "false" : join(cubes, " | ");
}

const std::string& str(const Json& e, const char* key) {
  static const std::string empty;
  auto it = e.find(key);
  return (it != e.end() && it->is_string()) ? it->get_ref<const std::string&>() : empty;
}

std::optional<long long> integer(const Json& e, const char* key) {
  auto it = e.find(key);
  if (it == e.end() || !it->is_number_integer()) return std::nullopt;
  return it->get<long long>();
}

std::optional<double> number(const Json& e, const char* key) {
  auto it = e.find(key);
  if (it == e.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::string seconds(double t) {
  return format_number(t, 2) + " s";
}

// A helper's lock, piecewise: the requesters it serves over [from, to).
struct LockPiece {
  double from;
  double to;
  std::set<std::size_t> requesters;
};

struct AgentInfo {
  std::string id;
  std::size_t group;
  RegionId start;
  std::vector<Stay> stays;
  std::vector<Segment> segments;
  std::vector<Occupancy> occupancy;
  double wait_since = -1.0;    // waiting for replies since
  double locked_since = -1.0;  // mode locked since (locked_time)
  Intervals waits;             // waits for replies
  bool broken = false;
  bool moved_reported = false;  // one moved_while_broken per break
  bool crashed = false;
  bool booted = false;
  std::optional<std::size_t> pending_group;  // a `model` event awaiting its arrive
  std::size_t pending_task = kNone;
  std::size_t inherited_task = kNone;  // the task of its latest `inherit`
  // The lock as a helper: (requester, request) pairs it serves, cut into pieces at each change.
  bool locked = false;
  double piece_from = 0.0;
  std::set<std::pair<std::size_t, long long>> served;
  std::vector<LockPiece> locks;

  void close_piece(double t) {
    if (!locked) return;
    std::set<std::size_t> who;
    for (const auto& key : served) who.insert(key.first);
    if (t > piece_from) locks.push_back({piece_from, t, who});
    piece_from = t;
  }
  void end_wait(double t) {
    if (wait_since >= 0) waits.emplace_back(wait_since, t);
    wait_since = -1.0;
  }
  void unlock(double t) {
    close_piece(t);
    locked = false;
    served.clear();
  }
};

struct FailureRec {
  FailureReport rep;
  std::size_t agent;
  int region;  // where it stood when it failed (kDead if unknown)
};

// One runner holding a task it inherited, from its `inherit` to its `return` (or its crash).
struct Hold {
  std::size_t runner;
  std::size_t task;
  double from;
  double to;
  std::size_t failure;  // index into failures
  std::size_t inherit;  // index into that failure's inheritances
};

struct Visit {
  double t;
  std::size_t runner;
  std::size_t task;
};

class Verifier {
 public:
  Verifier(const Scenario& sc, const std::vector<automata::Buchi>& automata,
           const std::vector<Json>& events, const Options& options)
      : sc_(sc), automata_(automata), events_(events), options_(options) {}

  Report run() {
    if (automata_.size() != sc_.groups.size())
      throw UserError("verify: one automaton per group expected");
    setup();
    read_events();
    build_labels();
    for (std::size_t i = 0; i < agents_.size(); ++i) check_agent(i);
    check_bounds();
    check_schedule();
    count_progress();
    finish();
    return std::move(report_);
  }

 private:
  // ---- setup -------------------------------------------------------------------------------
  void setup() {
    const std::size_t n_regions = sc_.workspace.regions.size();
    for (const auto& a : automata_)
      for (const auto& p : a.props)
        if (std::find(prop_names_.begin(), prop_names_.end(), p) == prop_names_.end())
          prop_names_.push_back(p);
    if (prop_names_.size() > static_cast<std::size_t>(kMaxPropositions))
      throw UserError("verify: the tasks mention more than 64 propositions");
    region_global_.assign(n_regions, 0);
    for (RegionId r = 0; r < n_regions; ++r)
      for (const auto& l : sc_.workspace.regions[r].labels) {
        auto it = std::find(prop_names_.begin(), prop_names_.end(), l);
        if (it != prop_names_.end()) region_global_[r] |= PropSet{1} << (it - prop_names_.begin());
      }
    models_.resize(sc_.groups.size());
    for (std::size_t g = 0; g < sc_.groups.size(); ++g) {
      GroupModel& m = models_[g];
      m.nba = &automata_[g];
      m.in_workspace.assign(n_regions, false);
      for (RegionId r : sc_.groups[g].regions) m.in_workspace[r] = true;
      m.region_label.assign(n_regions, 0);
      for (std::size_t i = 0; i < m.nba->props.size(); ++i) {
        const std::string& p = m.nba->props[i];
        m.global_bit.push_back(static_cast<int>(
            std::find(prop_names_.begin(), prop_names_.end(), p) - prop_names_.begin()));
        bool local = false;
        for (RegionId r = 0; r < n_regions; ++r) {
          const auto& labels = sc_.workspace.regions[r].labels;
          if (std::find(labels.begin(), labels.end(), p) == labels.end()) continue;
          m.region_label[r] |= PropSet{1} << i;
          if (m.in_workspace[r]) local = true;
        }
        (local ? m.local : m.remote) |= PropSet{1} << i;
      }
    }
    for (std::size_t g = 0; g < sc_.groups.size(); ++g)
      for (const auto& a : sc_.groups[g].agents) {
        agent_index_[a.id] = agents_.size();
        AgentInfo info;
        info.id = a.id;
        info.group = g;
        info.start = a.start;
        agents_.push_back(std::move(info));
        report_.agents.push_back({});
        report_.agents.back().id = a.id;
        report_.agents.back().group = sc_.groups[g].name;
      }
    holder_.resize(agents_.size());
    for (std::size_t i = 0; i < agents_.size(); ++i) holder_[i] = i;
    unheld_since_.assign(agents_.size(), -1.0);
    bound_ = options_.bound.value_or(2.0 * sc_.run.ultimate_time);
    if (!(bound_ > 0.0) || !std::isfinite(bound_))
      throw UserError("verify: the bound must be a positive number of seconds");
  }

  void add_violation(Violation v, std::size_t failure = kNone) {
    if (failure != kNone) {
      v.cause = failures_[failure].rep.cause;
      v.by_failure = true;
      ++failures_[failure].rep.violations;
    }
    report_.violations.push_back(std::move(v));
  }

  std::size_t agent_of(const Json& e, const char* key) const {
    auto it = agent_index_.find(str(e, key));
    return it == agent_index_.end() ? kNone : it->second;
  }

  std::optional<std::size_t> group_of(const Json& e, const char* key) const {
    auto it = e.find(key);
    if (it == e.end()) return std::nullopt;
    if (it->is_number_integer()) {
      const long long g = it->get<long long>();
      if (g >= 0 && static_cast<std::size_t>(g) < sc_.groups.size())
        return static_cast<std::size_t>(g);
      return std::nullopt;
    }
    if (it->is_string())
      for (std::size_t g = 0; g < sc_.groups.size(); ++g)
        if (sc_.groups[g].name == it->get<std::string>()) return g;
    return std::nullopt;
  }

  // ---- pass 1: the trace -------------------------------------------------------------------
  std::size_t failure_by_id(std::optional<long long> id) const {
    if (!id) return kNone;
    for (std::size_t f = 0; f < failures_.size(); ++f)
      if (failures_[f].rep.id == id) return f;
    return kNone;
  }

  // The latest failure of `agent` at or before t (optionally only unrepaired ones).
  std::size_t latest_failure(std::size_t agent, double t, bool unrepaired = false) const {
    for (std::size_t f = failures_.size(); f-- > 0;)
      if (failures_[f].agent == agent && failures_[f].rep.t <= t + kEps &&
          (!unrepaired || !failures_[f].rep.repair_t))
        return f;
    return kNone;
  }

  // The failure an event refers to: by its id, else the latest one of `agent`.
  std::size_t failure_of(const Json& e, std::size_t agent, double t) {
    const auto id = integer(e, "failure");
    std::size_t f = failure_by_id(id);
    if (f == kNone && agent != kNone) {
      f = latest_failure(agent, t);
      if (f != kNone && id && !failures_[f].rep.id) failures_[f].rep.id = id;
    }
    return f;
  }

  void unheld_from(std::size_t task, double t) {
    holder_[task] = kNone;
    unheld_since_[task] = t;
  }
  void held_by(std::size_t task, std::size_t runner, double t) {
    if (holder_[task] == kNone && unheld_since_[task] >= 0)
      unheld_.push_back({task, unheld_since_[task], t, false});
    unheld_since_[task] = -1.0;
    holder_[task] = runner;
  }

  void on_failure(std::size_t a, double t, const std::string& kind, std::optional<long long> id) {
    FailureRec rec;
    rec.agent = a;
    rec.rep.agent = agents_[a].id;
    rec.rep.kind = kind;
    rec.rep.t = t;
    rec.rep.id = id;
    rec.rep.cause = kind + " of " + agents_[a].id + " at " + seconds(t);
    rec.region =
        agents_[a].stays.empty() ? kDead : static_cast<int>(agents_[a].stays.back().region);
    failures_.push_back(std::move(rec));
    for (std::size_t x = 0; x < holder_.size(); ++x)
      if (holder_[x] == a) unheld_from(x, t);
  }

  void on_repair(std::size_t a, double t, std::size_t f) {
    if (f != kNone && !failures_[f].rep.repair_t) failures_[f].rep.repair_t = t;
    if (holder_[a] != a) held_by(a, a, t);
  }

  void close_holds(std::size_t runner, double t) {
    for (auto& h : holds_)
      if (h.runner == runner && h.to > t) {
        h.to = t;
        if (holder_[h.task] == runner) {
          if (!failed_now(h.task))
            held_by(h.task, h.task, t);
          else
            unheld_from(h.task, t);
        }
      }
  }

  bool failed_now(std::size_t a) const { return agents_[a].broken || agents_[a].crashed; }

  void read_events() {
    double last_t = 0.0;
    for (std::size_t line = 0; line < events_.size(); ++line) {
      const Json& e = events_[line];
      if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) {
        add_violation({0.0, "", "trace", "", "", "an event with a time",
                       numbered("line ", line + 1) + " has none", "trace"});
        continue;
      }
      const double t = e["t"].get<double>();
      last_t = std::max(last_t, t);
      const std::size_t i = agent_of(e, "agent");
      if (i == kNone) continue;  // host events of no agent
      read_agent_event(i, line, t, e);
    }
    duration_ = last_t;
    report_.duration = last_t;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      AgentInfo& a = agents_[i];
      if (a.locked_since >= 0) report_.agents[i].locked_time += last_t - a.locked_since;
      a.end_wait(last_t);
      a.unlock(last_t);
    }
    for (const auto& a : agents_)
      for (const auto& [from, to] : a.waits)
        report_.agents[agent_index_[a.id]].waiting_time += to - from;
    for (const auto& [key, props] : open_requests_) {
      (void)props;
      ++report_.agents[key.first].requests_open;
    }
    report_.locked_at_end = locked_now_.size();
    for (std::size_t x = 0; x < holder_.size(); ++x)
      if (holder_[x] == kNone && unheld_since_[x] >= 0)
        unheld_.push_back({x, unheld_since_[x], duration_, true});
    for (auto& h : holds_) h.to = std::min(h.to, duration_);
  }

  void read_agent_event(std::size_t i, std::size_t line, double t, const Json& e) {
    AgentInfo& a = agents_[i];
    AgentReport& ar = report_.agents[i];
    const std::string& ev = str(e, "event");
    if (ev == "boot" || ev == "arrive") {
      const auto r = sc_.workspace.find(str(e, "region"));
      if (!r || !e.contains("q") || !e["q"].is_number_integer() || e["q"].get<long long>() < 0) {
        add_violation({t, ar.id, "trace", "", "", "region and q", "missing or unknown", "trace"});
        return;
      }
      const auto q = e["q"].get<std::uint32_t>();
      if (ev == "boot") {
        const bool restart = a.booted;  // a second boot follows a crash, whatever it says
        a.booted = true;
        a.pending_group.reset();
        double since = t;
        if (restart) {
          ++ar.restarts;
          if (a.stays.empty() || a.stays.back().region != *r) {
            const std::string last =
                a.stays.empty() ? "its start" : sc_.workspace.regions[a.stays.back().region].id;
            add_violation({t, ar.id, "teleport", last, sc_.workspace.regions[*r].id,
                           "a restart at the region it last arrived at (" + last + ")",
                           sc_.workspace.regions[*r].id, "protocol"});
          } else {
            since = a.stays.back().since;
          }
          const std::size_t f = latest_failure(i, t, true);
          if (f != kNone && failures_[f].rep.kind == "crash") on_repair(i, t, f);
          a.crashed = false;
          a.broken = false;
        }
        // A restart in another group's workspace stands in that group's product (`model`).
        std::size_t seg_group = a.group;
        if (restart)
          if (const auto g = group_of(e, "model")) seg_group = *g;
        a.segments.push_back(
            {seg_group, i, restart ? SegmentStart::kRestart : SegmentStart::kBoot});
        a.stays.push_back({t, *r, q, line, a.segments.size() - 1, since});
      } else {
        if (a.stays.empty()) {  // a trace without the boot: the first state is checked as one
          a.booted = true;
          a.segments.push_back({a.group, i, SegmentStart::kBoot});
        }
        const RegionId from = a.stays.empty() ? *r : a.stays.back().region;
        if (a.broken && from != *r && !a.moved_reported) {
          a.moved_reported = true;
          add_violation({t, ar.id, "moved_while_broken", sc_.workspace.regions[from].id,
                         sc_.workspace.regions[*r].id, "no move between break and repair",
                         "arrived at " + sc_.workspace.regions[*r].id, "protocol"});
        }
        if (a.pending_group) {
          a.segments.push_back({*a.pending_group, a.pending_task, SegmentStart::kModel});
          a.pending_group.reset();
        }
        const double since = (!a.stays.empty() && from == *r) ? a.stays.back().since : t;
        a.stays.push_back({t, *r, q, line, a.segments.size() - 1, since});
      }
      a.occupancy.push_back({t, static_cast<int>(*r)});
    } else if (ev == "crash") {
      a.occupancy.push_back({t, kDead});
      a.end_wait(t);
      if (a.locked_since >= 0) {
        ar.locked_time += t - a.locked_since;
        a.locked_since = -1.0;
      }
      a.unlock(t);
      locked_now_.erase(i);
      on_failure(i, t, "crash", integer(e, "failure"));
      a.crashed = true;
      a.broken = false;
      close_holds(i, t);
    } else if (ev == "break") {
      on_failure(i, t, "break", integer(e, "failure"));
      a.broken = true;
      a.moved_reported = false;
    } else if (ev == "repair") {
      std::size_t f = failure_by_id(integer(e, "failure"));
      if (f == kNone) f = latest_failure(i, t, true);
      if (f == kNone) f = latest_failure(i, t);
      if (f != kNone && failures_[f].rep.kind == "break") a.broken = false;
      on_repair(i, t, f);
    } else if (ev == "warning") {
      const std::size_t failed = agent_of(e, "failed");
      const std::size_t f = failure_of(e, failed, t);
      if (f != kNone) {
        FailureReport& fr = failures_[f].rep;
        const bool sent = e.contains("sent") && e["sent"].is_boolean() && e["sent"].get<bool>();
        if (sent && fr.reporter.empty()) {
          fr.warning_t = t;
          fr.reporter = ar.id;
        } else if (!fr.warning_t) {
          fr.warning_t = t;  // learnt of it (no sender known yet)
        }
      }
    } else if (ev == "inherit") {
      std::size_t task = agent_of(e, "task");
      if (task == kNone) task = agent_of(e, "failed");
      std::size_t f = failure_by_id(integer(e, "failure"));
      if (f == kNone && task != kNone) f = failure_of(e, task, t);
      if (task == kNone && f != kNone) task = failures_[f].agent;
      if (task == kNone) {
        add_violation({t, ar.id, "trace", "", "", "the task an inherit takes over",
                       numbered("line ", line + 1) + " names none", "trace"});
        return;
      }
      Inheritance inh;
      inh.agent = ar.id;
      inh.cost = number(e, "cost");
      inh.t = t;
      std::size_t k = kNone;
      if (f != kNone) {
        failures_[f].rep.inheritances.push_back(inh);
        k = failures_[f].rep.inheritances.size() - 1;
      }
      holds_.push_back({i, task, t, std::numeric_limits<double>::infinity(), f, k});
      a.inherited_task = task;
      if (!a.stays.empty()) a.stays.back().q_free = true;
      held_by(task, i, t);
    } else if (ev == "model") {
      const auto g = group_of(e, "model");
      if (!g) {
        add_violation({t, ar.id, "trace", "", "", "a model naming a group",
                       numbered("line ", line + 1), "trace"});
        return;
      }
      std::size_t task = agent_of(e, "task");
      if (task == kNone) task = *g == a.group ? i : a.inherited_task;
      if (task == kNone) task = i;
      a.pending_group = *g;
      a.pending_task = task;
      a.end_wait(t);
      ++ar.model_switches;
      for (auto& h : holds_)
        if (h.runner == i && h.failure != kNone && h.inherit != kNone) {
          Inheritance& inh = failures_[h.failure].rep.inheritances[h.inherit];
          if (task == h.task && task != i && !inh.entered_t) inh.entered_t = t;
          if (task == i && inh.entered_t && !inh.back_t) inh.back_t = t;
        }
    } else if (ev == "return") {
      if (str(e, "role") == "inheritor") {
        if (!a.stays.empty()) a.stays.back().q_free = true;
        for (auto& h : holds_)
          if (h.runner == i && h.to > t && h.failure != kNone && h.inherit != kNone) {
            Inheritance& inh = failures_[h.failure].rep.inheritances[h.inherit];
            if (!inh.return_t) inh.return_t = t;
          }
        close_holds(i, t);
      } else {
        std::size_t f = failure_by_id(integer(e, "failure"));
        if (f == kNone) f = latest_failure(i, t);
        if (f != kNone && !failures_[f].rep.return_t) failures_[f].rep.return_t = t;
      }
    } else if (ev == "wait") {
      if (str(e, "reason") == "replies" && a.wait_since < 0) a.wait_since = t;
    } else if (ev == "wait_end") {
      a.end_wait(t);
    } else if (ev == "depart") {
      a.end_wait(t);
      if (a.broken && !a.moved_reported) {
        a.moved_reported = true;
        const std::string from = str(e, "region");
        add_violation({t, ar.id, "moved_while_broken", from, str(e, "to"),
                       "no move between break and repair", "departed", "protocol"});
      }
    } else if (ev == "elected") {
      const std::size_t r = agent_of(e, "requester");
      a.close_piece(t);
      if (!a.locked) a.piece_from = t;
      a.locked = true;
      if (r != kNone) a.served.insert({r, e.value("request", -1LL)});
    } else if (ev == "confirmed") {
      const std::size_t r = agent_of(e, "requester");
      const auto key = std::make_pair(r, e.value("request", -1LL));
      if (a.locked && a.served.count(key)) {
        a.close_piece(t);
        a.served.erase(key);
      }
    } else if (ev == "unlock") {
      a.unlock(t);
    } else if (ev == "mode") {
      const std::string& mode = str(e, "mode");
      if (mode == "locked" && a.locked_since < 0) {
        a.locked_since = t;
        locked_now_.insert(i);
        if (!a.locked) {
          a.locked = true;
          a.piece_from = t;
        }
      } else if (mode != "locked") {
        if (a.locked_since >= 0) {
          ar.locked_time += t - a.locked_since;
          a.locked_since = -1.0;
          locked_now_.erase(i);
        }
        if (mode != "broken") a.unlock(t);  // a broken helper still holds its region
      }
    } else if (ev == "request") {
      const long long id = e.value("request", -1LL);
      if (e.value("resend", 0) > 0)
        ++ar.requests_resent;
      else
        ++ar.requests_sent;
      auto key = std::make_pair(i, id);
      if (!answered_.count(key) && !open_requests_.count(key)) {
        std::set<std::string> props;
        if (e.contains("props") && e["props"].is_array())
          for (const auto& p : e["props"])
            if (p.is_string()) props.insert(p.get<std::string>());
        open_requests_[key] = props;
      }
    } else if (ev == "replied") {
      auto key = std::make_pair(i, e.value("request", -1LL));
      auto it = open_requests_.find(key);
      if (it != open_requests_.end()) {
        it->second.erase(str(e, "prop"));
        if (it->second.empty()) {
          open_requests_.erase(it);
          answered_.insert(key);
          ++ar.requests_answered;
        }
      }
    } else if (ev == "stats") {
      if (e.contains("sent") && e["sent"].is_object())
        for (const auto& [type, count] : e["sent"].items())
          if (count.is_number_integer() && count.get<long long>() >= 0) {
            ar.sent[type] += count.get<std::size_t>();
            report_.messages[type] += count.get<std::size_t>();
          }
    }
  }

  // ---- pass 2: the run-wide label ----------------------------------------------------------
  // Change points (time, set of true propositions after all events at that time): every agent
  // whose process runs contributes its region's labels (a broken one too: it still stands there).
  void build_labels() {
    for (const auto& a : agents_)
      for (const auto& o : a.occupancy) times_.push_back(o.t);
    std::sort(times_.begin(), times_.end());
    times_.erase(std::unique(times_.begin(), times_.end()), times_.end());
    label_at_.assign(times_.size(), 0);
    std::vector<std::size_t> cursor(agents_.size(), 0);
    std::vector<int> where(agents_.size(), kDead);
    for (std::size_t k = 0; k < times_.size(); ++k) {
      PropSet l = 0;
      for (std::size_t i = 0; i < agents_.size(); ++i) {
        const auto& occ = agents_[i].occupancy;
        while (cursor[i] < occ.size() && occ[cursor[i]].t <= times_[k])
          where[i] = occ[cursor[i]++].region;
        if (where[i] != kDead) l |= region_global_[static_cast<std::size_t>(where[i])];
      }
      label_at_[k] = l;
    }
  }

  std::size_t label_index_at(double t) const {  // last change point ≤ t
    auto it = std::upper_bound(times_.begin(), times_.end(), t);
    return it == times_.begin() ? 0 : static_cast<std::size_t>(it - times_.begin()) - 1;
  }

  // The first instant of [from, to) (or `from` alone for a zero-length stay) at which `guard` of
  // model m fails at `region`, with the letter that held then.
  std::optional<std::pair<double, PropSet>> guard_failure(const GroupModel& m, RegionId region,
                                                          double from, double to,
                                                          const std::vector<Cube>& guard) const {
    const automata::Buchi& nba = *m.nba;
    const std::size_t c0 = label_index_at(from);
    for (std::size_t c = c0; c < std::max<std::size_t>(times_.size(), 1); ++c) {
      if (c > c0 && times_[c] >= to) break;
      const double at = times_.empty() ? from : std::max(times_[c], from);
      PropSet remote_true = 0;
      for (std::size_t b = 0; b < nba.props.size(); ++b)
        if ((m.remote >> b & 1) && !label_at_.empty() && (label_at_[c] >> m.global_bit[b] & 1))
          remote_true |= PropSet{1} << b;
      const PropSet letter = m.region_label[region] | remote_true;
      if (!guard_holds(guard, letter)) return std::make_pair(at, letter);
      if (from == to) break;
    }
    return std::nullopt;
  }

  // Did helper h serve requester r at time t?
  bool served(std::size_t h, std::size_t r, double t) const {
    for (const auto& p : agents_[h].locks)
      if (p.from <= t + kEps && t <= p.to + kEps && p.requesters.count(r)) return true;
    return false;
  }

  // Attribution (failures contract, Verifier): the latest injected failure in [from, to] of the
  // violating agent itself, of an agent serving it, or of one standing on a region labelled with
  // a proposition the guard needed (`needed`: run-wide bits). A helper serving it counts from
  // one bound before the violation on, whatever the stay: a requester holding its Reply walks
  // into the coupled region trusting it before the helper's crash can be detected, and the
  // protocol has the bound to recover.
  std::size_t attribute(std::size_t agent, double from, double to, PropSet needed) const {
    for (std::size_t f = failures_.size(); f-- > 0;) {
      const FailureRec& fr = failures_[f];
      if (fr.rep.t > to + kEps) continue;
      if (fr.rep.t >= to - bound_ - kEps && served(fr.agent, agent, fr.rep.t)) return f;
      if (fr.rep.t < from - kEps) continue;
      if (fr.agent == agent) return f;
      if (fr.region != kDead && (region_global_[static_cast<std::size_t>(fr.region)] & needed))
        return f;
    }
    return kNone;
  }

  PropSet needed_props(const GroupModel& m, const std::vector<Cube>& guard) const {
    PropSet pos = 0;
    for (const Cube& c : guard) pos |= c.pos;
    PropSet out = 0;
    for (std::size_t b = 0; b < m.nba->props.size(); ++b)
      if (pos >> b & 1) out |= PropSet{1} << m.global_bit[b];
    return out;
  }

  bool borders(RegionId from, RegionId to) const {
    for (const auto& ed : sc_.workspace.edges)
      if ((ed.from == from && ed.to == to) || (!ed.directed && ed.to == from && ed.from == to))
        return true;
    return false;
  }

  // ---- pass 3: each agent's segments against their true products ---------------------------
  void check_agent(std::size_t i) {
    const AgentInfo& a = agents_[i];
    AgentReport& ar = report_.agents[i];
    const auto& st = a.stays;
    std::vector<bool> bad(st.size(), false);  // q outside its automaton
    for (std::size_t k = 0; k < st.size(); ++k) {
      const Stay& s = st[k];
      const Segment& seg = a.segments[s.segment];
      const automata::Buchi& nba = *models_[seg.group].nba;
      if (s.q >= nba.state_count()) {
        bad[k] = true;
        add_violation({s.t, ar.id, "unknown_state", "", state_text(sc_, s.region, s.q),
                       "a state of " + sc_.groups[seg.group].name + "'s automaton",
                       numbered("q", s.q), "trace"});
        continue;
      }
      if (nba.accepting[s.q]) {
        if (seg.task == i)
          ++ar.accepting_visits;
        else
          ++ar.inherited_visits;
        visits_.push_back({s.t, i, seg.task});
      }
      const bool first_of_segment = k == 0 || st[k - 1].segment != s.segment;
      if (first_of_segment && seg.start != SegmentStart::kModel) check_start(i, s, k == 0);
    }
    for (std::size_t k = 0; k + 1 < st.size(); ++k) {
      const Stay& s = st[k];
      const Stay& n = st[k + 1];
      const Segment& sn = a.segments[n.segment];
      if (n.segment != s.segment && sn.start != SegmentStart::kModel) continue;  // a restart
      if (bad[k] || bad[k + 1]) continue;
      ++ar.transitions;
      if (n.segment != s.segment)
        check_bridge(i, s, n);
      else
        check_step(i, s, n);
    }
  }

  void check_start(std::size_t i, const Stay& s, bool first) {
    const AgentInfo& a = agents_[i];
    const std::size_t group = a.segments[s.segment].group;
    const automata::Buchi& nba = *models_[group].nba;
    if (first && s.region != a.start) {
      add_violation({s.t, a.id, "start", state_text(sc_, s.region, s.q), "",
                     state_text(sc_, a.start, nba.initial), "", "protocol"});
      return;
    }
    // A restart in a foreign area stands outside its own product until its return bridge.
    if (!models_[group].in_workspace[s.region]) return;
    if (s.q == nba.initial) return;
    // A restart starts its task afresh where it stands: the initial state, or one step of the
    // automaton from it on the label there (a zero-length wait, as a bridge enters a task).
    if (!first)
      for (const auto& be : nba.edges[nba.initial])
        if (be.target == s.q && !guard_failure(models_[group], s.region, s.t, s.t, be.guard))
          return;
    // A robot restarted where no fresh start of its task exists (inside a coupled region, say)
    // stands there because it crashed: the crash is the cause.
    const std::size_t f = first ? kNone : latest_failure(i, s.t);
    add_violation({s.t, a.id, "start", state_text(sc_, s.region, s.q), "",
                   state_text(sc_, s.region, nba.initial) +
                       (first ? "" : " or a successor of it on the label there"),
                   "", "protocol"},
                  f);
  }

  void check_step(std::size_t i, const Stay& s, const Stay& n) {
    const AgentInfo& a = agents_[i];
    const GroupModel& m = models_[a.segments[s.segment].group];
    const automata::Buchi& nba = *m.nba;
    // The FTS edge (Semantics 2: induced subgraph plus waiting self-loops).
    bool fts_ok = m.in_workspace[s.region] && m.in_workspace[n.region];
    if (fts_ok && s.region != n.region) fts_ok = borders(s.region, n.region);
    if (!fts_ok) {
      add_violation({n.t, a.id, "edge", state_text(sc_, s.region, s.q),
                     state_text(sc_, n.region, n.q),
                     "a workspace edge inside the partial workspace", "none", "protocol"});
      return;
    }
    if (s.q_free) {
      // Any automaton state at s.region may be the departure point: one of them must have an
      // edge to n.q whose guard holds over the stay.
      const std::vector<Cube>* first = nullptr;
      for (std::uint32_t q = 0; q < nba.state_count(); ++q)
        for (const auto& be : nba.edges[q]) {
          if (be.target != n.q) continue;
          if (!guard_failure(m, s.region, s.t, n.t, be.guard)) return;
          if (first == nullptr) first = &be.guard;
        }
      if (first != nullptr) {
        check_guard(i, m, s, n, *first, "guard");
        return;
      }
      add_violation({n.t, a.id, "edge", state_text(sc_, s.region, s.q),
                     state_text(sc_, n.region, n.q),
                     "an automaton transition into q" + std::to_string(n.q), "none", "protocol"});
      return;
    }
    const automata::BuchiEdge* edge = nullptr;
    for (const auto& be : nba.edges[s.q])
      if (be.target == n.q) edge = &be;
    if (edge == nullptr) {
      add_violation(
          {n.t, a.id, "edge", state_text(sc_, s.region, s.q), state_text(sc_, n.region, n.q),
           "an automaton transition q" + std::to_string(s.q) + " → q" + std::to_string(n.q), "none",
           "protocol"});
      return;
    }
    check_guard(i, m, s, n, edge->guard, "guard");
  }

  // The guard must hold at every instant of the stay in s.region: [s.t, n.t), or at s.t for a
  // zero-length stay.
  void check_guard(std::size_t i, const GroupModel& m, const Stay& s, const Stay& n,
                   const std::vector<Cube>& guard, const char* kind) {
    const auto fail = guard_failure(m, s.region, s.t, n.t, guard);
    if (!fail) return;
    const std::size_t f = attribute(i, s.since, fail->first, needed_props(m, guard));
    add_violation({fail->first, agents_[i].id, kind, state_text(sc_, s.region, s.q),
                   state_text(sc_, n.region, n.q), guard_text(guard, m.nba->props),
                   props_text(fail->second, m.nba->props), "protocol"},
                  f);
  }

  // A `model` switch (Algorithm 4's bridge): the regions border (a workspace edge from the old
  // model's region into the new model's, or one region both workspaces hold) and the new model's
  // automaton has an edge from its initial state to the new q whose guard holds on the global
  // label during the stay at the region left.
  void check_bridge(std::size_t i, const Stay& s, const Stay& n) {
    const AgentInfo& a = agents_[i];
    const Segment& old_seg = a.segments[s.segment];
    const Segment& new_seg = a.segments[n.segment];
    const GroupModel& from_m = models_[old_seg.group];
    const GroupModel& to_m = models_[new_seg.group];
    const std::string from_text =
        state_text(sc_, s.region, s.q) + " (" + sc_.groups[old_seg.group].name + ")";
    const std::string to_text =
        state_text(sc_, n.region, n.q) + " (" + sc_.groups[new_seg.group].name + ")";
    // A restart in a foreign area leaves from outside its own workspace.
    const bool left_ok = from_m.in_workspace[s.region] || old_seg.start == SegmentStart::kRestart;
    const bool border = s.region == n.region || borders(s.region, n.region);
    if (!left_ok || !to_m.in_workspace[n.region] || !border) {
      add_violation({n.t, a.id, "bridge", from_text, to_text,
                     "bordering regions (a workspace edge, or one region of both workspaces)",
                     !border ? "not bordering" : "a region outside its model's workspace",
                     "protocol"});
      return;
    }
    const automata::Buchi& nba = *to_m.nba;
    const automata::BuchiEdge* edge = nullptr;
    for (const auto& be : nba.edges[nba.initial])
      if (be.target == n.q) edge = &be;
    if (edge == nullptr) {
      add_violation({n.t, a.id, "bridge", from_text, to_text,
                     "an automaton transition from the initial state q" +
                         std::to_string(nba.initial) + " → q" + std::to_string(n.q),
                     "none", "protocol"});
      return;
    }
    check_guard(i, to_m, s, n, edge->guard, "guard");
  }

  // ---- pass 4: bounds ----------------------------------------------------------------------
  Intervals failed_intervals(std::size_t a) const {
    Intervals v;
    for (const auto& f : failures_)
      if (f.agent == a) v.emplace_back(f.rep.t, f.rep.repair_t.value_or(duration_ + 1.0));
    return merged(v);
  }

  std::string dur(double s) const { return format_number(s, 2) + " s"; }

  void check_bounds() {
    std::vector<Intervals> failed(agents_.size());
    for (std::size_t i = 0; i < agents_.size(); ++i) failed[i] = failed_intervals(i);
    const std::string bound_text = dur(bound_);

    // waits_forever: a requester waiting for replies (while it is up) longer than B. A failure
    // of a helper serving it restarts the clock: the protocol then has B to recover.
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      const Intervals waits = subtract(merged(agents_[i].waits), failed[i]);
      for (const auto& [from, to] : waits) {
        if (to - from <= bound_ + kEps) continue;
        std::vector<std::size_t> resets;
        for (std::size_t f = 0; f < failures_.size(); ++f)
          if (failures_[f].rep.t > from && failures_[f].rep.t < to &&
              served(failures_[f].agent, i, failures_[f].rep.t))
            resets.push_back(f);
        double piece_from = from;
        double longest = 0.0, longest_from = from;
        std::vector<double> cuts;
        for (std::size_t f : resets) cuts.push_back(failures_[f].rep.t);
        cuts.push_back(to);
        std::sort(cuts.begin(), cuts.end());
        for (double c : cuts) {
          if (c - piece_from > longest) {
            longest = c - piece_from;
            longest_from = piece_from;
          }
          piece_from = c;
        }
        const bool open = to >= duration_ - kEps;
        Violation v{longest_from,
                    agents_[i].id,
                    "waits_forever",
                    "",
                    "",
                    "replies within " + bound_text,
                    "waited " + dur(longest > bound_ + kEps ? longest : to - from) +
                        (open ? " (still waiting at the end)" : ""),
                    "protocol"};
        if (longest > bound_ + kEps) {
          add_violation(v);
        } else {
          v.t = from;
          add_violation(v, resets.back());
        }
      }
    }

    // locked_forever: a helper locked while every requester it serves is down, longer than B.
    for (std::size_t h = 0; h < agents_.size(); ++h) {
      Intervals stuck;
      for (const auto& p : agents_[h].locks) {
        if (p.requesters.empty()) continue;
        Intervals part{{p.from, p.to}};
        for (std::size_t r : p.requesters) part = intersect(part, failed[r]);
        for (const auto& x : subtract(part, failed[h])) stuck.push_back(x);
      }
      for (const auto& [from, to] : merged(stuck)) {
        if (to - from <= bound_ + kEps) continue;
        std::vector<std::string> who;
        for (const auto& p : agents_[h].locks)
          if (p.from <= from + kEps && from < p.to)
            for (std::size_t r : p.requesters) who.push_back(agents_[r].id);
        const bool open = to >= duration_ - kEps;
        add_violation({from, agents_[h].id, "locked_forever", "", "",
                       "unlock within " + bound_text + " of its requester's failure",
                       "locked " + dur(to - from) + " for " + join(who, ", ") + " (down)" +
                           (open ? ", still locked at the end" : ""),
                       "protocol"});
      }
    }

    // task_unheld: a failed agent's task held by no live agent, longer than B. Only where some
    // agent may inherit it: a task nobody has the capacity for waits for its repair by design.
    for (const auto& u : unheld_) {
      if (u.to - u.from <= bound_ + kEps) continue;
      const std::size_t owner = u.task;
      const std::string& group = sc_.groups[agents_[owner].group].name;
      bool candidate = false;
      for (std::size_t c = 0; c < agents_.size() && !candidate; ++c) {
        if (c == owner || contains(failed[c], u.from)) continue;
        const auto& inherits = sc_.groups[agents_[c].group].inherits;
        candidate = std::find(inherits.begin(), inherits.end(), group) != inherits.end();
      }
      const std::string held =
          "held by nobody for " + dur(u.to - u.from) + (u.open ? " (until the end)" : "");
      if (!candidate) {
        report_.notes.push_back(agents_[owner].id + "'s task " + held +
                                " from t=" + seconds(u.from) + ": no live agent may inherit it");
        continue;
      }
      add_violation({u.from, agents_[owner].id, "task_unheld", "", "",
                     "an inheritor or a repair within " + bound_text, held, "protocol"});
    }
  }

  // Every failure the schedule names must show in the trace (the host runs it at the first tick
  // at or after its time), or the run did not do what the scenario says.
  void check_schedule() {
    const double tick = sc_.run.tick > 0 ? sc_.run.tick : 1.0;
    for (const auto& sf : sc_.failures) {
      const auto a = agent_index_.find(sf.agent);
      if (a == agent_index_.end()) continue;
      const double expected = std::max(1.0, std::ceil(sf.at / tick - 1e-9)) * tick;
      if (expected > duration_ + kEps) continue;
      const std::string kind = sf.kind == scenario::FailureKind::kCrash ? "crash" : "break";
      bool found = false;
      for (const auto& f : failures_)
        if (f.agent == a->second && f.rep.kind == kind &&
            std::abs(f.rep.t - expected) <= tick + kEps)
          found = true;
      if (!found)
        add_violation({expected, sf.agent, "failure_missing", "", "",
                       "a " + kind + " event near t=" + seconds(expected), "none in the trace",
                       "trace"});
    }
  }

  // ---- pass 5: progress per task -----------------------------------------------------------
  void count_progress() {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      TaskProgress& tp = report_.tasks[agents_[i].id];
      tp.owner = agents_[i].id;
      tp.group = sc_.groups[agents_[i].group].name;
    }
    for (const Visit& v : visits_) {
      std::size_t hold = kNone;
      if (v.runner != v.task) {
        for (std::size_t h = 0; h < holds_.size(); ++h)
          if (holds_[h].runner == v.runner && holds_[h].task == v.task &&
              holds_[h].from <= v.t + kEps && v.t < holds_[h].to + kEps)
            hold = h;
        if (hold == kNone) continue;  // ran the model without holding the task
        const Hold& hd = holds_[hold];
        if (hd.failure != kNone && hd.inherit != kNone)
          ++failures_[hd.failure].rep.inheritances[hd.inherit].visits;
      }
      TaskProgress& tp = report_.tasks[agents_[v.task].id];
      ++tp.visits;
      ++tp.by[agents_[v.runner].id];
      for (auto& f : failures_) {
        if (f.agent != v.task) continue;
        if (v.t < f.rep.t - kEps)
          ++f.rep.before;
        else if (!f.rep.repair_t || v.t < *f.rep.repair_t - kEps)
          ++f.rep.during;
        else
          ++f.rep.after;
      }
    }
  }

  void finish() {
    std::sort(report_.violations.begin(), report_.violations.end(),
              [](const Violation& x, const Violation& y) {
                return x.t != y.t ? x.t < y.t : x.agent < y.agent;
              });
    for (const auto& v : report_.violations)
      (v.by_failure ? report_.failure_violations : report_.protocol_violations)++;
    report_.ok = report_.protocol_violations == 0;
    report_.bound = bound_;
    for (auto& f : failures_) report_.failures.push_back(std::move(f.rep));
  }

  struct Unheld {
    std::size_t task;
    double from;
    double to;
    bool open;
  };

  const Scenario& sc_;
  const std::vector<automata::Buchi>& automata_;
  const std::vector<Json>& events_;
  Options options_;
  Report report_;
  double bound_ = 0.0;
  double duration_ = 0.0;
  std::vector<std::string> prop_names_;
  std::vector<PropSet> region_global_;  // run-wide bits labelling each region
  std::vector<GroupModel> models_;
  std::unordered_map<std::string, std::size_t> agent_index_;
  std::vector<AgentInfo> agents_;
  std::vector<FailureRec> failures_;
  std::vector<Hold> holds_;
  std::vector<Visit> visits_;
  std::vector<std::size_t> holder_;  // task owner → agent holding it (kNone: nobody)
  std::vector<double> unheld_since_;
  std::vector<Unheld> unheld_;
  std::map<std::pair<std::size_t, long long>, std::set<std::string>> open_requests_;
  std::set<std::pair<std::size_t, long long>> answered_;
  std::set<std::size_t> locked_now_;
  std::vector<double> times_;
  std::vector<PropSet> label_at_;
};

}  // namespace

Report verify_trace(const Scenario& sc, const std::vector<automata::Buchi>& automata,
                    const std::vector<Json>& events, const Options& options) {
  return Verifier(sc, automata, events, options).run();
}

namespace {

Json opt(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

std::optional<double> opt_number(const Json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

}  // namespace

Json to_json(const Report& r) {
  Json j;
  j["ok"] = r.ok;
  j["duration"] = r.duration;
  j["bound"] = r.bound;
  j["protocol_violations"] = r.protocol_violations;
  j["failure_violations"] = r.failure_violations;
  j["violations"] = Json::array();
  for (const auto& v : r.violations)
    j["violations"].push_back({{"t", v.t},
                               {"agent", v.agent},
                               {"kind", v.kind},
                               {"from", v.from},
                               {"to", v.to},
                               {"required", v.required},
                               {"held", v.held},
                               {"cause", v.cause},
                               {"by_failure", v.by_failure}});
  j["agents"] = Json::array();
  for (const auto& a : r.agents)
    j["agents"].push_back({{"id", a.id},
                           {"group", a.group},
                           {"transitions", a.transitions},
                           {"accepting_visits", a.accepting_visits},
                           {"inherited_visits", a.inherited_visits},
                           {"model_switches", a.model_switches},
                           {"restarts", a.restarts},
                           {"waiting_time", a.waiting_time},
                           {"locked_time", a.locked_time},
                           {"requests_sent", a.requests_sent},
                           {"requests_resent", a.requests_resent},
                           {"requests_answered", a.requests_answered},
                           {"requests_open", a.requests_open},
                           {"sent", a.sent}});
  j["failures"] = Json::array();
  for (const auto& f : r.failures) {
    Json inh = Json::array();
    for (const auto& x : f.inheritances)
      inh.push_back({{"agent", x.agent},
                     {"cost", opt(x.cost)},
                     {"t", x.t},
                     {"entered_t", opt(x.entered_t)},
                     {"return_t", opt(x.return_t)},
                     {"back_t", opt(x.back_t)},
                     {"visits", x.visits}});
    j["failures"].push_back(
        {{"agent", f.agent},
         {"kind", f.kind},
         {"t", f.t},
         {"id", f.id ? Json(*f.id) : Json(nullptr)},
         {"cause", f.cause},
         {"warning_t", opt(f.warning_t)},
         {"reporter", f.reporter},
         {"inheritances", inh},
         {"repair_t", opt(f.repair_t)},
         {"return_t", opt(f.return_t)},
         {"deliveries", {{"before", f.before}, {"during", f.during}, {"after", f.after}}},
         {"violations", f.violations}});
  }
  j["tasks"] = Json::object();
  for (const auto& [owner, t] : r.tasks)
    j["tasks"][owner] = {{"group", t.group}, {"visits", t.visits}, {"by", t.by}};
  j["messages"] = r.messages;
  j["locked_at_end"] = r.locked_at_end;
  j["notes"] = r.notes;
  return j;
}

Report from_json(const Json& j) {
  Report r;
  r.ok = j.value("ok", true);
  r.duration = j.value("duration", 0.0);
  r.bound = j.value("bound", 0.0);
  for (const auto& v : j.value("violations", Json::array())) {
    Violation x;
    x.t = v.value("t", 0.0);
    x.agent = v.value("agent", "");
    x.kind = v.value("kind", "");
    x.from = v.value("from", "");
    x.to = v.value("to", "");
    x.required = v.value("required", "");
    x.held = v.value("held", "");
    x.cause = v.value("cause", "");
    x.by_failure = v.value("by_failure", false);
    r.violations.push_back(std::move(x));
  }
  for (const auto& v : r.violations)
    (v.by_failure ? r.failure_violations : r.protocol_violations)++;
  for (const auto& a : j.value("agents", Json::array())) {
    AgentReport x;
    x.id = a.value("id", "");
    x.group = a.value("group", "");
    x.transitions = a.value("transitions", std::size_t{0});
    x.accepting_visits = a.value("accepting_visits", std::size_t{0});
    x.inherited_visits = a.value("inherited_visits", std::size_t{0});
    x.model_switches = a.value("model_switches", std::size_t{0});
    x.restarts = a.value("restarts", std::size_t{0});
    x.waiting_time = a.value("waiting_time", 0.0);
    x.locked_time = a.value("locked_time", 0.0);
    x.requests_sent = a.value("requests_sent", std::size_t{0});
    x.requests_resent = a.value("requests_resent", std::size_t{0});
    x.requests_answered = a.value("requests_answered", std::size_t{0});
    x.requests_open = a.value("requests_open", std::size_t{0});
    x.sent = a.value("sent", std::map<std::string, std::size_t>{});
    r.agents.push_back(std::move(x));
  }
  for (const auto& f : j.value("failures", Json::array())) {
    FailureReport x;
    x.agent = f.value("agent", "");
    x.kind = f.value("kind", "");
    x.t = f.value("t", 0.0);
    if (f.contains("id") && !f["id"].is_null()) x.id = f["id"].get<long long>();
    x.cause = f.value("cause", "");
    x.warning_t = opt_number(f, "warning_t");
    x.reporter = f.value("reporter", "");
    for (const auto& i : f.value("inheritances", Json::array())) {
      Inheritance y;
      y.agent = i.value("agent", "");
      y.cost = opt_number(i, "cost");
      y.t = i.value("t", 0.0);
      y.entered_t = opt_number(i, "entered_t");
      y.return_t = opt_number(i, "return_t");
      y.back_t = opt_number(i, "back_t");
      y.visits = i.value("visits", std::size_t{0});
      x.inheritances.push_back(std::move(y));
    }
    x.repair_t = opt_number(f, "repair_t");
    x.return_t = opt_number(f, "return_t");
    const Json d = f.value("deliveries", Json::object());
    x.before = d.value("before", std::size_t{0});
    x.during = d.value("during", std::size_t{0});
    x.after = d.value("after", std::size_t{0});
    x.violations = f.value("violations", std::size_t{0});
    r.failures.push_back(std::move(x));
  }
  const Json tasks = j.value("tasks", Json::object());
  for (const auto& [owner, t] : tasks.items()) {
    TaskProgress x;
    x.owner = owner;
    x.group = t.value("group", "");
    x.visits = t.value("visits", std::size_t{0});
    x.by = t.value("by", std::map<std::string, std::size_t>{});
    r.tasks[owner] = std::move(x);
  }
  r.messages = j.value("messages", std::map<std::string, std::size_t>{});
  r.locked_at_end = j.value("locked_at_end", std::size_t{0});
  r.notes = j.value("notes", std::vector<std::string>{});
  return r;
}

namespace {

std::string at(const std::optional<double>& t) {
  return t ? "t=" + format_number(*t, 2) + " s" : "never";
}

std::string failure_block(const FailureReport& f, const Report& r) {
  std::ostringstream o;
  o << "  " << f.cause << "\n";
  o << "    warning:   ";
  if (f.warning_t)
    o << at(f.warning_t) << (f.reporter.empty() ? "" : ", broadcast by " + f.reporter) << "\n";
  else
    o << "none in the trace\n";
  if (f.inheritances.empty()) o << "    inherited: by nobody\n";
  for (const auto& x : f.inheritances) {
    o << "    inherited: by " << x.agent;
    if (x.cost) o << " (cost " << format_number(*x.cost, 2) << ")";
    o << " at " << at(x.t);
    if (x.entered_t)
      o << "; it entered " << f.agent << "'s task at " << at(x.entered_t);
    else
      o << "; it never entered " << f.agent << "'s task";
    o << "\n";
  }
  o << "    repaired:  " << (f.repair_t ? at(f.repair_t) : "not during the run");
  if (f.return_t) o << "; " << f.agent << " announced its return at " << at(f.return_t);
  o << "\n";
  for (const auto& x : f.inheritances) {
    if (!x.return_t && !x.back_t) continue;
    o << "    returned:  " << x.agent << " handed the task back at " << at(x.return_t)
      << ", in its own task again at " << at(x.back_t) << "\n";
  }
  o << "    deliveries of " << f.agent << "'s task: " << f.before << " before, " << f.during
    << " during";
  if (f.repair_t)
    o << ", " << f.after << " after the repair\n";
  else
    o << " (no repair)\n";
  for (const auto& x : f.inheritances)
    o << "    by " << x.agent << " while it held the task: " << x.visits << "\n";
  o << "    violations attributed to it: " << f.violations << "\n";
  (void)r;
  return o.str();
}

}  // namespace

std::string to_text(const Report& r) {
  std::ostringstream o;
  o << "verification: " << (r.ok ? "OK" : "VIOLATED") << " (" << r.violations.size()
    << (r.violations.size() == 1 ? " violation: " : " violations: ") << r.protocol_violations
    << " protocol, " << r.failure_violations << " attributed to failures, over "
    << format_number(r.duration, 1) << " s)\n";
  for (const auto& v : r.violations)
    o << "  t=" << format_number(v.t, 2) << " " << v.agent << " " << v.kind << " " << v.from
      << " -> " << v.to << ": needs " << v.required << ", held " << v.held << " [" << v.cause
      << "]\n";
  if (!r.failures.empty()) {
    o << "failures (bound " << format_number(r.bound, 1) << " s):\n";
    for (const auto& f : r.failures) o << failure_block(f, r);
    o << "tasks (accepting visits across whoever ran them):\n";
    for (const auto& [owner, t] : r.tasks) {
      o << "  " << owner << " (" << t.group << "): " << t.visits;
      std::vector<std::string> parts;
      for (const auto& [who, n] : t.by) parts.push_back(who + " " + std::to_string(n));
      if (t.by.size() > 1 || (t.by.size() == 1 && t.by.begin()->first != owner))
        o << " = " << join(parts, " + ");
      o << "\n";
    }
  }
  o << "agent        group        accepting  waiting_s  locked_s  "
       "requests(sent/resent/answered/open)\n";
  for (const auto& a : r.agents) {
    std::string id = a.id, group = a.group;
    id.resize(std::max<std::size_t>(id.size(), 12), ' ');
    group.resize(std::max<std::size_t>(group.size(), 12), ' ');
    o << id << " " << group << " " << a.accepting_visits << "\t    "
      << format_number(a.waiting_time, 1) << "\t" << format_number(a.locked_time, 1) << "\t  "
      << a.requests_sent << "/" << a.requests_resent << "/" << a.requests_answered << "/"
      << a.requests_open << "\n";
  }
  if (!r.messages.empty()) {
    o << "messages:";
    for (const auto& [type, n] : r.messages) o << " " << type << "=" << n;
    o << "\n";
  }
  o << "helpers locked at end: " << r.locked_at_end << "\n";
  for (const auto& n : r.notes) o << "note: " << n << "\n";
  return o.str();
}

}  // namespace couplet::verify
