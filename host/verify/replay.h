// The verifier's first pass: the trace replayed agent by agent into stays (where it stood in
// which automaton state), segments (the pieces of its run, split by model switches and
// restarts), occupancy (for the global label), waits for replies, locks as a helper, and the
// injected failures with the holds of whoever inherited a failed agent's task.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "host/scenario/scenario.h"
#include "host/trace/events.h"
#include "host/verify/intervals.h"
#include "host/verify/report.h"

namespace couplet::verify {

inline constexpr int kDead = -1;  // an occupancy's region after a crash
inline constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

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
  scenario::RegionId region;
  std::uint32_t q;
  std::size_t line;     // trace line, for messages
  std::size_t segment;  // index into the agent's segments
  double since;         // arrival in this region in body (a restart stays where it crashed)
  // Its automaton state no longer binds the next step: an inheritor leaves from any state of its
  // region when it inherits (into the inherited task) and when it returns (back to its own), as
  // the union searches start from every state at the agent's region (Sec. VI, Algorithm 4).
  bool q_free = false;
};

// A helper's lock, piecewise: the requesters it serves over [from, to).
struct LockPiece {
  double from;
  double to;
  std::set<std::size_t> requesters;
};

struct AgentRun {
  std::string id;
  std::size_t group;
  scenario::RegionId start;
  std::vector<Stay> stays;
  std::vector<Segment> segments;
  std::vector<Occupancy> occupancy;
  Intervals waits;  // waits for replies
  std::vector<LockPiece> locks;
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

// A failed agent's task held by nobody over [from, to); `open`: until the end of the run.
struct Unheld {
  std::size_t task;
  double from;
  double to;
  bool open;
};

struct Replay {
  std::vector<AgentRun> agents;  // in scenario order: group by group
  std::unordered_map<std::string, std::size_t> agent_index;
  std::vector<FailureRec> failures;
  std::vector<Hold> holds;
  std::vector<Unheld> unheld;
  double duration = 0.0;  // the time of the last event

  // The latest failure of `agent` at or before t (optionally only unrepaired ones), or kNone.
  [[nodiscard]] std::size_t latest_failure(std::size_t agent, double t,
                                           bool unrepaired = false) const;
  // Did helper h serve requester r at time t?
  [[nodiscard]] bool served(std::size_t h, std::size_t r, double t) const;
  // When agent a was down (broken or crashed), up to its repair or past the end.
  [[nodiscard]] Intervals failed_intervals(std::size_t a) const;
  // Adds v to the report; with a failure (an index into failures), as that failure's.
  void record(Report& report, Violation v, std::size_t failure = kNone);
};

// Replays the events of trace.jsonl (in order) for the scenario's agents; events of agents the
// scenario does not name are skipped. Fills the report's agents, messages, duration and
// locked_at_end, and adds the violations the replay itself finds (stays it cannot place, switches
// it cannot follow, teleports, moves while broken).
[[nodiscard]] Replay replay(const scenario::Scenario& scenario,
                            const std::vector<trace::Event>& events, Report& report);

}  // namespace couplet::verify
