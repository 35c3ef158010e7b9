// The codes a wire::Trace carries in its `value` (and, for a foreign restart, `props`; for a
// fault, `other`) field, one enum per event that gives `value` a meaning. The numbers are on the
// wire and in recorded runs: append only, never renumber. Each to_string gives the spelling
// trace.jsonl uses (docs/trace-format.md); BootKind and Arrival have no JSON string of their own
// (trace.jsonl writes them as the booleans `restart` and `accepting`).
#pragma once

#include <cstdint>

namespace couplet::wire {

// kWaitBegin: why the agent stands still. JSON `wait.reason`.
enum class WaitReason : std::int32_t {
  kReplies = 0,   // a requester before its couple-edge, waiting for Replies
  kLocked = 1,    // an elected helper at the providing region
  kElection = 2,  // a helper that offered to serve from here, waiting for the election
};

// kBoot: how the agent came up. A kRestartForeign boot carries the group index of the workspace
// it stands in as `props`. JSON `boot.restart` is `kind != kFresh`.
enum class BootKind : std::int32_t {
  kFresh = 0,           // first boot of the run
  kRestart = 1,         // repaired after a crash, in its own group's workspace
  kRestartForeign = 2,  // repaired after a crash, standing in group `props`'s workspace
};

// kBreak, kRepair, kWarningSent, kWarningReceived (value) and the Warning message: how an agent
// failed. JSON `kind` of `break`, `repair`, `warning` and the host's `crash`.
enum class FailureKind : std::uint8_t { kBreak = 0, kCrash = 1 };

// kUnlock: why a locked helper let go. JSON `unlock.reason`. kTimeout never travels as a value:
// the wire says it with its own event, kUnlockTimeout.
enum class UnlockReason : std::int32_t {
  kConfirmed = 0,        // the requester's Confirm arrived
  kRequesterFailed = 1,  // the requester failed (Warning); `other` is the requester
  kTimeout = 2,          // JSON only: a lost requester, unlocked after the bound
};

// kReturn: which side of an inheritance the agent was on. JSON `return.role`.
enum class ReturnRole : std::int32_t {
  kRepaired = 0,   // the failed agent, back at work on its own task
  kInheritor = 1,  // the agent that ran the failed agent's task and hands it back
};

// kArrive: whether the arrival state is accepting. JSON `arrive.accepting` (a boolean).
enum class Arrival : std::int32_t { kOrdinary = 0, kAccepting = 1 };

// kMode: the agent's new mode (firmware AgentMode). JSON `mode.mode` and `mode.previous`
// (`previous` may also be the host's "crashed", after a `crash` line). Not Heartbeat's Mode.
enum class AgentMode : std::uint8_t {
  kNormal = 0,
  kRequesting = 1,
  kLocked = 2,
  kBroken = 3,
  kInheriting = 4,
  kCount,  // not a mode: the number of modes
};

// kFault: where an agent core's first error of the run arose. The trace's `other` (its `value` is
// the Status). JSON `fault.site`.
enum class FaultSite : std::uint8_t {
  kNone = 0,     // no fault (never on the wire)
  kOutbox = 1,   // more messages in one step than kMaxOutbox
  kTraces = 2,   // more trace events in one step than kMaxTraces
  kServed = 3,   // more requests served at once than kMaxServed
  kConfirm = 4,  // more helpers in one Confirm than it holds
  kDetour = 5,   // the detour elected on the way back does not fit
  kResume = 6,   // no plan for the own task after a repair or a return
  kReturn = 7,   // no way back from a returned owner's task
  kBridge = 8,   // no plan from a bridge's entry state
  kCount,        // not a site: the number of sites
};

// kForged: which rule an authenticated peer's message broke (docs/failures.md, "Refused
// messages"). The trace's `props`. JSON `forged.reason`.
enum class ForgedReason : std::uint8_t {
  kSender = 0,    // the field naming the sender (bidder, helper, reporter, ...) names another agent
  kCost = 1,      // a Bid or Inherit cost no plan can have (e.g. INT32_MIN)
  kReporter = 2,  // a crash Warning from outside the failed agent's group
  kRole = 3,      // from an agent the protocol never gives that role (a bidder or helper whose
                  // group does not provide the proposition, a Heartbeat from another group)
  kRequest = 4,   // about a request this agent never made, or a Confirm not naming it
  kCount,         // not a reason: the number of reasons
};

[[nodiscard]] constexpr const char* to_string(WaitReason r) {
  switch (r) {
    case WaitReason::kReplies:
      return "replies";
    case WaitReason::kLocked:
      return "locked";
    case WaitReason::kElection:
      return "election";
  }
  return "unknown";
}

// Not a JSON spelling (see BootKind); for messages and the format document.
[[nodiscard]] constexpr const char* to_string(BootKind k) {
  switch (k) {
    case BootKind::kFresh:
      return "fresh";
    case BootKind::kRestart:
      return "restart";
    case BootKind::kRestartForeign:
      return "restart_foreign";
  }
  return "unknown";
}

[[nodiscard]] constexpr const char* to_string(FailureKind k) {
  switch (k) {
    case FailureKind::kBreak:
      return "break";
    case FailureKind::kCrash:
      return "crash";
  }
  return "unknown";
}

[[nodiscard]] constexpr const char* to_string(UnlockReason r) {
  switch (r) {
    case UnlockReason::kConfirmed:
      return "confirmed";
    case UnlockReason::kRequesterFailed:
      return "requester_failed";
    case UnlockReason::kTimeout:
      return "timeout";
  }
  return "unknown";
}

[[nodiscard]] constexpr const char* to_string(ReturnRole r) {
  switch (r) {
    case ReturnRole::kRepaired:
      return "repaired";
    case ReturnRole::kInheritor:
      return "inheritor";
  }
  return "unknown";
}

[[nodiscard]] constexpr const char* to_string(AgentMode m) {
  switch (m) {
    case AgentMode::kNormal:
      return "normal";
    case AgentMode::kRequesting:
      return "requesting";
    case AgentMode::kLocked:
      return "locked";
    case AgentMode::kBroken:
      return "broken";
    case AgentMode::kInheriting:
      return "inheriting";
    case AgentMode::kCount:
      break;
  }
  return "unknown";
}

[[nodiscard]] constexpr const char* to_string(FaultSite site) {
  switch (site) {
    case FaultSite::kNone:
      return "none";
    case FaultSite::kOutbox:
      return "outbox";
    case FaultSite::kTraces:
      return "traces";
    case FaultSite::kServed:
      return "served";
    case FaultSite::kConfirm:
      return "confirm";
    case FaultSite::kDetour:
      return "detour";
    case FaultSite::kResume:
      return "resume";
    case FaultSite::kReturn:
      return "return";
    case FaultSite::kBridge:
      return "bridge";
    case FaultSite::kCount:
      break;
  }
  return "unknown";
}

[[nodiscard]] constexpr const char* to_string(ForgedReason r) {
  switch (r) {
    case ForgedReason::kSender:
      return "sender";
    case ForgedReason::kCost:
      return "cost";
    case ForgedReason::kReporter:
      return "reporter";
    case ForgedReason::kRole:
      return "role";
    case ForgedReason::kRequest:
      return "request";
    case ForgedReason::kCount:
      break;
  }
  return "unknown";
}

}  // namespace couplet::wire
