// The collaboration logic of one agent (paper Sec. V, DESIGN.md Semantics 8–9): it follows its
// lasso plan, looks ahead over its receding horizon (Algorithm 2), asks for help before a
// couple-edge, bids for other agents' requests with the balanced cost (Eq. 1), serves as a
// locked helper (Algorithm 3) and confirms. It is a deterministic state machine over ticks:
// messages in, messages and trace events out; the network shell around it (firmware/net) moves
// the bytes. No allocation, no exceptions.
#pragma once

#include <bitset>
#include <cstdint>
#include <span>
#include <variant>

#include "shared/core/fixed_vector.h"
#include "shared/core/status.h"
#include "shared/model/model_view.h"
#include "shared/planner/detour.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

using model::ModelView;

inline constexpr std::size_t kMaxOutbox = 1024;   // messages one tick may send
inline constexpr std::size_t kMaxTraces = 256;    // trace events one tick may record
inline constexpr std::size_t kMaxElections = 32;  // open elections an agent takes part in
inline constexpr std::size_t kMaxServed = 32;     // requests a locked helper serves at once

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
};

// The peer messages the collaboration logic exchanges.
using PeerMessage = std::variant<wire::Request, wire::Bid, wire::Reply, wire::Confirm>;

struct Incoming {
  std::uint16_t sender = 0;
  std::uint32_t tick = 0;  // the tick the sender stamped it with
  PeerMessage message;
};

struct Outgoing {
  std::uint16_t to = 0;
  PeerMessage message;
};

enum class AgentMode : std::uint8_t { kNormal, kRequesting, kLocked, kBroken, kInheriting };

// The value of a kWaitBegin trace: why the agent stands still.
inline constexpr std::int32_t kWaitReplies = 0;   // a requester before its couple-edge
inline constexpr std::int32_t kWaitLocked = 1;    // a helper at the providing region
inline constexpr std::int32_t kWaitElection = 2;  // a helper that offered to serve from here
[[nodiscard]] const char* to_string(AgentMode mode);

// Counters an agent reports at the end of a run (trace `stats`).
struct AgentStats {
  std::uint32_t sent_request = 0;
  std::uint32_t sent_bid = 0;
  std::uint32_t sent_reply = 0;
  std::uint32_t sent_confirm = 0;
  std::uint32_t resent_request = 0;
  std::uint32_t received = 0;
  std::uint32_t ignored = 0;  // well-formed but not for us / stale
  std::uint32_t accepting_visits = 0;
};

class AgentCore {
 public:
  // Plans the initial lasso from `start` and resets every role. The model's spans and the
  // workspace must outlive the core. kNotFound when the task has no lasso from `start`.
  [[nodiscard]] Status boot(const TeamView& team, const ModelView& model, planner::StateId start,
                            const planner::PlannerWorkspace& workspace);

  // One lockstep tick (or one realtime period): handles `inbox` (sorted by sender, then
  // sequence), moves for team.tick seconds, and fills outbox() and traces() anew.
  [[nodiscard]] Status step(std::uint32_t tick, std::span<const Incoming> inbox);

  // The boot event (and the plan) as trace events; call after boot().
  void trace_boot(std::uint32_t tick);

  [[nodiscard]] std::span<const Outgoing> outbox() const { return outbox_.span(); }
  [[nodiscard]] std::span<const wire::Trace> traces() const { return traces_.span(); }
  [[nodiscard]] const AgentStats& stats() const { return stats_; }
  [[nodiscard]] AgentMode mode() const { return mode_; }
  [[nodiscard]] planner::StateId state() const { return current_state(); }
  [[nodiscard]] const planner::Plan& plan() const { return plan_; }
  [[nodiscard]] bool moving() const { return moving_; }
  [[nodiscard]] const planner::Path& detour() const { return detour_; }
  [[nodiscard]] bool on_detour() const { return on_detour_; }
  [[nodiscard]] std::uint32_t position_index() const { return index_; }
  [[nodiscard]] std::uint32_t status_errors() const { return errors_; }

 private:
  struct Election {
    std::uint16_t requester = 0;
    std::uint32_t request_id = 0;
    std::uint8_t prop = 0;
    bool have_request = false;  // a bid may arrive before the request
    bool decided = false;
    bool have_winner = false;
    std::uint16_t winner = 0;
    std::bitset<kMaxAgents> candidates;
    std::bitset<kMaxAgents> bids_from;
    std::int32_t best_cost = 0;
    std::uint16_t best_bidder = 0;
    bool best_serving = false;
    bool any_bid = false;
    bool bid_sent = false;
    bool my_real_bid = false;  // this agent offered a detour (not a decline, not serving)
    bool my_serving = false;   // this agent bid as already serving
    double t_e = 0.0;          // requester's T_e as of now (seconds)
    double decided_at = 0.0;
    double opened_at = 0.0;
  };
  struct Served {
    std::uint16_t requester = 0;
    std::uint32_t request_id = 0;
    std::uint8_t prop = 0;
    bool replied = false;
  };
  struct Outstanding {  // this agent's own request (one at a time)
    bool active = false;
    std::uint32_t id = 0;
    std::uint32_t index = 0;  // plan index c of the state carrying req
    PropSet chi = 0;
    PropSet replied = 0;
    std::uint16_t helper[kMaxPropositions] = {};
    double sent_at = 0.0;
    std::uint8_t resends = 0;
    bool inside = false;  // arrived at c: in the coupled region
  };

  // Where the agent walks: its plan, or a helper's detour R+ back into it.
  [[nodiscard]] planner::StateId current_state() const;
  [[nodiscard]] bool next_position(std::uint32_t& index, planner::StateId& next, float& w) const;
  [[nodiscard]] std::uint32_t region_global(planner::StateId s) const;

  void handle(const Incoming& in);
  void on_request(std::uint16_t sender, std::uint32_t sent_tick, const wire::Request& r);
  void on_bid(const wire::Bid& b);
  void on_reply(const wire::Reply& r);
  void on_confirm(const wire::Confirm& c);
  void decide_elections();
  void win(Election& e);
  void arrive_at_provider();
  void move();
  [[nodiscard]] bool may_depart() const;
  void arrive();
  void look_ahead();
  void send_request(bool resend);

  [[nodiscard]] Election* find_election(std::uint16_t requester, std::uint32_t id, std::uint8_t p);
  [[nodiscard]] std::int32_t my_bid(Election& e, bool& serving);
  // Prices R+ into candidate_.
  [[nodiscard]] Status compute_detour(std::uint8_t prop, planner::Detour& out, double& cost_minus,
                                      std::uint32_t& target_index, double& offset);
  [[nodiscard]] bool provides(std::uint8_t prop) const;
  [[nodiscard]] bool is_candidate(std::uint16_t agent, std::uint8_t prop) const;

  void send(std::uint16_t to, const PeerMessage& m);
  void trace(wire::TraceEvent ev, std::uint16_t other = 0, bool has_other = false,
             std::uint32_t request = 0, bool has_request = false, PropSet props = 0,
             std::int32_t value = 0);
  void set_mode(AgentMode m);
  void fail(Status s) { errors_ += s == Status::kOk ? 0 : 1; }

  TeamView team_{};
  ModelView model_{};
  planner::PlannerWorkspace ws_{};
  planner::PlanBuffer<> plan_;
  planner::PathBuffer<> detour_;     // the detour being walked
  planner::PathBuffer<> candidate_;  // detours priced for bids (never the one being walked)
  bool on_detour_ = false;
  bool detour_pending_ = false;      // elected while moving: join the detour on arrival
  std::uint32_t detour_via_ = 0;     // index of v in detour_
  std::uint32_t detour_resume_ = 0;  // plan index the detour leads back to
  std::uint32_t index_ = 0;          // index in plan_ (or detour_ when on_detour_)
  bool moving_ = false;
  double travelled_ = 0.0;  // seconds along the current edge
  double edge_time_ = 0.0;
  std::uint32_t tick_ = 0;
  double now_ = 0.0;
  AgentMode mode_ = AgentMode::kNormal;
  bool waiting_traced_ = false;

  Outstanding outstanding_{};
  double te_ = 0.0;  // T_e of the outstanding request when it was first sent
  double first_sent_at_ = 0.0;
  std::uint32_t next_request_id_ = 1;
  FixedVector<Election, kMaxElections> elections_;
  FixedVector<Served, kMaxServed> served_;
  std::uint8_t serving_prop_ = 0;
  bool at_provider_ = false;

  FixedVector<Outgoing, kMaxOutbox> outbox_;
  FixedVector<wire::Trace, kMaxTraces> traces_;
  AgentStats stats_{};
  std::uint32_t errors_ = 0;
};

}  // namespace couplet::firmware
