// What each agent did over a run, reconstructed from its trace: where it was (legs between
// depart and arrive, interpolated linearly), which state it was in (normal, requesting, locked,
// broken, inheriting, crashed), whom it served, and which requester–helper pairs were engaged.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include "host/scenario/scenario.h"
#include "host/trace/events.h"

namespace couplet::report {

enum class AgentState { kNormal, kRequesting, kLocked, kBroken, kInheriting, kCrashed };
inline constexpr std::size_t kStateCount = 6;

[[nodiscard]] const char* to_string(AgentState state);

// [t0, t1) in one state. `partners`: for a locked segment the requesters it serves, for a
// requesting one the helpers that replied (the ids Fig. 3 writes at the start of a section).
struct StateSegment {
  double t0 = 0.0;
  double t1 = 0.0;
  AgentState state = AgentState::kNormal;
  std::vector<std::string> partners;
};

// The agent travels from `from` (at t0, its depart) to `to` (at t1, its arrive), running group
// `model`'s model when it arrives (its own group's, or an inherited task's after a `model` event).
struct Leg {
  double t0 = 0.0;
  double t1 = 0.0;
  scenario::RegionId from = 0;
  scenario::RegionId to = 0;
  std::size_t model = 0;
};

// From t on the agent runs group `group`'s model for the task of agent `task` (trace `boot` and
// `model` events; failures contract).
struct ModelSpan {
  double t = 0.0;
  std::size_t group = 0;
  std::string task;
};

// A failure and what follows it, as marked on the Gantt chart and the map; `kind` is the trace
// event's name (failures contract): "break", "crash", "repair", "warning" (the broadcaster's),
// "inherit", "model", "return".
struct Mark {
  double t = 0.0;
  std::string kind;
  std::string text;  // one line for a tooltip
};

struct AgentTimeline {
  std::string id;
  std::size_t group = 0;
  scenario::RegionId start = 0;  // where it booted (the scenario's start without a boot event)
  std::vector<Leg> legs;         // by t0
  std::vector<StateSegment> segments;  // contiguous from 0 to the run's duration
  std::vector<Mark> marks;
  std::vector<ModelSpan> models;  // by t; the first is its own group's from 0
  std::size_t accepting_visits = 0;
};

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// A helper serving one request of a requester: from its election (or the first Reply seen)
// until the requester's Confirm, the helper's confirmed/unlock, or the end of the run.
struct Engagement {
  std::string requester;
  std::string helper;
  long long request = -1;
  std::vector<std::string> props;
  double t0 = 0.0;          // elected
  double t_reply = kNever;  // the helper is at the providing region and has replied
  double t1 = 0.0;          // released
};

struct Timeline {
  double duration = 0.0;  // last event time
  double tick = 0.5;
  std::vector<AgentTimeline> agents;  // in scenario order (group by group)
  std::vector<Engagement> engagements;
};

// Events are read in order (events of agents the scenario does not know are skipped). The
// scenario gives agent order, start regions and tick.
[[nodiscard]] Timeline build_timeline(const scenario::Scenario& scenario,
                                      const std::vector<trace::Event>& events);

// Position in metres at time t (linear along the current leg).
[[nodiscard]] Eigen::Vector2d position_at(const AgentTimeline& agent,
                                          const scenario::Workspace& workspace, double t);
[[nodiscard]] AgentState state_at(const AgentTimeline& agent, double t);
// The model the agent runs at time t.
[[nodiscard]] const ModelSpan& model_at(const AgentTimeline& agent, double t);

}  // namespace couplet::report
