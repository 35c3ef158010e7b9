#include "host/verify/replay.h"

#include <algorithm>
#include <map>
#include <type_traits>
#include <utility>
#include <variant>

#include "host/verify/text.h"

namespace couplet::verify {
namespace {

using scenario::RegionId;
using scenario::Scenario;

template <class E, class... Ignored>
constexpr bool kOneOf = (std::is_same_v<E, Ignored> || ...);

std::optional<long long> failure_id(const std::optional<std::uint32_t>& id) {
  if (!id) return std::nullopt;
  return static_cast<long long>(*id);
}

long long request_id(const std::optional<std::uint32_t>& id) {
  return id ? static_cast<long long>(*id) : -1LL;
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

  Replay run(const std::vector<trace::Event>& events) {
    add_agents();
    double last_t = 0.0;
    for (std::size_t line = 0; line < events.size(); ++line) {
      const trace::Event& e = events[line];
      last_t = std::max(last_t, e.t);
      const std::size_t i = agent_of(e.agent);
      if (i == kNone) continue;  // host events of no agent
      std::visit([&](const auto& body) { on(i, line, e.t, body); }, e.body);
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

  std::size_t agent_of(const std::optional<std::string>& id) const {
    if (!id) return kNone;
    auto it = out_.agent_index.find(*id);
    return it == out_.agent_index.end() ? kNone : it->second;
  }

  std::optional<std::size_t> group_of(const std::string& name) const {
    for (std::size_t g = 0; g < sc_.groups.size(); ++g)
      if (sc_.groups[g].name == name) return g;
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
    rec.rep.cause = kind + " of " + out_.agents[a].id + " at " + format_seconds(t);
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
  // One handler per event the replay reads; `line` indexes the trace (0-based), t is the time.
  void on(std::size_t i, std::size_t line, double t, const trace::Boot& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Arrive& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Crash& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Break& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Repair& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Warning& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Inherit& e);
  void on(std::size_t i, std::size_t line, double t, const trace::ModelSwitch& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Return& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Wait& e);
  void on(std::size_t i, std::size_t line, double t, const trace::WaitEnd& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Depart& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Elected& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Confirmed& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Unlock& e);
  void on(std::size_t i, std::size_t line, double t, const trace::ModeChange& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Request& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Replied& e);
  void on(std::size_t i, std::size_t line, double t, const trace::Stats& e);
  // The events that change nothing the verifier checks; a new event must be read or listed.
  template <class E>
  void on(std::size_t, std::size_t, double, const E&) {
    static_assert(kOneOf<E, trace::Plan, trace::Accept, trace::Bid, trace::Reply, trace::Confirm,
                         trace::InheritBid, trace::Fault, trace::PeerUp, trace::PeerLost,
                         trace::Dropped, trace::Forged, trace::Run, trace::Loss, trace::End>,
                  "an event the replay neither reads nor ignores");
  }
  // `boot` and `arrive`: a stay at region r in state q, or a trace violation.
  void on_place(std::size_t i, std::size_t line, double t, const std::string& region,
                const std::optional<std::uint32_t>& q, const trace::Boot* boot);
  void on_boot(std::size_t i, std::size_t line, double t, const trace::Boot& e, RegionId r,
               std::uint32_t q);
  void on_arrive(std::size_t i, std::size_t line, double t, RegionId r, std::uint32_t q);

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

void Replayer::on(std::size_t i, std::size_t line, double t, const trace::Boot& e) {
  on_place(i, line, t, e.region, e.q, &e);
}

void Replayer::on(std::size_t i, std::size_t line, double t, const trace::Arrive& e) {
  on_place(i, line, t, e.region, e.q, nullptr);
}

void Replayer::on_place(std::size_t i, std::size_t line, double t, const std::string& region,
                        const std::optional<std::uint32_t>& q, const trace::Boot* boot) {
  const auto r = sc_.workspace.find(region);
  if (!r || !q) {
    out_.record(report_,
                Violation::trace(t, out_.agents[i].id, "region and q", "missing or unknown"));
    return;
  }
  if (boot != nullptr)
    on_boot(i, line, t, *boot, *r, *q);
  else
    on_arrive(i, line, t, *r, *q);
  out_.agents[i].occupancy.push_back({t, static_cast<int>(*r)});
}

void Replayer::on_boot(std::size_t i, std::size_t line, double t, const trace::Boot& e, RegionId r,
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
    if (const auto g = group_of(e.model)) seg_group = *g;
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

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Crash& e) {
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
  on_failure(i, t, "crash", failure_id(e.failure));
  a.crashed = true;
  a.broken = false;
  close_holds(i, t);
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Break& e) {
  on_failure(i, t, "break", failure_id(e.failure));
  state_[i].broken = true;
  state_[i].moved_reported = false;
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Repair& e) {
  std::size_t f = failure_by_id(failure_id(e.failure));
  if (f == kNone) f = out_.latest_failure(i, t, true);
  if (f == kNone) f = out_.latest_failure(i, t);
  if (f != kNone && out_.failures[f].rep.kind == "break") state_[i].broken = false;
  on_repair(i, t, f);
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Warning& e) {
  const std::size_t f = failure_of(failure_id(e.failure), agent_of(e.failed), t);
  if (f == kNone) return;
  FailureReport& fr = out_.failures[f].rep;
  if (e.sent && fr.reporter.empty()) {
    fr.warning_t = t;
    fr.reporter = out_.agents[i].id;
  } else if (!fr.warning_t) {
    fr.warning_t = t;  // learnt of it (no sender known yet)
  }
}

void Replayer::on(std::size_t i, std::size_t line, double t, const trace::Inherit& e) {
  AgentRun& run = out_.agents[i];
  std::size_t task = agent_of(e.task);
  if (task == kNone) task = agent_of(e.failed);
  const auto id = failure_id(e.failure);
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
  inh.cost = e.cost;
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

void Replayer::on(std::size_t i, std::size_t line, double t, const trace::ModelSwitch& e) {
  AgentState& a = state_[i];
  AgentRun& run = out_.agents[i];
  const auto g = group_of(e.model);
  if (!g) {
    out_.record(report_,
                Violation::trace(t, run.id, "a model naming a group", numbered("line ", line + 1)));
    return;
  }
  std::size_t task = agent_of(e.task);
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

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Return& e) {
  AgentRun& run = out_.agents[i];
  if (e.role == wire::ReturnRole::kInheritor) {
    if (!run.stays.empty()) run.stays.back().q_free = true;
    for (auto& h : out_.holds)
      if (h.runner == i && h.to > t && h.failure != kNone && h.inherit != kNone) {
        Inheritance& inh = out_.failures[h.failure].rep.inheritances[h.inherit];
        if (!inh.return_t) inh.return_t = t;
      }
    close_holds(i, t);
  } else {
    std::size_t f = failure_by_id(failure_id(e.failure));
    if (f == kNone) f = out_.latest_failure(i, t);
    if (f != kNone && !out_.failures[f].rep.return_t) out_.failures[f].rep.return_t = t;
  }
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Wait& e) {
  if (e.reason == wire::WaitReason::kReplies && state_[i].wait_since < 0) state_[i].wait_since = t;
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::WaitEnd&) {
  state_[i].end_wait(out_.agents[i], t);
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Depart& e) {
  AgentState& a = state_[i];
  a.end_wait(out_.agents[i], t);
  if (a.broken && !a.moved_reported) {
    a.moved_reported = true;
    out_.record(report_, Violation::moved_while_broken(t, out_.agents[i].id, e.region,
                                                       e.to.value_or(""), "departed"));
  }
}

// `elected`, `confirmed` and `unlock`: the pieces of a helper's lock.
void Replayer::on(std::size_t i, std::size_t, double t, const trace::Elected& e) {
  AgentState& a = state_[i];
  const std::size_t r = agent_of(e.requester);
  a.close_piece(out_.agents[i], t);
  if (!a.locked) a.piece_from = t;
  a.locked = true;
  if (r != kNone) a.served.insert({r, request_id(e.request)});
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Confirmed& e) {
  AgentState& a = state_[i];
  const auto key = std::make_pair(agent_of(e.requester), request_id(e.request));
  if (a.locked && a.served.count(key)) {
    a.close_piece(out_.agents[i], t);
    a.served.erase(key);
  }
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::Unlock&) {
  state_[i].unlock(out_.agents[i], t);
}

void Replayer::on(std::size_t i, std::size_t, double t, const trace::ModeChange& e) {
  AgentState& a = state_[i];
  if (e.mode == trace::Mode::kLocked && a.locked_since < 0) {
    a.locked_since = t;
    locked_now_.insert(i);
    if (!a.locked) {
      a.locked = true;
      a.piece_from = t;
    }
  } else if (e.mode != trace::Mode::kLocked) {
    if (a.locked_since >= 0) {
      report_.agents[i].locked_time += t - a.locked_since;
      a.locked_since = -1.0;
      locked_now_.erase(i);
    }
    // A broken helper still holds its region.
    if (e.mode != trace::Mode::kBroken) a.unlock(out_.agents[i], t);
  }
}

void Replayer::on(std::size_t i, std::size_t, double, const trace::Request& e) {
  AgentReport& ar = report_.agents[i];
  if (e.resend > 0)
    ++ar.requests_resent;
  else
    ++ar.requests_sent;
  auto key = std::make_pair(i, request_id(e.request));
  if (!answered_.count(key) && !open_requests_.count(key))
    open_requests_[key] = std::set<std::string>(e.props.begin(), e.props.end());
}

void Replayer::on(std::size_t i, std::size_t, double, const trace::Replied& e) {
  auto key = std::make_pair(i, request_id(e.request));
  auto it = open_requests_.find(key);
  if (it == open_requests_.end()) return;
  it->second.erase(e.prop);
  if (it->second.empty()) {
    open_requests_.erase(it);
    answered_.insert(key);
    ++report_.agents[i].requests_answered;
  }
}

void Replayer::on(std::size_t i, std::size_t, double, const trace::Stats& e) {
  for (const auto& [type, count] : e.sent) {
    report_.agents[i].sent[type] += static_cast<std::size_t>(count);
    report_.messages[type] += static_cast<std::size_t>(count);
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

Replay replay(const Scenario& scenario, const std::vector<trace::Event>& events, Report& report) {
  return Replayer(scenario, report).run(events);
}

}  // namespace couplet::verify
