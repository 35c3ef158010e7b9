// The orchestrator behind `couplet run` (docs/design.md §4; docs/protocol.md): starts
// every deployed agent binary as its own process on loopback, serves the control link, keeps
// lockstep time (Tick / TickDone) or starts and ends a realtime run, injects the scenario's
// failures (Break / Repair, or SIGKILL and a restart; docs/failures.md), collects the agents'
// trace events into RUNDIR/trace.jsonl and writes RUNDIR/summary.json, and stops the agents
// cleanly (Stop, then SIGKILL after a grace period). The agents talk to each other directly.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/deploy/agents.h"
#include "host/image/model_data.h"
#include "host/run/schedule.h"
#include "host/scenario/scenario.h"
#include "shared/wire/messages.h"

namespace couplet::run {

// What a test hook sees of a run in progress.
struct RunView {
  std::vector<std::string> agent_ids;      // by deployment index
  std::vector<std::uint16_t> agent_ports;  // where each agent listens (127.0.0.1)
  std::vector<int> pids;                   // of the current process (the last one after a restart)
  std::vector<bool> down;                  // crashed by an injected failure and not restarted yet
  std::uint16_t control_port = 0;
};

// Above what an agent can send in one tick: its core's kMaxTraces, a link event per peer and
// direction, a drop count per reason and its losses.
inline constexpr std::uint32_t kDefaultTraceBound = 1024;

struct RunOptions {
  // Length of the run: `ticks` lockstep ticks, or `duration` simulated seconds (either clock);
  // neither gives 100 ticks.
  std::optional<std::uint32_t> ticks;
  std::optional<double> duration;
  wire::ClockMode clock = wire::ClockMode::kLockstep;
  std::uint64_t seed = 0;
  double scale = 1.0;  // realtime: simulated seconds per wall second
  // Created if missing; logs/, trace.jsonl, summary.json go here (an earlier run's set aside
  // into previous-N/ first, see rundir.h).
  std::string rundir;
  // Written into the trace's `run` line: the digest of the scenario file the run is of
  // (file_digest of RUNDIR/scenario.json); verify refuses a scenario with another.
  std::optional<std::string> scenario_digest;
  // Trace events one agent may send in one tick; more are lost (a `loss` line says how many).
  std::uint32_t trace_bound = kDefaultTraceBound;
  bool quiet = false;  // no progress line even on a terminal
  // Patch fresh loopback ports into the binaries' records before starting them.
  bool assign_ports = true;
  double boot_timeout = 0.0;   // seconds until every agent reports TickDone(0); 0: 10 + 0.1/agent
  double tick_timeout = 10.0;  // seconds an agent may take to answer one Tick
  double stop_grace = 3.0;     // seconds between Stop and SIGKILL
  // Test hook, called on the host's thread: in lockstep before Tick(t) is sent (t >= 1), in
  // realtime once after Start (t = 0). The agents wait while it runs.
  std::function<void(std::uint32_t tick, const RunView& view)> on_tick;
  // Test hook: called once every agent process has been started, before any has booted.
  std::function<void(const RunView& view)> on_spawned;
};

struct AgentOutcome {
  std::string id;
  std::string group;
  std::uint16_t index = 0;
  int pid = -1;
  // Of the last process: "ok" (stopped by Stop, exit 0), "crashed" (ended before Stop, or
  // non-zero exit), "crashed (injected)" (killed by a scheduled crash, not repaired), "killed"
  // (still running after the grace period), "not_started".
  std::string exit = "not_started";
  int exit_code = -1;
  int exit_signal = 0;
  bool connected = false;      // completed the control handshake
  bool booted = false;         // reported TickDone(0)
  std::size_t deliveries = 0;  // accepting visits
  bool stats_received = false;
  std::optional<std::uint64_t> allocations_after_boot;
  std::uint64_t handler_fallbacks = 0;
  std::uint64_t handler_bytes = 0;  // largest async operation state seen
  std::uint64_t steps = 0;
  double step_us_mean = 0.0;
  std::uint64_t step_us_max = 0;
  std::uint64_t connect_failures = 0;
  std::uint64_t core_errors = 0;  // status errors inside the collaboration core (full tables, ...)
  std::map<std::string, std::uint64_t> dropped;  // by reason
  std::map<std::string, std::uint64_t> lost;     // by wire::LossKind name, from its `loss` lines
  std::string log_path;
  std::uint32_t restarts = 0;  // processes started after an injected crash
};

// A scheduled failure as the run executed it; the ticks are unset for what the run did not reach.
struct ExecutedFailure {
  std::string agent;
  scenario::FailureKind kind = scenario::FailureKind::kBreak;
  double at = 0.0;
  std::optional<double> repair_at;
  std::optional<std::uint32_t> tick;
  std::optional<std::uint32_t> repair_tick;
};

struct RunResult {
  bool ok = false;      // every agent booted, ran to the end and stopped cleanly
  bool booted = false;  // every agent booted
  // Something was lost or dropped (a `loss` line, a dropped frame): the trace is not the whole run.
  bool degraded = false;
  std::map<std::string, std::uint64_t> lost;  // all agents, by wire::LossKind name
  std::vector<std::string> errors;            // why not, one line each
  std::string clock;
  std::uint32_t ticks = 0;  // ticks completed (lockstep) or simulated (realtime)
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  double boot_seconds = 0.0;           // wall time until every agent reported TickDone(0)
  double tick_wall_ms_mean = 0.0;      // lockstep: Tick(t) sent → last TickDone(t), mean
  std::vector<AgentOutcome> agents;    // by deployment index
  std::vector<nlohmann::json> events;  // the lines of trace.jsonl, in order (`run` ... `end`)
  std::map<std::string, std::uint64_t> messages;  // peer messages sent, by type, all agents
  std::vector<ExecutedFailure> failures;          // the scenario's schedule, in its order
  std::string trace_path;
  std::string summary_path;
};

// The run's length in ticks for these options (RunOptions::ticks / duration, else 100 ticks).
// Throws UserError for a length that is not positive.
[[nodiscard]] RunSpan run_span(const scenario::Scenario& scenario, const RunOptions& options);

// Runs a deployment. `models` are the groups' ModelData (any order; matched by group name) and
// `agents` the binaries written by deploy. `scenario.failures` is the failure schedule (see
// schedule.h; merge_schedule gives it for the command line). Throws UserError when the inputs do
// not fit together (a scenario agent without a binary, a group without a model, a bad run length,
// rundir or schedule); everything that goes wrong while running ends up in RunResult::errors.
// An injected crash is not an error.
[[nodiscard]] RunResult run_deployment(const scenario::Scenario& scenario,
                                       const std::vector<image::ModelData>& models,
                                       const std::vector<deploy::AgentBinary>& agents,
                                       const RunOptions& options);

[[nodiscard]] nlohmann::json summary_json(const scenario::Scenario& scenario,
                                          const RunResult& result);

}  // namespace couplet::run
