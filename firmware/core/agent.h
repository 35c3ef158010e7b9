// The collaboration logic of one agent (paper Sec. V, docs/design.md §3.8–3.9): it follows its
// lasso plan, looks ahead over its receding horizon (Algorithm 2), asks for help before a
// couple-edge, bids for other agents' requests with the balanced cost (Eq. 1), serves as a
// locked helper (Algorithm 3) and confirms. It is a deterministic state machine over ticks:
// messages in, messages and trace events out; the network shell around it (firmware/net) moves
// the bytes. No allocation, no exceptions.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <limits>
#include <span>
#include <variant>

#include "shared/core/fixed_vector.h"
#include "shared/core/status.h"
#include "shared/model/model_store.h"
#include "shared/model/model_view.h"
#include "shared/model/union_model.h"
#include "shared/planner/detour.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

using model::ModelView;

inline constexpr std::size_t kMaxOutbox = 1024;  // messages one tick may send
inline constexpr std::size_t kMaxTraces = 256;   // trace events one tick may record
// Elections an agent takes part in at once: one per requester and proposition in the worst
// case (a 57-collector depot opens that many for one switch within a tick).
inline constexpr std::size_t kMaxElections = kMaxAgents;
inline constexpr std::size_t kMaxServed = 32;     // requests a locked helper serves at once
inline constexpr std::size_t kMaxFailovers = 16;  // inheritance elections remembered at once
inline constexpr std::size_t kMaxGroups = 16;     // groups of one deployment

// Liveness (Semantics 10): every agent sends a Heartbeat to the members of its group once per
// kHeartbeatSeconds; a member silent for kHeartbeatMisses periods has crashed.
inline constexpr double kHeartbeatSeconds = 1.0;
inline constexpr std::uint32_t kHeartbeatMisses = 3;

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
};

// How a restarted agent comes back (couplet-agent --restart --at R --dead LIST).
struct RestartInfo {
  std::uint16_t region = 0;      // global region index where the robot stands
  std::bitset<kMaxAgents> down;  // agents known to be down at the restart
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
                            const planner::PlannerWorkspace& workspace,
                            const FailoverStorage& failover = {});
  // Boot after a crash (Sec. VI, repair by restart): the robot stands at restart.region; the
  // agent plans its own task afresh from there (or walks back into its own workspace through the
  // union model when that region is another group's), and announces Return at its first step.
  // kNotFound when no carried model holds the region or no plan leads on from it.
  [[nodiscard]] Status boot_restart(const TeamView& team, const ModelView& model,
                                    const RestartInfo& restart,
                                    const planner::PlannerWorkspace& workspace,
                                    const FailoverStorage& failover);

  // Host control (applied at the next step): Break stops the agent where it is and makes it
  // warn the team; Repair resumes its own task from there.
  void request_break() { break_requested_ = true; }
  void request_repair() { repair_requested_ = true; }
  // Realtime: the network shell lost the link to `peer` (a crash is then declared at the next
  // step instead of after the heartbeat bound).
  void peer_link_lost(std::uint16_t peer);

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
  [[nodiscard]] bool serves(std::uint16_t requester) const {
    for (const Served& x : served_)
      if (x.requester == requester) return true;
    return false;
  }
  [[nodiscard]] std::size_t served_count() const { return served_.size(); }
  [[nodiscard]] std::uint16_t task() const { return task_; }  // whose task it runs
  [[nodiscard]] std::uint8_t model_group() const { return model_.group; }
  [[nodiscard]] const ModelView& model() const { return model_; }
  [[nodiscard]] bool broken() const { return broken_; }
  [[nodiscard]] bool knows_failed(std::uint16_t agent) const {
    return agent < kMaxAgents && peers_[agent].failed;
  }
  // Who this agent believes runs `owner`'s task (kNoAgent when nobody live does).
  [[nodiscard]] std::uint16_t runner_of(std::uint16_t owner) const;
  static constexpr std::uint16_t kNoAgent = 0xFFFF;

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
    std::uint8_t resends = 0;       // saturates: a re-send never reads as a first send
    bool inside = false;            // arrived at c: in the coupled region
    std::bitset<kMaxAgents> extra;  // helpers that arrived late, while inside: confirmed too
  };

  struct PeerInfo {  // what this agent knows of every agent (itself included)
    bool failed = false;
    bool crashed = false;  // failed by a crash (a broken agent still listens)
    std::uint32_t failure_id = 0;
    std::uint16_t task = 0;        // whose task it runs
    std::uint32_t last_heard = 0;  // tick of its last message
    std::uint32_t last_state = 0;  // from its last Heartbeat
    std::uint16_t last_region = 0;
    std::uint8_t last_group = 0;
    bool heard = false;
  };
  struct Failover {  // one inheritance election (Sec. VI)
    std::uint32_t failure_id = 0;
    std::uint16_t failed = 0;
    std::uint16_t task = 0;  // owner of the orphaned task
    std::uint8_t group = 0;  // the task's group
    std::bitset<kMaxAgents> candidates;
    std::bitset<kMaxAgents> bids_from;
    std::array<std::int32_t, kMaxAgents> costs{};
    std::int32_t best_cost = 0;
    std::uint16_t best = 0;
    bool any_bid = false;
    bool decided = false;
    bool closed = false;  // the owner returned, or another failure took over
    double opened_at = 0.0;
    double decided_at = 0.0;
  };
  enum class Transfer : std::uint8_t { kNone, kInherit, kReturn };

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

  [[nodiscard]] bool evict_decided_election();
  [[nodiscard]] Election* find_election(std::uint16_t requester, std::uint32_t id, std::uint8_t p);
  [[nodiscard]] std::int32_t my_bid(Election& e, bool& serving);
  // Prices R+ into candidate_.
  [[nodiscard]] Status compute_detour(std::uint8_t prop, planner::Detour& out, double& cost_minus,
                                      std::uint32_t& target_index, double& offset);
  [[nodiscard]] bool provides(std::uint8_t prop) const;
  [[nodiscard]] bool is_candidate(std::uint16_t agent, std::uint8_t prop) const;

  // Failures and inheritance (failover.cpp).
  void on_heartbeat(std::uint16_t sender, std::uint32_t sent_tick, const wire::Heartbeat& h);
  void on_warning(const wire::Warning& w);
  void on_inherit(const wire::Inherit& b);
  void on_return(const wire::Return& r);
  void apply_control();
  void check_liveness();
  void send_heartbeats();
  void open_failover(std::uint32_t failure_id, std::uint16_t failed, std::uint16_t task);
  void bid_failover(Failover& f);
  void decide_failovers();
  void start_pending();
  [[nodiscard]] Status start_inheritance(const Failover& f);
  [[nodiscard]] Status start_return();
  // `leaving`: the owner of the task it stops running (traced as an inheritor's return, the
  // point from which its Büchi state is free), or kNoAgent.
  [[nodiscard]] Status resume_own_task(std::uint16_t leaving = kNoAgent, std::uint32_t failure = 0);
  [[nodiscard]] Status replan_here();
  // Union model of the own task and group g's; plans into union_plan_ from the own (inherit) or
  // the inherited (return) state `local`.
  [[nodiscard]] Result<model::UnionPlan> plan_union(std::uint8_t g, bool inherit,
                                                    planner::StateId local);
  // The union plan's walk up to its bridge as a plan of the current model (γ = the bridge's
  // source, a zero-cost wait there), and the bridge.
  [[nodiscard]] Status install_transfer(const model::UnionModel& u, const model::UnionPlan& p,
                                        bool inherit, std::uint8_t target_group,
                                        std::uint16_t target_task);
  void cross_bridge_arrived();
  [[nodiscard]] std::int32_t failover_bid(const Failover& f);
  [[nodiscard]] bool live_own(std::uint16_t agent) const;
  [[nodiscard]] bool free_for_failover() const;
  [[nodiscard]] AgentMode base_mode() const;
  void broadcast(const PeerMessage& m);
  [[nodiscard]] std::uint8_t group_of(std::uint16_t agent) const {
    return team_.agent_group[agent];
  }

  void send_bid(Election& e);
  void warn(std::uint16_t failed, wire::FailureKind kind, std::uint32_t failure_id,
            std::uint16_t task, std::uint32_t state, std::uint16_t region);
  // A bid that declines (Eq. 1 and the inheritance cost are fixed point; this is the worst).
  static constexpr std::int32_t kDecline = std::numeric_limits<std::int32_t>::max();
  static constexpr double kEps = 1e-9;

  void send(std::uint16_t to, const PeerMessage& m);
  void trace(wire::TraceEvent ev, std::uint16_t other = 0, bool has_other = false,
             std::uint32_t request = 0, bool has_request = false, PropSet props = 0,
             std::int32_t value = 0);
  void set_mode(AgentMode m);
  void trace_plan();
  void trace_arrival();
  [[nodiscard]] Status stand_at(planner::StateId s);
  void fail(Status s) { errors_ += s == Status::kOk ? 0 : 1; }

  TeamView team_{};
  ModelView model_{};      // the model being executed (own, or an inherited task's)
  ModelView own_model_{};  // this agent's own task
  FailoverStorage failover_{};
  double speed_ = 1.0;      // the robot's own speed (m/s), whatever task it runs
  std::uint16_t task_ = 0;  // whose task this agent runs

  std::array<PeerInfo, kMaxAgents> peers_{};
  FixedVector<Failover, kMaxFailovers> failovers_;
  planner::PlanBuffer<> union_plan_;
  bool broken_ = false;
  bool break_requested_ = false;
  bool repair_requested_ = false;
  bool announce_restart_ = false;
  bool restarted_ = false;
  std::uint32_t my_failure_id_ = 0;
  std::uint32_t last_heartbeat_tick_ = 0;
  bool heartbeat_sent_ = false;
  std::uint32_t heartbeat_period_ = 1;  // ticks
  bool inherit_pending_ = false;        // won an election; starts once free and standing
  std::uint32_t pending_failure_ = 0;
  bool return_pending_ = false;            // the owner of the held task is back
  bool replan_pending_ = false;            // repaired mid-edge: replan on arrival
  std::uint16_t resume_leaving_ = 0xFFFF;  // resume_own_task's arguments for that replan
  std::uint32_t resume_failure_ = 0;
  Transfer transfer_ = Transfer::kNone;  // walking to a bridge
  bool bridging_ = false;                // on the bridge edge
  planner::StateId bridge_to_ = 0;       // target state, in the target model
  float bridge_weight_ = 0.0f;
  std::uint8_t bridge_group_ = 0;
  std::uint16_t bridge_task_ = 0;
  std::uint16_t bridge_region_ = 0;  // global region of the target
  planner::PlannerWorkspace ws_{};
  planner::PlanBuffer<> plan_;
  planner::PathBuffer<> detour_;          // the detour being walked
  planner::PathBuffer<> candidate_;       // detours priced for bids (never the one being walked)
  planner::PathBuffer<> pending_detour_;  // elected on the way back while moving: next detour
  bool detour_swap_ = false;
  std::uint32_t pending_via_ = 0;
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
  double serving_since_ = 0.0;  // start of the current run of service at one providing region
  bool at_provider_ = false;

  FixedVector<Outgoing, kMaxOutbox> outbox_;
  FixedVector<wire::Trace, kMaxTraces> traces_;
  AgentStats stats_{};
  std::uint32_t errors_ = 0;
};

}  // namespace couplet::firmware
