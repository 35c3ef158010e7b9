// What every role of the agent core shares: the deployment facts (TeamView), the peer messages
// in and out, the agent's mode and counters, and the capacities of one step.
#pragma once

#include <bitset>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <variant>

#include "shared/core/capacity.h"
#include "shared/model/model_store.h"
#include "shared/model/model_view.h"
#include "shared/model/union_model.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

using model::ModelView;

inline constexpr std::size_t kMaxOutbox = 1024;  // messages one tick may send
inline constexpr std::size_t kMaxTraces = 256;   // trace events one tick may record
// `forged` events one tick records at most (the counter counts every refused message): a flood
// of refused messages must not fill the trace buffer, whose overflow stops the agent.
inline constexpr std::size_t kMaxForgedTraces = 8;
// Elections an agent takes part in at once: one per requester and proposition in the worst
// case (a 57-collector depot opens that many for one switch within a tick).
inline constexpr std::size_t kMaxElections = kMaxAgents;
inline constexpr std::size_t kMaxServed = 32;     // requests a locked helper serves at once
inline constexpr std::size_t kMaxFailovers = 16;  // inheritance elections remembered at once

// Liveness (docs/design.md §3.10): every agent sends a Heartbeat to the members of its group once
// per kHeartbeatSeconds; a member silent for kHeartbeatMisses periods has crashed.
inline constexpr double kHeartbeatSeconds = 1.0;
inline constexpr std::uint32_t kHeartbeatMisses = 3;

// A bid that declines (Eq. 1 and the inheritance cost are fixed point; this is the worst).
inline constexpr std::int32_t kDecline = std::numeric_limits<std::int32_t>::max();
inline constexpr std::uint16_t kNoAgent = 0xFFFF;
inline constexpr double kEps = 1e-9;  // slack for comparing seconds

// Seconds as the wire's milliseconds (saturating; 0 for anything not positive).
[[nodiscard]] inline std::uint32_t to_ms(double seconds) {
  if (!(seconds > 0.0)) return 0;
  const double ms = std::round(seconds * 1000.0);
  return ms >= 4.0e9 ? 4000000000u : static_cast<std::uint32_t>(ms);
}

// The model of an inherited task, loaded when the inheritance starts: sized like the union model
// (a task the union model holds fits here).
using InheritedModelStore =
    model::ModelStore<model::kMaxUnionStates, model::kMaxUnionEdges, kMaxRegions>;

// What a group is to the others (deployment record): its rank in the virtual order O, whose tasks
// its agents may inherit, and its model image when this agent carries it.
struct GroupInfo {
  std::int32_t importance = 0;
  std::uint32_t inherits = 0;           // bit g: may take over group g's task
  std::span<const std::uint8_t> image;  // validated image bytes; empty when not carried
};

// Static storage for inheritance (Algorithm 4), owned by the caller.
struct FailoverStorage {
  model::UnionStore<>* union_store = nullptr;
  InheritedModelStore* inherited = nullptr;
};

// Deployment-wide facts every agent knows (from its deployment record).
struct TeamView {
  std::uint16_t self = 0;
  std::uint16_t agent_count = 0;
  std::span<const std::uint8_t> agent_group;      // group of each agent
  std::span<const std::uint64_t> prop_providers;  // per global proposition: bit g = group g
  double tick = 0.5;                              // seconds per tick
  double horizon = 30.0;                          // T_H
  double ultimate_time = 60.0;                    // T_u
  double alpha = 1.0;                             // suffix weight
  double beta = 1.0;                              // help weight
  std::span<const GroupInfo> groups;              // by group index; empty: no inheritance

  // Whether `agent`'s group provides global proposition `prop`.
  [[nodiscard]] bool provides(std::uint16_t agent, std::uint8_t prop) const {
    return prop < prop_providers.size() && ((prop_providers[prop] >> agent_group[agent]) & 1u) != 0;
  }
};

// The peer messages the collaboration logic exchanges.
using PeerMessage = std::variant<wire::Request, wire::Bid, wire::Reply, wire::Confirm,
                                 wire::Heartbeat, wire::Warning, wire::Inherit, wire::Return>;

struct Incoming {
  std::uint16_t sender = 0;
  std::uint32_t tick = 0;  // the tick the sender stamped it with
  PeerMessage message;
};

struct Outgoing {
  std::uint16_t to = 0;
  PeerMessage message;
};

using wire::AgentMode;  // shared/wire/trace_kinds.h: the mode a kMode trace carries

// Counters an agent reports at the end of a run (trace `stats`).
struct AgentStats {
  std::uint32_t sent_request = 0;
  std::uint32_t sent_bid = 0;
  std::uint32_t sent_reply = 0;
  std::uint32_t sent_confirm = 0;
  std::uint32_t resent_request = 0;
  std::uint32_t received = 0;
  std::uint32_t ignored = 0;  // well-formed but not for us / stale
  std::uint32_t forged = 0;   // refused: naming another agent than its sender, or lying (senders.h)
  std::uint32_t accepting_visits = 0;
};

}  // namespace couplet::firmware
