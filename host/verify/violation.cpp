#include "host/verify/violation.h"

#include <array>
#include <utility>

#include "host/util/text.h"
#include "host/verify/text.h"

namespace couplet::verify {
namespace {

constexpr std::array<std::pair<ViolationKind, std::string_view>, 12> kNames = {{
    {ViolationKind::kGuard, "guard"},
    {ViolationKind::kEdge, "edge"},
    {ViolationKind::kStart, "start"},
    {ViolationKind::kUnknownState, "unknown_state"},
    {ViolationKind::kTrace, "trace"},
    {ViolationKind::kBridge, "bridge"},
    {ViolationKind::kTeleport, "teleport"},
    {ViolationKind::kMovedWhileBroken, "moved_while_broken"},
    {ViolationKind::kWaitsForever, "waits_forever"},
    {ViolationKind::kLockedForever, "locked_forever"},
    {ViolationKind::kTaskUnheld, "task_unheld"},
    {ViolationKind::kFailureMissing, "failure_missing"},
}};

constexpr const char* kProtocol = "protocol";
constexpr const char* kTrace = "trace";

Violation make(double t, std::string agent, ViolationKind kind, std::string from, std::string to,
               std::string required, std::string held, const char* cause) {
  return {t,
          std::move(agent),
          kind,
          std::move(from),
          std::move(to),
          std::move(required),
          std::move(held),
          cause,
          false};
}

}  // namespace

std::string_view to_string(ViolationKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "?";
}

std::optional<ViolationKind> violation_kind(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

std::ostream& operator<<(std::ostream& out, ViolationKind kind) {
  return out << to_string(kind);
}

Violation Violation::guard(double t, std::string agent, std::string from, std::string to,
                           std::string needs, std::string held) {
  return make(t, std::move(agent), ViolationKind::kGuard, std::move(from), std::move(to),
              std::move(needs), std::move(held), kProtocol);
}

Violation Violation::edge(double t, std::string agent, std::string from, std::string to,
                          std::string needs) {
  return make(t, std::move(agent), ViolationKind::kEdge, std::move(from), std::move(to),
              std::move(needs), "none", kProtocol);
}

Violation Violation::start(double t, std::string agent, std::string state, std::string needs) {
  return make(t, std::move(agent), ViolationKind::kStart, std::move(state), "", std::move(needs),
              "", kProtocol);
}

Violation Violation::unknown_state(double t, std::string agent, std::string state,
                                   const std::string& group, std::uint32_t q) {
  return make(t, std::move(agent), ViolationKind::kUnknownState, "", std::move(state),
              "a state of " + group + "'s automaton", numbered("q", q), kTrace);
}

Violation Violation::trace(double t, std::string agent, std::string needs, std::string found) {
  return make(t, std::move(agent), ViolationKind::kTrace, "", "", std::move(needs),
              std::move(found), kTrace);
}

Violation Violation::bridge(double t, std::string agent, std::string from, std::string to,
                            std::string needs, std::string found) {
  return make(t, std::move(agent), ViolationKind::kBridge, std::move(from), std::move(to),
              std::move(needs), std::move(found), kProtocol);
}

Violation Violation::teleport(double t, std::string agent, const std::string& last,
                              const std::string& region) {
  return make(t, std::move(agent), ViolationKind::kTeleport, last, region,
              "a restart at the region it last arrived at (" + last + ")", region, kProtocol);
}

Violation Violation::moved_while_broken(double t, std::string agent, std::string from,
                                        std::string to, std::string what) {
  return make(t, std::move(agent), ViolationKind::kMovedWhileBroken, std::move(from), std::move(to),
              "no move between break and repair", std::move(what), kProtocol);
}

Violation Violation::waits_forever(double t, std::string agent, double bound, double waited,
                                   bool open) {
  return make(t, std::move(agent), ViolationKind::kWaitsForever, "", "",
              "replies within " + format_seconds(bound),
              "waited " + format_seconds(waited) + (open ? " (still waiting at the end)" : ""),
              kProtocol);
}

Violation Violation::locked_forever(double t, std::string agent, double bound, double locked,
                                    const std::vector<std::string>& requesters, bool open) {
  return make(t, std::move(agent), ViolationKind::kLockedForever, "", "",
              "unlock within " + format_seconds(bound) + " of its requester's failure",
              "locked " + format_seconds(locked) + " for " + join(requesters, ", ") + " (down)" +
                  (open ? ", still locked at the end" : ""),
              kProtocol);
}

Violation Violation::task_unheld(double t, std::string agent, double bound, std::string held) {
  return make(t, std::move(agent), ViolationKind::kTaskUnheld, "", "",
              "an inheritor or a repair within " + format_seconds(bound), std::move(held),
              kProtocol);
}

Violation Violation::failure_missing(double t, std::string agent, const std::string& failure) {
  return make(t, std::move(agent), ViolationKind::kFailureMissing, "", "",
              "a " + failure + " event near t=" + format_seconds(t), "none in the trace", kTrace);
}

}  // namespace couplet::verify
