// What a run's verification found: its violations, each agent's and each injected failure's
// account, and the progress of every task across whoever ran it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "host/verify/violation.h"

namespace couplet::verify {

struct AgentReport {
  std::string id;
  std::string group;
  std::size_t transitions = 0;
  std::size_t accepting_visits = 0;  // in its own model (e.g. deliveries for the collectors)
  std::size_t inherited_visits = 0;  // accepting visits while running another agent's task
  std::size_t model_switches = 0;    // `model` events (inheritance and return bridges)
  std::size_t restarts = 0;          // boots after a crash
  double waiting_time = 0.0;         // seconds waiting for replies
  double locked_time = 0.0;          // seconds locked as a helper
  std::size_t requests_sent = 0;
  std::size_t requests_resent = 0;
  std::size_t requests_answered = 0;        // requests whose every proposition got a Reply
  std::size_t requests_open = 0;            // still unanswered when the run ended
  std::map<std::string, std::size_t> sent;  // messages by type, from the agent's stats
};

// One agent who ran a failed agent's task: from its `inherit` to its `return`.
struct Inheritance {
  std::string agent;
  std::optional<double> cost;       // its winning bid
  double t = 0.0;                   // `inherit`
  std::optional<double> entered_t;  // its `model` event into the task's model
  std::optional<double> return_t;   // its `return` (role inheritor): starts going back
  std::optional<double> back_t;     // its `model` event back into its own model
  std::size_t visits = 0;           // accepting visits of the task while it held it
};

// An injected failure as executed, with what the team did about it.
struct FailureReport {
  std::string agent;
  std::string kind;  // "break" | "crash"
  double t = 0.0;
  std::optional<long long> id;  // the agents' failure id, once a Warning named it
  std::string cause;            // "crash of c2 at 120 s": what attributed violations say
  std::optional<double> warning_t;
  std::string reporter;  // who broadcast the Warning (the agent itself for a break)
  std::vector<Inheritance> inheritances;
  std::optional<double> repair_t;
  std::optional<double> return_t;  // the repaired agent announced Return
  // Accepting visits of the failed agent's task: before the failure, from it to its repair (or the
  // end), after the repair.
  std::size_t before = 0;
  std::size_t during = 0;
  std::size_t after = 0;
  std::size_t violations = 0;  // attributed to this failure
};

// Progress of one agent's task (by owner id) across every agent that ran it.
struct TaskProgress {
  std::string owner;
  std::string group;
  std::size_t visits = 0;
  std::map<std::string, std::size_t> by;  // runner → accepting visits
};

// Something the trace says was lost: a `loss` line's kind, or "dropped REASON" for `dropped`.
struct LossReport {
  std::string agent;
  std::string what;
  std::uint64_t count = 0;
};

struct Report {
  // verdict "ok": no protocol (or trace) violation (failure-attributed ones are allowed), and the
  // trace is a whole run with something to check.
  bool ok = true;
  // "ok", "violated" (protocol violations), "partial" (the run was killed: the trace has no end
  // line) or "not_verified" (the run ran no tick, or its boot failed).
  std::string verdict = "ok";
  std::string why;                 // for partial and not_verified
  bool degraded = false;           // something was lost or dropped (losses)
  std::vector<LossReport> losses;  // summed by agent and what
  double duration = 0.0;
  double bound = 0.0;
  std::size_t protocol_violations = 0;
  std::size_t failure_violations = 0;
  std::vector<Violation> violations;
  std::vector<AgentReport> agents;
  std::vector<FailureReport> failures;
  std::map<std::string, TaskProgress> tasks;    // by owner id
  std::map<std::string, std::size_t> messages;  // by type, all agents
  std::size_t locked_at_end = 0;                // helpers still locked when the run ended
  std::map<std::string, std::size_t> forged;    // peer messages refused (`forged`), by sender
  std::vector<std::string> notes;
};

}  // namespace couplet::verify
