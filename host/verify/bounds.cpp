#include "host/verify/bounds.h"

#include <algorithm>
#include <string>
#include <vector>

#include "host/verify/text.h"

namespace couplet::verify {
namespace {

// When each agent was down.
using Downtime = std::vector<Intervals>;

// The longest piece of [from, to) between failures of helpers serving agent i (each restarts
// the clock: the protocol then has B to recover), with the last such failure (kNone for none).
struct WaitPieces {
  double longest = 0.0;
  double longest_from = 0.0;
  std::size_t last_reset = kNone;
};

WaitPieces wait_pieces(const Replay& replay, std::size_t i, double from, double to) {
  WaitPieces out;
  out.longest_from = from;
  std::vector<double> cuts;
  for (std::size_t f = 0; f < replay.failures.size(); ++f) {
    const FailureRec& fr = replay.failures[f];
    if (fr.rep.t > from && fr.rep.t < to && replay.served(fr.agent, i, fr.rep.t)) {
      cuts.push_back(fr.rep.t);
      out.last_reset = f;
    }
  }
  cuts.push_back(to);
  std::sort(cuts.begin(), cuts.end());
  double piece_from = from;
  for (double c : cuts) {
    if (c - piece_from > out.longest) {
      out.longest = c - piece_from;
      out.longest_from = piece_from;
    }
    piece_from = c;
  }
  return out;
}

// waits_forever: a requester waiting for replies (while it is up) longer than B.
void waits_forever(double bound, const Downtime& failed, Replay& replay, Report& report) {
  for (std::size_t i = 0; i < replay.agents.size(); ++i) {
    const Intervals waits = subtract(merged(replay.agents[i].waits), failed[i]);
    for (const auto& [from, to] : waits) {
      if (to - from <= bound + kEps) continue;
      const WaitPieces p = wait_pieces(replay, i, from, to);
      const bool open = to >= replay.duration - kEps;
      const bool too_long = p.longest > bound + kEps;
      Violation v = Violation::waits_forever(p.longest_from, replay.agents[i].id, bound,
                                             too_long ? p.longest : to - from, open);
      if (too_long) {
        replay.record(report, std::move(v));
      } else {
        v.t = from;
        replay.record(report, std::move(v), p.last_reset);
      }
    }
  }
}

// locked_forever: a helper locked while every requester it serves is down, longer than B.
void locked_forever(double bound, const Downtime& failed, Replay& replay, Report& report) {
  for (std::size_t h = 0; h < replay.agents.size(); ++h) {
    const auto& locks = replay.agents[h].locks;
    Intervals stuck;
    for (const auto& p : locks) {
      if (p.requesters.empty()) continue;
      Intervals part{{p.from, p.to}};
      for (std::size_t r : p.requesters) part = intersect(part, failed[r]);
      for (const auto& x : subtract(part, failed[h])) stuck.push_back(x);
    }
    for (const auto& [from, to] : merged(stuck)) {
      if (to - from <= bound + kEps) continue;
      std::vector<std::string> who;
      for (const auto& p : locks)
        if (p.from <= from + kEps && from < p.to)
          for (std::size_t r : p.requesters) who.push_back(replay.agents[r].id);
      const bool open = to >= replay.duration - kEps;
      replay.record(report, Violation::locked_forever(from, replay.agents[h].id, bound, to - from,
                                                      who, open));
    }
  }
}

// task_unheld: a failed agent's task held by no live agent, longer than B. Only where some
// agent may inherit it: a task nobody has the capacity for waits for its repair by design.
void task_unheld(const scenario::Scenario& sc, double bound, const Downtime& failed, Replay& replay,
                 Report& report) {
  const auto& agents = replay.agents;
  for (const auto& u : replay.unheld) {
    if (u.to - u.from <= bound + kEps) continue;
    const std::size_t owner = u.task;
    const std::string& group = sc.groups[agents[owner].group].name;
    bool candidate = false;
    for (std::size_t c = 0; c < agents.size() && !candidate; ++c) {
      if (c == owner || contains(failed[c], u.from)) continue;
      const auto& inherits = sc.groups[agents[c].group].inherits;
      candidate = std::find(inherits.begin(), inherits.end(), group) != inherits.end();
    }
    const std::string held =
        "held by nobody for " + format_seconds(u.to - u.from) + (u.open ? " (until the end)" : "");
    if (!candidate) {
      report.notes.push_back(agents[owner].id + "'s task " + held + " from t=" +
                             format_seconds(u.from) + ": no live agent may inherit it");
      continue;
    }
    replay.record(report, Violation::task_unheld(u.from, agents[owner].id, bound, held));
  }
}

}  // namespace

void check_bounds(const scenario::Scenario& scenario, double bound, Replay& replay,
                  Report& report) {
  Downtime failed(replay.agents.size());
  for (std::size_t i = 0; i < replay.agents.size(); ++i) failed[i] = replay.failed_intervals(i);
  waits_forever(bound, failed, replay, report);
  locked_forever(bound, failed, replay, report);
  task_unheld(scenario, bound, failed, replay, report);
}

}  // namespace couplet::verify
