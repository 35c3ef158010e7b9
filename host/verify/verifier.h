// Run verification (DESIGN.md Semantics 11): replays a run's trace against the scenario and checks
// that every agent's executed sequence of product states is a run of its *true* product (no
// couple-edges) on the actual global labels, independent of what the agents claim.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"

namespace couplet::verify {

struct Violation {
  double t = 0.0;  // when the transition's guard first failed (or the bad step happened)
  std::string agent;
  std::string kind;  // "guard", "edge", "start", "unknown_state", "trace"
  std::string from;  // region:q
  std::string to;
  std::string required;  // what the transition needed (guard or edge)
  std::string held;      // what actually held
  std::string cause;     // "protocol" or the injected failure it is attributed to
};

struct AgentReport {
  std::string id;
  std::string group;
  std::size_t transitions = 0;
  std::size_t accepting_visits = 0;  // e.g. deliveries for the collectors
  double waiting_time = 0.0;         // seconds waiting for replies
  double locked_time = 0.0;          // seconds locked as a helper
  std::size_t requests_sent = 0;
  std::size_t requests_resent = 0;
  std::size_t requests_answered = 0;        // requests whose every proposition got a Reply
  std::size_t requests_open = 0;            // still unanswered when the run ended
  std::map<std::string, std::size_t> sent;  // messages by type, from the agent's stats
};

struct Report {
  bool ok = true;
  double duration = 0.0;
  std::vector<Violation> violations;
  std::vector<AgentReport> agents;
  std::map<std::string, std::size_t> messages;  // by type, all agents
  std::size_t locked_at_end = 0;                // helpers still locked when the run ended
  std::vector<std::string> notes;
};

// `automata[g]` is the NBA of group g's task (the same translation the agents' images hold).
[[nodiscard]] Report verify_trace(const scenario::Scenario& scenario,
                                  const std::vector<automata::Buchi>& automata,
                                  const std::vector<nlohmann::json>& events);

[[nodiscard]] nlohmann::json to_json(const Report& report);
[[nodiscard]] std::string to_text(const Report& report);

}  // namespace couplet::verify
