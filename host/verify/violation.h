// What the verifier finds wrong in a run: one kind per rule it checks, each with one spelling
// (the same in the text report and in verify.json) and one factory that words it.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace couplet::verify {

enum class ViolationKind {
  kGuard,             // a transition's guard failed on the global label during the stay
  kEdge,              // a step along no workspace edge or no automaton transition
  kStart,             // a (re)start at the wrong region or automaton state
  kUnknownState,      // an automaton state the model does not have
  kTrace,             // an event the verifier cannot read
  kBridge,            // a model switch between regions that do not border, or on no transition
  kTeleport,          // a restart away from where the agent last arrived
  kMovedWhileBroken,  // a move between a break and its repair
  kWaitsForever,      // a wait for replies longer than the bound
  kLockedForever,     // a helper locked for a failed requester longer than the bound
  kTaskUnheld,        // a failed agent's task held by nobody longer than the bound
  kFailureMissing,    // a scheduled failure the trace does not show
};

// "guard", "unknown_state", ...: the spelling of verify.json and of the text report.
[[nodiscard]] std::string_view to_string(ViolationKind kind);
// The kind spelt `name`; nullopt for no kind.
[[nodiscard]] std::optional<ViolationKind> violation_kind(std::string_view name);
std::ostream& operator<<(std::ostream& out, ViolationKind kind);

struct Violation {
  double t = 0.0;  // when the transition's guard first failed (or the bad step happened)
  std::string agent;
  ViolationKind kind = ViolationKind::kTrace;
  std::string from;  // region:q
  std::string to;
  std::string required;  // what the transition needed (guard or edge)
  std::string held;      // what actually held
  std::string cause;     // "protocol", "trace", or the failure: "crash of h1 at 120 s"
  // True when `cause` names an injected failure: such a violation does not make the run wrong.
  bool by_failure = false;

  // The factories, one per kind; each sets the cause its kind implies ("protocol" or "trace").
  // States are spelt "region:q" (text.h); `bound` is the bound B in seconds.
  static Violation guard(double t, std::string agent, std::string from, std::string to,
                         std::string needs, std::string held);
  static Violation edge(double t, std::string agent, std::string from, std::string to,
                        std::string needs);
  static Violation start(double t, std::string agent, std::string state, std::string needs);
  static Violation unknown_state(double t, std::string agent, std::string state,
                                 const std::string& group, std::uint32_t q);
  static Violation trace(double t, std::string agent, std::string needs, std::string found);
  static Violation bridge(double t, std::string agent, std::string from, std::string to,
                          std::string needs, std::string found);
  static Violation teleport(double t, std::string agent, const std::string& last,
                            const std::string& region);
  // `what`: "departed" or "arrived at <region>".
  static Violation moved_while_broken(double t, std::string agent, std::string from, std::string to,
                                      std::string what);
  // `open`: still waiting when the run ended.
  static Violation waits_forever(double t, std::string agent, double bound, double waited,
                                 bool open);
  // `requesters`: the failed requesters it was locked for.
  static Violation locked_forever(double t, std::string agent, double bound, double locked,
                                  const std::vector<std::string>& requesters, bool open);
  // `held`: "held by nobody for 30 s", as the report's notes also say it.
  static Violation task_unheld(double t, std::string agent, double bound, std::string held);
  // `failure`: "crash" or "break".
  static Violation failure_missing(double t, std::string agent, const std::string& failure);
};

}  // namespace couplet::verify
