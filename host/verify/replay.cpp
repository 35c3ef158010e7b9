#include "host/verify/replay.h"

#include <algorithm>
#include <map>
#include <utility>

#include "host/verify/text.h"

namespace couplet::verify {
namespace {

using scenario::RegionId;
using scenario::Scenario;
using Json = nlohmann::json;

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

// What an agent is doing while the trace is replayed; its findings go to its AgentRun.
struct AgentState {
  double wait_since = -1.0;    // waiting for replies since
  double locked_since = -1.0;  // mode locked since (locked_time)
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

  void close_piece(AgentRun& run, double t) {
    if (!locked) return;
    std::set<std::size_t> who;
    for (const auto& key : served) who.insert(key.first);
    if (t > piece_from) run.locks.push_back({piece_from, t, who});
    piece_from = t;
  }
  void end_wait(AgentRun& run, double t) {
    if (wait_since >= 0) run.waits.emplace_back(wait_since, t);
    wait_since = -1.0;
  }
  void unlock(AgentRun& run, double t) {
    close_piece(run, t);
    locked = false;
    served.clear();
  }
};

class Replayer {
 public:
  Replayer(const Scenario& sc, Report& report) : sc_(sc), report_(report) {}

  Replay run(const std::vector<Json>& events) {
    add_agents();
    double last_t = 0.0;
    for (std::size_t line = 0; line < events.size(); ++line) {
      const Json& e = events[line];
      if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) {
        out_.record(report_, Violation::trace(0.0, "", "an event with a time",
                                              numbered("line ", line + 1) + " has none"));
        continue;
      }
      const double t = e["t"].get<double>();
      last_t = std::max(last_t, t);
      const std::size_t i = agent_of(e, "agent");
      if (i == kNone) continue;  // host events of no agent
      read_agent_event(i, line, t, e);
    }
    end_of_run(last_t);
    return std::move(out_);
  }

 private:
  void add_agents() {
    for (std::size_t g = 0; g < sc_.groups.size(); ++g)
      for (const auto& a : sc_.groups[g].agents) {
        out_.agent_index[a.id] = out_.agents.size();
        AgentRun run;
        run.id = a.id;
        run.group = g;
        run.start = a.start;
        out_.agents.push_back(std::move(run));
        report_.agents.push_back({});
        report_.agents.back().id = a.id;
        report_.agents.back().group = sc_.groups[g].name;
      }
    state_.resize(out_.agents.size());
    holder_.resize(out_.agents.size());
    for (std::size_t i = 0; i < holder_.size(); ++i) holder_[i] = i;
    unheld_since_.assign(out_.agents.size(), -1.0);
  }

  // What stays open when the trace ends is closed at its last event.
  void end_of_run(double last_t) {
    out_.duration = last_t;
    report_.duration = last_t;
    for (std::size_t i = 0; i < out_.agents.size(); ++i) {
      AgentState& a = state_[i];
      if (a.locked_since >= 0) report_.agents[i].locked_time += last_t - a.locked_since;
      a.end_wait(out_.agents[i], last_t);
      a.unlock(out_.agents[i], last_t);
    }
    for (std::size_t i = 0; i < out_.agents.size(); ++i)
      for (const auto& [from, to] : out_.agents[i].waits)
        report_.agents[i].waiting_time += to - from;
    for (const auto& [key, props] : open_requests_) {
      (void)props;
      ++report_.agents[key.first].requests_open;
    }
    report_.locked_at_end = locked_now_.size();
    for (std::size_t x = 0; x < holder_.size(); ++x)
      if (holder_[x] == kNone && unheld_since_[x] >= 0)
        out_.unheld.push_back({x, unheld_since_[x], last_t, true});
    for (auto& h : out_.holds) h.to = std::min(h.to, last_t);
  }

  std::size_t agent_of(const Json& e, const char* key) const {
    auto it = out_.agent_index.find(str(e, key));
    return it == out_.agent_index.end() ? kNone : it->second;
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

  // ---- failures and who holds a task -------------------------------------------------------
  std::size_t failure_by_id(std::optional<long long> id) const {
    if (!id) return kNone;
    for (std::size_t f = 0; f < out_.failures.size(); ++f)
      if (out_.failures[f].rep.id == id) return f;
    return kNone;
  }

  // The failure an event refers to: by its id, else the latest one of `agent`.
  std::size_t failure_of(std::optional<long long> id, std::size_t agent, double t) {
    std::size_t f = failure_by_id(id);
    if (f == kNone && agent != kNone) {
      f = out_.latest_failure(agent, t);
      if (f != kNone && id && !out_.failures[f].rep.id) out_.failures[f].rep.id = id;
    }
    return f;
  }

  void unheld_from(std::size_t task, double t) {
    holder_[task] = kNone;
    unheld_since_[task] = t;
  }
  void held_by(std::size_t task, std::size_t runner, double t) {
    if (holder_[task] == kNone && unheld_since_[task] >= 0)
      out_.unheld.push_back({task, unheld_since_[task], t, false});
    unheld_since_[task] = -1.0;
    holder_[task] = runner;
  }

  void on_failure(std::size_t a, double t, const std::string& kind, std::optional<long long> id) {
    FailureRec rec;
    rec.agent = a;
    rec.rep.agent = out_.agents[a].id;
    rec.rep.kind = kind;
    rec.rep.t = t;
    rec.rep.id = id;
    rec.rep.cause = kind + " of " + out_.agents[a].id + " at " + seconds(t);
    const auto& stays = out_.agents[a].stays;
    rec.region = stays.empty() ? kDead : static_cast<int>(stays.back().region);
    out_.failures.push_back(std::move(rec));
    for (std::size_t x = 0; x < holder_.size(); ++x)
      if (holder_[x] == a) unheld_from(x, t);
  }

  void on_repair(std::size_t a, double t, std::size_t f) {
    if (f != kNone && !out_.failures[f].rep.repair_t) out_.failures[f].rep.repair_t = t;
    if (holder_[a] != a) held_by(a, a, t);
  }

  void close_holds(std::size_t runner, double t) {
    for (auto& h : out_.holds)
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

  bool failed_now(std::size_t a) const { return state_[a].broken || state_[a].crashed; }

  // ---- the events ----------------------------------------------------------------------------
  void read_agent_event(std::size_t i, std::size_t line, double t, const Json& e);
  void on_place(std::size_t i, std::size_t line, double t, const Json& e, bool boot);
  void on_boot(std::size_t i, std::size_t line, double t, const Json& e, RegionId r,
               std::uint32_t q);
  void on_arrive(std::size_t i, std::size_t line, double t, RegionId r, std::uint32_t q);
  void on_crash(std::size_t i, double t, const Json& e);
  void on_repair_event(std::size_t i, double t, const Json& e);
  void on_warning(std::size_t i, double t, const Json& e);
  void on_inherit(std::size_t i, std::size_t line, double t, const Json& e);
  void on_model(std::size_t i, std::size_t line, double t, const Json& e);
  void on_return(std::size_t i, double t, const Json& e);
  void on_depart(std::size_t i, double t, const Json& e);
  void on_lock_event(std::size_t i, double t, const std::string& ev, const Json& e);
  void on_mode(std::size_t i, double t, const Json& e);
  void on_request(std::size_t i, const Json& e);
  void on_replied(std::size_t i, const Json& e);
  void on_stats(std::size_t i, const Json& e);

  const Scenario& sc_;
  Report& report_;
  Replay out_;
  std::vector<AgentState> state_;
  std::vector<std::size_t> holder_;  // task owner → agent holding it (kNone: nobody)
  std::vector<double> unheld_since_;
  std::map<std::pair<std::size_t, long long>, std::set<std::string>> open_requests_;
  std::set<std::pair<std::size_t, long long>> answered_;
  std::set<std::size_t> locked_now_;
};

void Replayer::read_agent_event(std::size_t i, std::size_t line, double t, const Json& e) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  const std::string& ev = str(e, "event");
  if (ev == "boot" || ev == "arrive") {
    on_place(i, line, t, e, ev == "boot");
  } else if (ev == "crash") {
    on_crash(i, t, e);
  } else if (ev == "break") {
    on_failure(i, t, "break", integer(e, "failure"));
    a.broken = true;
    a.moved_reported = false;
  } else if (ev == "repair") {
    on_repair_event(i, t, e);
  } else if (ev == "warning") {
    on_warning(i, t, e);
  } else if (ev == "inherit") {
    on_inherit(i, line, t, e);
  } else if (ev == "model") {
    on_model(i, line, t, e);
  } else if (ev == "return") {
    on_return(i, t, e);
  } else if (ev == "wait") {
    if (str(e, "reason") == "replies" && a.wait_since < 0) a.wait_since = t;
  } else if (ev == "wait_end") {
    a.end_wait(run, t);
  } else if (ev == "depart") {
    on_depart(i, t, e);
  } else if (ev == "elected" || ev == "confirmed" || ev == "unlock") {
    on_lock_event(i, t, ev, e);
  } else if (ev == "mode") {
    on_mode(i, t, e);
  } else if (ev == "request") {
    on_request(i, e);
  } else if (ev == "replied") {
    on_replied(i, e);
  } else if (ev == "stats") {
    on_stats(i, e);
  }
}

void Replayer::on_place(std::size_t i, std::size_t line, double t, const Json& e, bool boot) {
  const auto r = sc_.workspace.find(str(e, "region"));
  if (!r || !e.contains("q") || !e["q"].is_number_integer() || e["q"].get<long long>() < 0) {
    out_.record(report_,
                Violation::trace(t, out_.agents[i].id, "region and q", "missing or unknown"));
    return;
  }
  const auto q = e["q"].get<std::uint32_t>();
  if (boot)
    on_boot(i, line, t, e, *r, q);
  else
    on_arrive(i, line, t, *r, q);
  out_.agents[i].occupancy.push_back({t, static_cast<int>(*r)});
}

void Replayer::on_boot(std::size_t i, std::size_t line, double t, const Json& e, RegionId r,
                       std::uint32_t q) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  const bool restart = a.booted;  // a second boot follows a crash, whatever it says
  a.booted = true;
  a.pending_group.reset();
  double since = t;
  if (restart) {
    ++report_.agents[i].restarts;
    if (run.stays.empty() || run.stays.back().region != r) {
      const std::string last =
          run.stays.empty() ? "its start" : sc_.workspace.regions[run.stays.back().region].id;
      out_.record(report_, Violation::teleport(t, run.id, last, sc_.workspace.regions[r].id));
    } else {
      since = run.stays.back().since;
    }
    const std::size_t f = out_.latest_failure(i, t, true);
    if (f != kNone && out_.failures[f].rep.kind == "crash") on_repair(i, t, f);
    a.crashed = false;
    a.broken = false;
  }
  // A restart in another group's workspace stands in that group's product (`model`).
  std::size_t seg_group = run.group;
  if (restart)
    if (const auto g = group_of(e, "model")) seg_group = *g;
  run.segments.push_back({seg_group, i, restart ? SegmentStart::kRestart : SegmentStart::kBoot});
  run.stays.push_back({t, r, q, line, run.segments.size() - 1, since});
}

void Replayer::on_arrive(std::size_t i, std::size_t line, double t, RegionId r, std::uint32_t q) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  if (run.stays.empty()) {  // a trace without the boot: the first state is checked as one
    a.booted = true;
    run.segments.push_back({run.group, i, SegmentStart::kBoot});
  }
  const RegionId from = run.stays.empty() ? r : run.stays.back().region;
  if (a.broken && from != r && !a.moved_reported) {
    a.moved_reported = true;
    const std::string& to = sc_.workspace.regions[r].id;
    out_.record(report_, Violation::moved_while_broken(t, run.id, sc_.workspace.regions[from].id,
                                                       to, "arrived at " + to));
  }
  if (a.pending_group) {
    run.segments.push_back({*a.pending_group, a.pending_task, SegmentStart::kModel});
    a.pending_group.reset();
  }
  const double since = (!run.stays.empty() && from == r) ? run.stays.back().since : t;
  run.stays.push_back({t, r, q, line, run.segments.size() - 1, since});
}

void Replayer::on_crash(std::size_t i, double t, const Json& e) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  run.occupancy.push_back({t, kDead});
  a.end_wait(run, t);
  if (a.locked_since >= 0) {
    report_.agents[i].locked_time += t - a.locked_since;
    a.locked_since = -1.0;
  }
  a.unlock(run, t);
  locked_now_.erase(i);
  on_failure(i, t, "crash", integer(e, "failure"));
  a.crashed = true;
  a.broken = false;
  close_holds(i, t);
}

void Replayer::on_repair_event(std::size_t i, double t, const Json& e) {
  std::size_t f = failure_by_id(integer(e, "failure"));
  if (f == kNone) f = out_.latest_failure(i, t, true);
  if (f == kNone) f = out_.latest_failure(i, t);
  if (f != kNone && out_.failures[f].rep.kind == "break") state_[i].broken = false;
  on_repair(i, t, f);
}

void Replayer::on_warning(std::size_t i, double t, const Json& e) {
  const std::size_t failed = agent_of(e, "failed");
  const std::size_t f = failure_of(integer(e, "failure"), failed, t);
  if (f == kNone) return;
  FailureReport& fr = out_.failures[f].rep;
  const bool sent = e.contains("sent") && e["sent"].is_boolean() && e["sent"].get<bool>();
  if (sent && fr.reporter.empty()) {
    fr.warning_t = t;
    fr.reporter = out_.agents[i].id;
  } else if (!fr.warning_t) {
    fr.warning_t = t;  // learnt of it (no sender known yet)
  }
}

void Replayer::on_inherit(std::size_t i, std::size_t line, double t, const Json& e) {
  AgentRun& run = out_.agents[i];
  std::size_t task = agent_of(e, "task");
  if (task == kNone) task = agent_of(e, "failed");
  const auto id = integer(e, "failure");
  std::size_t f = failure_by_id(id);
  if (f == kNone && task != kNone) f = failure_of(id, task, t);
  if (task == kNone && f != kNone) task = out_.failures[f].agent;
  if (task == kNone) {
    out_.record(report_, Violation::trace(t, run.id, "the task an inherit takes over",
                                          numbered("line ", line + 1) + " names none"));
    return;
  }
  Inheritance inh;
  inh.agent = run.id;
  inh.cost = number(e, "cost");
  inh.t = t;
  std::size_t k = kNone;
  if (f != kNone) {
    out_.failures[f].rep.inheritances.push_back(inh);
    k = out_.failures[f].rep.inheritances.size() - 1;
  }
  out_.holds.push_back({i, task, t, std::numeric_limits<double>::infinity(), f, k});
  state_[i].inherited_task = task;
  if (!run.stays.empty()) run.stays.back().q_free = true;
  held_by(task, i, t);
}

void Replayer::on_model(std::size_t i, std::size_t line, double t, const Json& e) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  const auto g = group_of(e, "model");
  if (!g) {
    out_.record(report_,
                Violation::trace(t, run.id, "a model naming a group", numbered("line ", line + 1)));
    return;
  }
  std::size_t task = agent_of(e, "task");
  if (task == kNone) task = *g == run.group ? i : a.inherited_task;
  if (task == kNone) task = i;
  a.pending_group = *g;
  a.pending_task = task;
  a.end_wait(run, t);
  ++report_.agents[i].model_switches;
  for (auto& h : out_.holds)
    if (h.runner == i && h.failure != kNone && h.inherit != kNone) {
      Inheritance& inh = out_.failures[h.failure].rep.inheritances[h.inherit];
      if (task == h.task && task != i && !inh.entered_t) inh.entered_t = t;
      if (task == i && inh.entered_t && !inh.back_t) inh.back_t = t;
    }
}

void Replayer::on_return(std::size_t i, double t, const Json& e) {
  AgentRun& run = out_.agents[i];
  if (str(e, "role") == "inheritor") {
    if (!run.stays.empty()) run.stays.back().q_free = true;
    for (auto& h : out_.holds)
      if (h.runner == i && h.to > t && h.failure != kNone && h.inherit != kNone) {
        Inheritance& inh = out_.failures[h.failure].rep.inheritances[h.inherit];
        if (!inh.return_t) inh.return_t = t;
      }
    close_holds(i, t);
  } else {
    std::size_t f = failure_by_id(integer(e, "failure"));
    if (f == kNone) f = out_.latest_failure(i, t);
    if (f != kNone && !out_.failures[f].rep.return_t) out_.failures[f].rep.return_t = t;
  }
}

void Replayer::on_depart(std::size_t i, double t, const Json& e) {
  AgentState& a = state_[i];
  a.end_wait(out_.agents[i], t);
  if (a.broken && !a.moved_reported) {
    a.moved_reported = true;
    out_.record(report_, Violation::moved_while_broken(t, out_.agents[i].id, str(e, "region"),
                                                       str(e, "to"), "departed"));
  }
}

// `elected`, `confirmed` and `unlock`: the pieces of a helper's lock.
void Replayer::on_lock_event(std::size_t i, double t, const std::string& ev, const Json& e) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  if (ev == "unlock") {
    a.unlock(run, t);
    return;
  }
  const std::size_t r = agent_of(e, "requester");
  const auto key = std::make_pair(r, e.value("request", -1LL));
  if (ev == "elected") {
    a.close_piece(run, t);
    if (!a.locked) a.piece_from = t;
    a.locked = true;
    if (r != kNone) a.served.insert(key);
  } else if (a.locked && a.served.count(key)) {  // confirmed
    a.close_piece(run, t);
    a.served.erase(key);
  }
}

void Replayer::on_mode(std::size_t i, double t, const Json& e) {
  AgentState& a = state_[i];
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
      report_.agents[i].locked_time += t - a.locked_since;
      a.locked_since = -1.0;
      locked_now_.erase(i);
    }
    if (mode != "broken") a.unlock(out_.agents[i], t);  // a broken helper still holds its region
  }
}

void Replayer::on_request(std::size_t i, const Json& e) {
  AgentReport& ar = report_.agents[i];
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
}

void Replayer::on_replied(std::size_t i, const Json& e) {
  auto key = std::make_pair(i, e.value("request", -1LL));
  auto it = open_requests_.find(key);
  if (it == open_requests_.end()) return;
  it->second.erase(str(e, "prop"));
  if (it->second.empty()) {
    open_requests_.erase(it);
    answered_.insert(key);
    ++report_.agents[i].requests_answered;
  }
}

void Replayer::on_stats(std::size_t i, const Json& e) {
  if (!e.contains("sent") || !e["sent"].is_object()) return;
  for (const auto& [type, count] : e["sent"].items())
    if (count.is_number_integer() && count.get<long long>() >= 0) {
      report_.agents[i].sent[type] += count.get<std::size_t>();
      report_.messages[type] += count.get<std::size_t>();
    }
}

}  // namespace

std::size_t Replay::latest_failure(std::size_t agent, double t, bool unrepaired) const {
  for (std::size_t f = failures.size(); f-- > 0;)
    if (failures[f].agent == agent && failures[f].rep.t <= t + kEps &&
        (!unrepaired || !failures[f].rep.repair_t))
      return f;
  return kNone;
}

bool Replay::served(std::size_t h, std::size_t r, double t) const {
  for (const auto& p : agents[h].locks)
    if (p.from <= t + kEps && t <= p.to + kEps && p.requesters.count(r)) return true;
  return false;
}

Intervals Replay::failed_intervals(std::size_t a) const {
  Intervals v;
  for (const auto& f : failures)
    if (f.agent == a) v.emplace_back(f.rep.t, f.rep.repair_t.value_or(duration + 1.0));
  return merged(v);
}

void Replay::record(Report& report, Violation v, std::size_t failure) {
  if (failure != kNone) {
    v.cause = failures[failure].rep.cause;
    v.by_failure = true;
    ++failures[failure].rep.violations;
  }
  report.violations.push_back(std::move(v));
}

Replay replay(const Scenario& scenario, const std::vector<Json>& events, Report& report) {
  return Replayer(scenario, report).run(events);
}

}  // namespace couplet::verify
