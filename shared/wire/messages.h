// The payloads of the wire protocol: one struct per message type with fixed-size fields and
// bounded lists, an encoder into caller buffers and a total decoder (every byte string gives a
// message or a typed error). Integers are little-endian; sizes below are payload bytes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <variant>

#include "shared/core/capacity.h"
#include "shared/core/fixed_vector.h"
#include "shared/core/region_id.h"
#include "shared/core/status.h"
#include "shared/logic/guard.h"
#include "shared/wire/trace_kinds.h"

namespace couplet::wire {

enum class MessageType : std::uint8_t {
  // Handshake (handshake.h), tagged with the public handshake frame key.
  kHello = 1,
  kHelloAck = 2,
  kHelloProof = 3,
  // Between agents (docs/design.md §3.9–3.10), tagged with the session key.
  kHeartbeat = 4,
  kRequest = 5,
  kBid = 6,
  kReply = 7,
  kConfirm = 8,
  kWarning = 9,
  kInherit = 10,
  kReturn = 11,
  // Host control and observation.
  kStart = 32,
  kTick = 33,
  kTickDone = 34,
  kBreak = 35,
  kRepair = 36,
  kStop = 37,
  kTrace = 38,
};

[[nodiscard]] bool is_known_type(std::uint8_t type);
[[nodiscard]] const char* to_string(MessageType type);

inline constexpr std::size_t kEphemeralSize = 32;  // an X25519 public key
inline constexpr std::size_t kProofSize = 16;
using Ephemeral = std::array<std::uint8_t, kEphemeralSize>;
using Proof = std::array<std::uint8_t, kProofSize>;

// Every agent field holds an agent index < kMaxAgents; Hello/HelloAck/HelloProof may also name
// the host (kHostSender). Propositions are bit indices of the global PropSet (< 64).
inline constexpr std::size_t kMaxConfirmHelpers = kMaxPropositions;  // one helper per proposition
inline constexpr std::size_t kMaxTickDonePeers = kMaxAgents;

// Costs (Eq. 1 and the inheritance cost) travel as fixed point, kCostScale units per cost unit,
// so every agent compares exactly the same numbers and the election is deterministic.
inline constexpr std::int32_t kCostScale = 1000;
// Rounds to the nearest fixed-point value, saturating; NaN maps to the largest (worst) cost.
[[nodiscard]] std::int32_t to_fixed_cost(double cost);

enum class Role : std::uint8_t { kAgent = 0, kHost = 1 };
enum class Mode : std::uint8_t {
  kNormal = 0,
  kLocked = 1,
  kWaiting = 2,
  kBroken = 3,
  kInheriting = 4
};
// FailureKind: shared/wire/trace_kinds.h.
enum class ClockMode : std::uint8_t { kLockstep = 0, kRealtime = 1 };

inline constexpr std::uint8_t kHelloRestarted = 0x01;  // sender rebooted (repair, Sec. VI)
inline constexpr std::uint8_t kBidAlreadyServing =
    0x01;  // locked helper reuses its lock (Sec. V-B)

// 36 bytes. Opens a connection: the initiator's claimed index and its fresh ephemeral key.
struct Hello {
  static constexpr MessageType kType = MessageType::kHello;
  std::uint16_t agent = 0;  // must equal the frame's sender
  Ephemeral ephemeral{};
  Role role = Role::kAgent;  // kHost exactly when agent == kHostSender
  std::uint8_t flags = 0;    // kHelloRestarted
  bool operator==(const Hello&) const = default;
};

// 50 bytes. The responder's ephemeral key and its key-confirmation tag (proves its static key).
struct HelloAck {
  static constexpr MessageType kType = MessageType::kHelloAck;
  std::uint16_t agent = 0;  // the responder; must equal the frame's sender
  Ephemeral ephemeral{};
  Proof proof{};
  bool operator==(const HelloAck&) const = default;
};

// 18 bytes. The initiator's key-confirmation tag (proves its static key); completes the handshake.
struct HelloProof {
  static constexpr MessageType kType = MessageType::kHelloProof;
  std::uint16_t agent = 0;
  Proof proof{};
  bool operator==(const HelloProof&) const = default;
};

// 12 bytes. Liveness and the last known state, which a crash Warning repeats (docs/design.md
// §3.10).
struct Heartbeat {
  static constexpr MessageType kType = MessageType::kHeartbeat;
  std::uint32_t product_state = 0;  // < kMaxProductStates, in the model of `group`
  RegionId region = 0;              // global region id, < kMaxWorkspaceRegions
  Mode mode = Mode::kNormal;
  std::uint8_t group = 0;  // < kMaxGroups: whose model the sender executes (own or inherited)
  std::uint16_t task = 0;  // the agent whose task that is (the sender itself unless inheriting)
  bool operator==(const Heartbeat&) const = default;
};

// 28 bytes. Algorithm 2: the first state with req != {} in the horizon.
struct Request {
  static constexpr MessageType kType = MessageType::kRequest;
  std::uint32_t request_id = 0;  // per requester; a re-send keeps the id
  std::uint16_t requester = 0;
  PropSet chi = 0;                  // propositions asked for, non-empty
  RegionId region = 0;              // pi_c, global region id, < kMaxWorkspaceRegions
  std::uint8_t buchi_state = 0;     // q_c, < kMaxBuchiStates
  std::uint32_t product_state = 0;  // < kMaxProductStates
  std::uint32_t t_e_ms = 0;         // T_e: estimated time until the requester waits, ms
  std::uint8_t resend_count = 0;    // 0 for the first send
  bool operator==(const Request&) const = default;
};

// 14 bytes. Eq. 1 for one proposition of a request, sent to the other candidates of the group.
struct Bid {
  static constexpr MessageType kType = MessageType::kBid;
  std::uint32_t request_id = 0;
  std::uint16_t requester = 0;
  std::uint8_t proposition = 0;  // < 64
  std::int32_t cost = 0;         // fixed point, kCostScale per unit; lower wins, ties by bidder
  std::uint16_t bidder = 0;
  std::uint8_t flags = 0;  // kBidAlreadyServing
  bool operator==(const Bid&) const = default;
};

// 9 bytes. The locked helper has arrived at a region providing `proposition`.
struct Reply {
  static constexpr MessageType kType = MessageType::kReply;
  std::uint16_t helper = 0;
  std::uint16_t requester = 0;
  std::uint32_t request_id = 0;
  std::uint8_t proposition = 0;  // < 64
  bool operator==(const Reply&) const = default;
};

// 15 + 2 * helpers bytes (at most 143). The requester has left the coupled region.
struct Confirm {
  static constexpr MessageType kType = MessageType::kConfirm;
  std::uint16_t requester = 0;
  std::uint32_t request_id = 0;
  PropSet propositions = 0;  // chi that was served, non-empty
  FixedVector<std::uint16_t, kMaxConfirmHelpers> helpers;
  bool operator==(const Confirm& o) const;
};

// 24 bytes. Sec. VI: a break is reported by the agent itself, a crash by another agent.
struct Warning {
  static constexpr MessageType kType = MessageType::kWarning;
  std::uint32_t failure_id = 0;
  std::uint16_t failed_agent = 0;
  std::uint16_t reporter = 0;  // == failed_agent exactly when kind is kBreak
  FailureKind kind = FailureKind::kBreak;
  std::uint8_t group = 0;           // the failed agent's group (its model), < kMaxGroups
  std::uint32_t product_state = 0;  // last known, < kMaxProductStates
  RegionId region = 0;              // global region id, < kMaxWorkspaceRegions
  std::uint32_t capacity_mask = 0;  // groups allowed to inherit (bit per group, < kMaxGroups)
  std::uint16_t task = 0;  // the agent whose task the failed agent ran (itself unless inheriting)
  bool operator==(const Warning&) const = default;
};

// 10 bytes. A candidate's bid to inherit the failed agent's task (Algorithm 4's plan cost).
struct Inherit {
  static constexpr MessageType kType = MessageType::kInherit;
  std::uint32_t failure_id = 0;
  std::uint16_t inheritor = 0;
  std::int32_t cost = 0;  // fixed point, kCostScale per unit
  bool operator==(const Inherit&) const = default;
};

// 10 bytes. The repaired agent is back; its inheritor returns to its own task.
struct Return {
  static constexpr MessageType kType = MessageType::kReturn;
  std::uint32_t failure_id = 0;
  std::uint16_t agent = 0;
  std::uint32_t product_state = 0;  // < kMaxProductStates
  bool operator==(const Return&) const = default;
};

// 25 bytes. Host to agent, once, after the handshake.
struct Start {
  static constexpr MessageType kType = MessageType::kStart;
  std::uint64_t start_time_ms = 0;  // realtime: Unix time (ms) at which clocks read 0; lockstep: 0
  ClockMode clock = ClockMode::kLockstep;
  std::uint64_t seed = 0;
  std::uint32_t scale_milli = 1000;  // realtime speed factor x1000 (2000: twice as fast), > 0
  std::uint32_t tick_ms = 100;       // simulated ms per lockstep tick, > 0
  bool operator==(const Start&) const = default;
};

// 6 bytes. Lockstep: act for tick t once `expected` peer messages stamped t-1 have arrived.
struct Tick {
  static constexpr MessageType kType = MessageType::kTick;
  std::uint32_t t = 0;
  std::uint16_t expected = 0;
  bool operator==(const Tick&) const = default;
};

struct PeerCount {
  std::uint16_t peer = 0;
  std::uint16_t count = 0;
  bool operator==(const PeerCount&) const = default;
};

// 6 + 4 * peers bytes (at most 1030). Messages stamped t this agent sent, per peer, in strictly
// increasing peer order (one entry per peer, so the encoding is unique).
struct TickDone {
  static constexpr MessageType kType = MessageType::kTickDone;
  std::uint32_t t = 0;
  FixedVector<PeerCount, kMaxTickDonePeers> sent;
  bool operator==(const TickDone& o) const;
};

// 2 bytes each. Failure injection by the host.
struct Break {
  static constexpr MessageType kType = MessageType::kBreak;
  std::uint16_t agent = 0;
  bool operator==(const Break&) const = default;
};
struct Repair {
  static constexpr MessageType kType = MessageType::kRepair;
  std::uint16_t agent = 0;
  bool operator==(const Repair&) const = default;
};

// 0 bytes. Host to agent: finish cleanly.
struct Stop {
  static constexpr MessageType kType = MessageType::kStop;
  bool operator==(const Stop&) const = default;
};

// Trace event kinds, append only (the number is on the wire and in recorded runs).
enum class TraceEvent : std::uint8_t {
  kBoot,
  kPlan,
  kArrive,  // at `region` in `product_state`
  kDepart,
  kAccept,  // an accepting product state was visited (e.g. a delivery)
  kRequestSent,
  kRequestResent,
  kRequestReceived,
  kBidSent,
  kElected,  // won the election for `props` of request (other, request_id); now locked
  kReplySent,
  kReplyReceived,
  kWaitBegin,
  kWaitEnd,
  kCross,
  kConfirmSent,
  kConfirmReceived,
  kUnlock,
  kUnlockTimeout,  // a requester was lost; the helper unlocked after its bound
  kWarningSent,
  kWarningReceived,
  kInherit,
  kReturn,
  kBreak,
  kRepair,
  kPeerUp,
  kPeerLost,
  kFrameDropped,
  kStop,
  kMode,        // the agent's mode changed; value = new mode (AgentMode, trace_kinds.h)
  kStats,       // end-of-run counter: other = counter id, value = count
  kInheritBid,  // sent an Inherit bid: other = failed agent, request_id = failure, value = cost
  kModel,       // now executes group `props`'s model as the task of `other` (before the kArrive)
  kFault,       // the agent's first error: other = site (wire::FaultSite), value = Status
  kForged,      // a peer message refused: other = the agent it names, request_id = its sender,
                // value = its MessageType, props = why (wire::ForgedReason)
  kLoss,        // what was lost since the last kLoss: other = wire::LossKind, request_id = how many
  kCount,       // not an event: the number of kinds
};
// The wire kind's own name (one per enumerator, e.g. "request_sent"). trace.jsonl names its
// events differently and folds some kinds together (kRequestSent and kRequestResent are both
// `request`): those names are host/trace's, listed in docs/trace-format.md.
[[nodiscard]] const char* to_string(TraceEvent event);

// 34 bytes. Agent to host: one event of the run, recorded in trace.jsonl. A presence byte on the
// wire says which optional fields are set; absent ones are encoded as zero.
struct Trace {
  static constexpr MessageType kType = MessageType::kTrace;
  std::uint32_t time_ms = 0;
  std::uint16_t agent = 0;
  TraceEvent event = TraceEvent::kBoot;
  RegionId region = 0;                      // global region id, < kMaxWorkspaceRegions
  std::uint32_t product_state = 0;          // < kMaxProductStates
  std::optional<std::uint16_t> other;       // the peer involved (requester, helper, failed agent)
  std::optional<std::uint32_t> request_id;  // the request or failure id involved
  PropSet props = 0;
  std::int32_t value = 0;  // event-specific (cost in fixed point, wait in ms, drop reason, ...)
  bool operator==(const Trace&) const = default;
};

using Message =
    std::variant<Hello, HelloAck, HelloProof, Heartbeat, Request, Bid, Reply, Confirm, Warning,
                 Inherit, Return, Start, Tick, TickDone, Break, Repair, Stop, Trace>;

[[nodiscard]] MessageType type_of(const Message& message);

// Checks the fields against their domains: kOk, kCorrupt (a field outside its domain, e.g. an
// agent index >= kMaxAgents, a group >= kMaxGroups, a region >= kMaxWorkspaceRegions, an empty
// chi, unsorted TickDone peers).
[[nodiscard]] Status validate(const Message& message);

// Encodes the payload into `out`; returns its size. kInvalidArgument (validate fails: nothing is
// sent that a peer would refuse), kCapacityExceeded (out too small).
[[nodiscard]] Result<std::size_t> encode(const Message& message, std::span<std::uint8_t> out);

// Decodes a payload of the given type. Total: kUnknownType, kTruncated (payload ends early),
// kCorrupt (trailing bytes or a field outside its domain), kOversized (a list count above its
// capacity). Never reads outside `payload`.
[[nodiscard]] Result<Message> decode(std::uint8_t type, std::span<const std::uint8_t> payload);

}  // namespace couplet::wire
