#include "host/verify/verifier.h"

#include <algorithm>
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

// Where an agent is from time t on (kDead after a crash).
struct Occupancy {
  double t;
  int region;
};

struct Stay {
  double t;  // arrival
  RegionId region;
  std::uint32_t q;
  std::size_t line;  // trace line, for messages
};

// Per group: which of its NBA's propositions are local (read from the own region) and the label
// of each region over the NBA's propositions.
struct GroupModel {
  const automata::Buchi* nba = nullptr;
  std::vector<bool> in_workspace;  // by global region id
  PropSet local = 0;               // NBA bits that are local propositions
  PropSet remote = 0;
  std::vector<PropSet> region_label;  // by global region id, over NBA bits (local bits only)
  std::vector<int> global_bit;        // NBA bit → bit in the run-wide proposition set
};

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

}  // namespace

Report verify_trace(const Scenario& sc, const std::vector<automata::Buchi>& automata,
                    const std::vector<Json>& events) {
  if (automata.size() != sc.groups.size())
    throw UserError("verify: one automaton per group expected");
  Report report;
  const std::size_t n_regions = sc.workspace.regions.size();

  // Run-wide proposition bits: every proposition any task mentions.
  std::vector<std::string> prop_names;
  for (const auto& a : automata)
    for (const auto& p : a.props)
      if (std::find(prop_names.begin(), prop_names.end(), p) == prop_names.end())
        prop_names.push_back(p);
  if (prop_names.size() > static_cast<std::size_t>(kMaxPropositions))
    throw UserError("verify: the tasks mention more than 64 propositions");
  std::vector<PropSet> region_global(n_regions, 0);  // run-wide bits labelling each region
  for (RegionId r = 0; r < n_regions; ++r)
    for (const auto& l : sc.workspace.regions[r].labels) {
      auto it = std::find(prop_names.begin(), prop_names.end(), l);
      if (it != prop_names.end()) region_global[r] |= PropSet{1} << (it - prop_names.begin());
    }

  std::vector<GroupModel> models(sc.groups.size());
  for (std::size_t g = 0; g < sc.groups.size(); ++g) {
    GroupModel& m = models[g];
    m.nba = &automata[g];
    m.in_workspace.assign(n_regions, false);
    for (RegionId r : sc.groups[g].regions) m.in_workspace[r] = true;
    m.region_label.assign(n_regions, 0);
    for (std::size_t i = 0; i < m.nba->props.size(); ++i) {
      const std::string& p = m.nba->props[i];
      m.global_bit.push_back(static_cast<int>(std::find(prop_names.begin(), prop_names.end(), p) -
                                              prop_names.begin()));
      bool local = false;
      for (RegionId r : sc.groups[g].regions) {
        const auto& labels = sc.workspace.regions[r].labels;
        if (std::find(labels.begin(), labels.end(), p) != labels.end()) {
          local = true;
          m.region_label[r] |= PropSet{1} << i;
        }
      }
      (local ? m.local : m.remote) |= PropSet{1} << i;
    }
  }

  // Agents by id.
  struct AgentInfo {
    std::size_t group;
    RegionId start;
    std::vector<Stay> stays;
    std::vector<Occupancy> occupancy;
    double wait_since = -1.0;
    double locked_since = -1.0;
  };
  std::unordered_map<std::string, std::size_t> agent_index;
  std::vector<AgentInfo> agents;
  for (std::size_t g = 0; g < sc.groups.size(); ++g)
    for (const auto& a : sc.groups[g].agents) {
      agent_index[a.id] = agents.size();
      agents.push_back({g, a.start, {}, {}, -1.0, -1.0});
      report.agents.push_back({});
      report.agents.back().id = a.id;
      report.agents.back().group = sc.groups[g].name;
    }

  auto region_of = [&](const Json& e) -> std::optional<RegionId> {
    return sc.workspace.find(str(e, "region"));
  };
  auto add_violation = [&](Violation v) {
    report.ok = false;
    report.violations.push_back(std::move(v));
  };

  // Requests: (requester, id) → propositions still unanswered.
  std::map<std::pair<std::string, long long>, std::set<std::string>> open_requests;
  std::set<std::pair<std::string, long long>> answered;
  std::set<std::string> locked_now;

  double last_t = 0.0;
  for (std::size_t line = 0; line < events.size(); ++line) {
    const Json& e = events[line];
    if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) {
      add_violation({0.0, "", "trace", "", "", "an event with a time",
                     "line " + std::to_string(line + 1) + " has none", "trace"});
      continue;
    }
    const double t = e["t"].get<double>();
    last_t = std::max(last_t, t);
    auto ai = agent_index.find(str(e, "agent"));
    if (ai == agent_index.end()) continue;  // host events
    AgentInfo& a = agents[ai->second];
    AgentReport& ar = report.agents[ai->second];
    const std::string& ev = str(e, "event");
    if (ev == "boot" || ev == "arrive") {
      auto r = region_of(e);
      if (!r || !e.contains("q") || !e["q"].is_number_integer() || e["q"].get<long long>() < 0) {
        add_violation({t, ar.id, "trace", "", "", "region and q", "missing or unknown", "trace"});
        continue;
      }
      a.stays.push_back({t, *r, e["q"].get<std::uint32_t>(), line});
      a.occupancy.push_back({t, static_cast<int>(*r)});
    } else if (ev == "crash") {
      a.occupancy.push_back({t, kDead});
    } else if (ev == "wait") {
      if (str(e, "reason") == "replies" && a.wait_since < 0) a.wait_since = t;
    } else if (ev == "depart") {
      if (a.wait_since >= 0) ar.waiting_time += t - a.wait_since;
      a.wait_since = -1.0;
    } else if (ev == "mode") {
      const std::string& mode = str(e, "mode");
      if (mode == "locked" && a.locked_since < 0) {
        a.locked_since = t;
        locked_now.insert(ar.id);
      } else if (mode != "locked" && a.locked_since >= 0) {
        ar.locked_time += t - a.locked_since;
        a.locked_since = -1.0;
        locked_now.erase(ar.id);
      }
    } else if (ev == "request") {
      const long long id = e.value("request", -1LL);
      if (e.value("resend", 0) > 0)
        ++ar.requests_resent;
      else
        ++ar.requests_sent;
      auto key = std::make_pair(ar.id, id);
      if (!answered.count(key) && !open_requests.count(key)) {
        std::set<std::string> props;
        if (e.contains("props") && e["props"].is_array())
          for (const auto& p : e["props"])
            if (p.is_string()) props.insert(p.get<std::string>());
        open_requests[key] = props;
      }
    } else if (ev == "replied") {
      auto key = std::make_pair(ar.id, e.value("request", -1LL));
      auto it = open_requests.find(key);
      if (it != open_requests.end()) {
        it->second.erase(str(e, "prop"));
        if (it->second.empty()) {
          open_requests.erase(it);
          answered.insert(key);
          ++ar.requests_answered;
        }
      }
    } else if (ev == "stats") {
      if (e.contains("sent") && e["sent"].is_object())
        for (const auto& [type, count] : e["sent"].items())
          if (count.is_number_integer() && count.get<long long>() >= 0) {
            ar.sent[type] += count.get<std::size_t>();
            report.messages[type] += count.get<std::size_t>();
          }
    }
  }
  report.duration = last_t;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (agents[i].locked_since >= 0)
      report.agents[i].locked_time += last_t - agents[i].locked_since;
    if (agents[i].wait_since >= 0) report.agents[i].waiting_time += last_t - agents[i].wait_since;
  }
  for (const auto& [key, props] : open_requests) {
    (void)props;
    ++report.agents[agent_index[key.first]].requests_open;
  }
  report.locked_at_end = locked_now.size();

  // The run-wide label timeline: change points (time, set of true propositions after all events
  // at that time).
  std::vector<double> times;
  for (const auto& a : agents)
    for (const auto& o : a.occupancy) times.push_back(o.t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<PropSet> label_at(times.size(), 0);
  {
    std::vector<std::size_t> cursor(agents.size(), 0);
    std::vector<int> where(agents.size(), kDead);
    for (std::size_t k = 0; k < times.size(); ++k) {
      PropSet l = 0;
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto& occ = agents[i].occupancy;
        while (cursor[i] < occ.size() && occ[cursor[i]].t <= times[k])
          where[i] = occ[cursor[i]++].region;
        if (where[i] != kDead) l |= region_global[static_cast<std::size_t>(where[i])];
      }
      label_at[k] = l;
    }
  }
  auto label_index_at = [&](double t) -> std::size_t {  // last change point ≤ t
    auto it = std::upper_bound(times.begin(), times.end(), t);
    return it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
  };

  // Each agent's run against its true product.
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const AgentInfo& a = agents[i];
    AgentReport& ar = report.agents[i];
    const GroupModel& m = models[a.group];
    const automata::Buchi& nba = *m.nba;
    if (a.stays.empty()) continue;
    const Stay& first = a.stays.front();
    if (first.region != a.start || first.q != nba.initial)
      add_violation({first.t, ar.id, "start", state_text(sc, first.region, first.q), "",
                     state_text(sc, a.start, nba.initial), "", "protocol"});
    for (std::size_t k = 0; k < a.stays.size(); ++k) {
      const Stay& s = a.stays[k];
      if (s.q >= nba.state_count()) {
        add_violation({s.t, ar.id, "unknown_state", "", state_text(sc, s.region, s.q),
                       "a state of the task's automaton", "q" + std::to_string(s.q), "trace"});
        break;
      }
      if (nba.accepting[s.q]) ++ar.accepting_visits;
      if (k + 1 == a.stays.size()) break;
      const Stay& n = a.stays[k + 1];
      ++ar.transitions;
      // The FTS edge (Semantics 2: induced subgraph plus waiting self-loops).
      bool fts_ok = m.in_workspace[s.region] && m.in_workspace[n.region];
      if (fts_ok && s.region != n.region) {
        fts_ok = false;
        for (const auto& ed : sc.workspace.edges)
          if ((ed.from == s.region && ed.to == n.region) ||
              (!ed.directed && ed.to == s.region && ed.from == n.region)) {
            fts_ok = true;
            break;
          }
      }
      if (!fts_ok) {
        add_violation({n.t, ar.id, "edge", state_text(sc, s.region, s.q),
                       state_text(sc, n.region, n.q),
                       "a workspace edge inside the partial workspace", "none", "protocol"});
        continue;
      }
      const automata::BuchiEdge* edge = nullptr;
      for (const auto& be : nba.edges[s.q])
        if (be.target == n.q) edge = &be;
      if (edge == nullptr) {
        add_violation(
            {n.t, ar.id, "edge", state_text(sc, s.region, s.q), state_text(sc, n.region, n.q),
             "an automaton transition q" + std::to_string(s.q) + " → q" + std::to_string(n.q),
             "none", "protocol"});
        continue;
      }
      // The guard must hold at every instant of the stay in s.region: [s.t, n.t), or at s.t for
      // a zero-length stay.
      const std::size_t c0 = label_index_at(s.t);
      for (std::size_t c = c0; c < times.size(); ++c) {
        const double from_t = std::max(times[c], s.t);
        if (c > c0 && times[c] >= n.t) break;
        PropSet remote_true = 0;
        for (std::size_t b = 0; b < nba.props.size(); ++b)
          if ((m.remote >> b & 1) &&
              (label_at.empty() ? false : (label_at[c] >> m.global_bit[b] & 1)))
            remote_true |= PropSet{1} << b;
        const PropSet letter = m.region_label[s.region] | remote_true;
        if (!guard_holds(edge->guard, letter)) {
          add_violation({from_t, ar.id, "guard", state_text(sc, s.region, s.q),
                         state_text(sc, n.region, n.q), guard_text(edge->guard, nba.props),
                         props_text(letter, nba.props), "protocol"});
          break;
        }
        if (s.t == n.t) break;
      }
    }
  }
  std::sort(report.violations.begin(), report.violations.end(),
            [](const Violation& x, const Violation& y) {
              return x.t != y.t ? x.t < y.t : x.agent < y.agent;
            });
  return report;
}

Json to_json(const Report& r) {
  Json j;
  j["ok"] = r.ok;
  j["duration"] = r.duration;
  j["violations"] = Json::array();
  for (const auto& v : r.violations)
    j["violations"].push_back({{"t", v.t},
                               {"agent", v.agent},
                               {"kind", v.kind},
                               {"from", v.from},
                               {"to", v.to},
                               {"required", v.required},
                               {"held", v.held},
                               {"cause", v.cause}});
  j["agents"] = Json::array();
  for (const auto& a : r.agents)
    j["agents"].push_back({{"id", a.id},
                           {"group", a.group},
                           {"transitions", a.transitions},
                           {"accepting_visits", a.accepting_visits},
                           {"waiting_time", a.waiting_time},
                           {"locked_time", a.locked_time},
                           {"requests_sent", a.requests_sent},
                           {"requests_resent", a.requests_resent},
                           {"requests_answered", a.requests_answered},
                           {"requests_open", a.requests_open},
                           {"sent", a.sent}});
  j["messages"] = r.messages;
  j["locked_at_end"] = r.locked_at_end;
  j["notes"] = r.notes;
  return j;
}

std::string to_text(const Report& r) {
  std::ostringstream o;
  o << "verification: " << (r.ok ? "OK" : "VIOLATED") << " (" << r.violations.size()
    << " violations over " << format_number(r.duration, 1) << " s)\n";
  for (const auto& v : r.violations)
    o << "  t=" << format_number(v.t, 2) << " " << v.agent << " " << v.kind << " " << v.from
      << " -> " << v.to << ": needs " << v.required << ", held " << v.held << " [" << v.cause
      << "]\n";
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
  return o.str();
}

}  // namespace couplet::verify
