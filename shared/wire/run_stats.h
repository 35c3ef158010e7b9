// How an agent reports its end-of-run counters to the host as kStats trace events
// (docs/protocol.md §6.5): `request_id` holds the StatsKind (absent means kSent), `other`
// the message type (kSent, kReceived) or the DropReason (kDropped), `value` the count. The same
// DropReason codes name the reasons of kFrameDropped events during a run.
#pragma once

#include <cstdint>

namespace couplet::wire {

enum class StatsKind : std::uint32_t {
  kSent = 0,              // peer frames queued, by message type
  kReceived = 1,          // peer frames accepted, by message type
  kDropped = 2,           // refused frames and connections, by DropReason
  kResent = 3,            // Requests re-sent after T_u
  kAllocations = 4,       // heap allocations after boot (the memory budget requires 0)
  kHandlerFallbacks = 5,  // async operations whose handler memory block was busy or too small
  kStepMicros = 6,        // wall time spent in steps, microseconds (saturating)
  kSteps = 7,
  kStepMicrosMax = 8,
  kErrors = 9,            // status errors inside the collaboration core
  kConnectFailures = 10,  // dial attempts that failed (peers not listening yet, ...)
  kLinksLost = 11,
  kHandlerBytes = 12,  // the largest operation the handler memory was asked for, bytes
  kForged = 13,        // peer messages the agent core refused (a `forged` event each)
  kCount
};

enum class DropReason : std::uint8_t {
  kTruncated,
  kOversized,
  kBadMagic,
  kBadVersion,
  kUnauthenticated,
  kUnknownType,
  kCorrupt,
  kReplay,
  kWrongSender,
  kUnexpected,
  kHandshake,       // a failed or timed-out handshake
  kRefused,         // authenticated, but not someone this end accepts (e.g. wrong dial direction)
  kClosedForDrops,  // an open link closed after too many refused frames
  kTxOverflow,      // an outgoing frame did not fit its ring (not sent)
  kNotConnected,    // an outgoing frame for a peer with no open link (not sent)
  kInboxFull,       // an incoming message did not fit the inbox
  kFutureStamp,     // stamped further ahead than an honest peer can be (or no room left for it)
  kCount
};

[[nodiscard]] constexpr const char* to_string(DropReason r) {
  switch (r) {
    case DropReason::kTruncated:
      return "truncated";
    case DropReason::kOversized:
      return "oversized";
    case DropReason::kBadMagic:
      return "bad_magic";
    case DropReason::kBadVersion:
      return "bad_version";
    case DropReason::kUnauthenticated:
      return "unauthenticated";
    case DropReason::kUnknownType:
      return "unknown_type";
    case DropReason::kCorrupt:
      return "corrupt";
    case DropReason::kReplay:
      return "replay";
    case DropReason::kWrongSender:
      return "wrong_sender";
    case DropReason::kUnexpected:
      return "unexpected";
    case DropReason::kHandshake:
      return "handshake";
    case DropReason::kRefused:
      return "refused";
    case DropReason::kClosedForDrops:
      return "closed_for_drops";
    case DropReason::kTxOverflow:
      return "tx_overflow";
    case DropReason::kNotConnected:
      return "not_connected";
    case DropReason::kInboxFull:
      return "inbox_full";
    case DropReason::kFutureStamp:
      return "future_stamp";
    case DropReason::kCount:
      break;
  }
  return "unknown";
}

// What a kLoss trace event (and a trace.jsonl `loss` line) says was lost: `other` holds the
// LossKind, `request_id` how many since the agent's previous kLoss of that kind. Frames refused
// on the wire are kFrameDropped events instead (by DropReason).
enum class LossKind : std::uint8_t {
  kOutbox,       // peer messages the agent core could not queue (its outbox was full)
  kTraces,       // trace events the agent core could not record (its step's traces were full)
  kHostBound,    // trace events the host refused: over its bound per agent and tick
  kHostRefused,  // trace events the host could not record: another agent's, or no event it knows
  kCount
};

[[nodiscard]] constexpr const char* to_string(LossKind k) {
  switch (k) {
    case LossKind::kOutbox:
      return "outbox";
    case LossKind::kTraces:
      return "traces";
    case LossKind::kHostBound:
      return "host_bound";
    case LossKind::kHostRefused:
      return "host_refused";
    case LossKind::kCount:
      break;
  }
  return "unknown";
}

}  // namespace couplet::wire
