#include "host/verify/verifier.h"

#include <algorithm>
#include <cmath>

#include "host/trace/parse.h"
#include "host/util/error.h"
#include "host/verify/bounds.h"
#include "host/verify/labels.h"
#include "host/verify/product.h"
#include "host/verify/replay.h"
#include "host/verify/text.h"
#include "host/verify/whole.h"

namespace couplet::verify {
namespace {

using scenario::Scenario;

// Every failure the schedule names must show in the trace (the host runs it at the first tick
// at or after its time), or the run did not do what the scenario says.
void check_schedule(const Scenario& sc, Replay& replay, Report& report) {
  const double tick = sc.run.tick > 0 ? sc.run.tick : 1.0;
  for (const auto& sf : sc.failures) {
    const auto a = replay.agent_index.find(sf.agent);
    if (a == replay.agent_index.end()) continue;
    const double expected = std::max(1.0, std::ceil(sf.at / tick - 1e-9)) * tick;
    if (expected > replay.duration + kEps) continue;
    const std::string kind = sf.kind == scenario::FailureKind::kCrash ? "crash" : "break";
    bool found = false;
    for (const auto& f : replay.failures)
      if (f.agent == a->second && f.rep.kind == kind && std::abs(f.rep.t - expected) <= tick + kEps)
        found = true;
    if (!found) replay.record(report, Violation::failure_missing(expected, sf.agent, kind));
  }
}

// The hold under which `runner` ran `task` at t, or kNone.
std::size_t hold_at(const Replay& replay, const Visit& v) {
  std::size_t hold = kNone;
  for (std::size_t h = 0; h < replay.holds.size(); ++h) {
    const Hold& hd = replay.holds[h];
    if (hd.runner == v.runner && hd.task == v.task && hd.from <= v.t + kEps && v.t < hd.to + kEps)
      hold = h;
  }
  return hold;
}

// Progress per task: each accepting visit counts for the task's owner, by whoever ran it, and
// for the owner's failures (before, during, after).
void count_progress(const Scenario& sc, const std::vector<Visit>& visits, Replay& replay,
                    Report& report) {
  for (const auto& a : replay.agents) {
    TaskProgress& tp = report.tasks[a.id];
    tp.owner = a.id;
    tp.group = sc.groups[a.group].name;
  }
  for (const Visit& v : visits) {
    if (v.runner != v.task) {
      const std::size_t hold = hold_at(replay, v);
      if (hold == kNone) continue;  // ran the model without holding the task
      const Hold& hd = replay.holds[hold];
      if (hd.failure != kNone && hd.inherit != kNone)
        ++replay.failures[hd.failure].rep.inheritances[hd.inherit].visits;
    }
    TaskProgress& tp = report.tasks[replay.agents[v.task].id];
    ++tp.visits;
    ++tp.by[replay.agents[v.runner].id];
    for (auto& f : replay.failures) {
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

void finish(double bound, Replay& replay, Report& report) {
  std::sort(report.violations.begin(), report.violations.end(),
            [](const Violation& x, const Violation& y) {
              return x.t != y.t ? x.t < y.t : x.agent < y.agent;
            });
  for (const auto& v : report.violations)
    (v.by_failure ? report.failure_violations : report.protocol_violations)++;
  report.ok = report.protocol_violations == 0;
  report.bound = bound;
  for (auto& f : replay.failures) report.failures.push_back(std::move(f.rep));
}

}  // namespace

Report verify_trace(const Scenario& sc, const std::vector<automata::Buchi>& automata,
                    const std::vector<trace::Event>& events, const Options& options) {
  if (automata.size() != sc.groups.size())
    throw UserError("verify: one automaton per group expected");
  const Propositions props = propositions(sc, automata);
  const double bound = options.bound.value_or(2.0 * sc.run.ultimate_time);
  if (!(bound > 0.0) || !std::isfinite(bound))
    throw UserError("verify: the bound must be a positive number of seconds");
  Report report;
  for (const auto& e : events)
    if (const auto* f = std::get_if<trace::Forged>(&e.body)) ++report.forged[f->from.value_or("?")];
  Replay replay = verify::replay(sc, events, report);
  const GlobalLabel label(replay.agents, props.region_bits);
  const std::vector<Visit> visits = check_products({sc, props, label, bound}, replay, report);
  check_bounds(sc, bound, replay, report);
  check_schedule(sc, replay, report);
  count_progress(sc, visits, replay, report);
  finish(bound, replay, report);
  check_whole(events, report);
  return report;
}

Report verify_trace(const Scenario& sc, const std::vector<automata::Buchi>& automata,
                    const std::vector<nlohmann::json>& events, const Options& options) {
  std::vector<trace::Event> typed;
  typed.reserve(events.size());
  for (std::size_t line = 0; line < events.size(); ++line)
    typed.push_back(trace::parse_event(events[line], line + 1));
  return verify_trace(sc, automata, typed, options);
}

}  // namespace couplet::verify
