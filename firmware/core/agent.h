// The collaboration logic of one agent (paper Sec. V, docs/design.md §3.8–3.9): it follows its
// lasso plan, looks ahead over its receding horizon (Algorithm 2), asks for help before a
// couple-edge, bids for other agents' requests with the balanced cost (Eq. 1), serves as a
// locked helper (Algorithm 3) and confirms. It is a deterministic state machine over ticks:
// messages in, messages and trace events out; the network shell around it (firmware/net) moves
// the bytes. No allocation, no exceptions.
//
// The state lives in its roles — motion.h (the walk), requester.h (the own request),
// elections.h and helping.h (serving others), liveness.h (peers and heartbeats), failover.h
// (inheritance) — and every role writes its effects to effects.h. This class orders them.
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>
#include <span>

#include "firmware/core/effects.h"
#include "firmware/core/elections.h"
#include "firmware/core/failover.h"
#include "firmware/core/helping.h"
#include "firmware/core/liveness.h"
#include "firmware/core/motion.h"
#include "firmware/core/requester.h"
#include "firmware/core/senders.h"
#include "firmware/core/team.h"
#include "shared/core/status.h"
#include "shared/model/union_model.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

// How a restarted agent comes back (couplet-agent --restart --at R --dead LIST).
struct RestartInfo {
  RegionId region = 0;           // global region id where the robot stands
  std::bitset<kMaxAgents> down;  // agents known to be down at the restart
};

class AgentCore {
 public:
  AgentCore() = default;
  AgentCore(const AgentCore&) = delete;  // its effects refer to its own members
  AgentCore& operator=(const AgentCore&) = delete;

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
  void request_break() { health_.break_requested = true; }
  void request_repair() { health_.repair_requested = true; }
  // Realtime: the network shell lost the link to `peer` (a crash is then declared at the next
  // step instead of after the heartbeat bound).
  void peer_link_lost(std::uint16_t peer);

  // One lockstep tick (or one realtime period): handles `inbox` (sorted by sender, then
  // sequence), moves for team.tick seconds, and fills outbox() and traces() anew. Returns the
  // first error since boot (fault() says where; the step's traces then hold a fault event): the
  // agent's state may be inconsistent from there on, and the caller stops it.
  [[nodiscard]] Status step(std::uint32_t tick, std::span<const Incoming> inbox);

  // The boot event (and the plan) as trace events; call after boot().
  void trace_boot(std::uint32_t tick);

  [[nodiscard]] std::span<const Outgoing> outbox() const { return fx_.outbox(); }
  [[nodiscard]] std::span<const wire::Trace> traces() const { return fx_.traces(); }
  [[nodiscard]] const AgentStats& stats() const { return fx_.stats(); }
  [[nodiscard]] const std::optional<Fault>& fault() const { return fx_.fault(); }
  [[nodiscard]] AgentMode mode() const { return mode_; }
  [[nodiscard]] planner::StateId state() const { return motion_.current_state(); }
  [[nodiscard]] const planner::Plan& plan() const { return motion_.plan(); }
  [[nodiscard]] bool moving() const { return motion_.moving(); }
  [[nodiscard]] const planner::Path& detour() const { return motion_.detour(); }
  [[nodiscard]] bool on_detour() const { return motion_.on_detour(); }
  [[nodiscard]] std::uint32_t position_index() const { return motion_.index(); }
  [[nodiscard]] std::uint32_t status_errors() const { return fx_.errors(); }
  [[nodiscard]] std::uint32_t lost_messages() const { return fx_.lost_messages(); }
  [[nodiscard]] std::uint32_t lost_traces() const { return fx_.lost_traces(); }
  [[nodiscard]] bool serves(std::uint16_t requester) const { return helping_.serves(requester); }
  [[nodiscard]] std::size_t served_count() const { return helping_.size(); }
  [[nodiscard]] std::uint16_t task() const { return task_; }  // whose task it runs
  [[nodiscard]] std::uint8_t model_group() const { return model_.group; }
  [[nodiscard]] const ModelView& model() const { return model_; }
  [[nodiscard]] bool broken() const { return health_.broken; }
  [[nodiscard]] bool knows_failed(std::uint16_t agent) const {
    return agent < kMaxAgents && liveness_.peer(agent).failed;
  }
  // Who this agent believes runs `owner`'s task (kNoAgent when nobody live does).
  [[nodiscard]] std::uint16_t runner_of(std::uint16_t owner) const {
    return liveness_.runner_of(owner, team_.agent_count);
  }
  static constexpr std::uint16_t kNoAgent = firmware::kNoAgent;

 private:
  [[nodiscard]] std::uint32_t region_global(planner::StateId s) const;

  void handle(const Incoming& in);
  // Requests of others, elections and helping (agent.cpp).
  void on_request(std::uint16_t sender, std::uint32_t sent_tick, const wire::Request& r);
  void on_bid(const wire::Bid& b);
  void on_confirm(const wire::Confirm& c);
  void send_bid(Election& e);
  [[nodiscard]] std::int32_t my_bid(Election& e, bool& serving);
  void win(Election& e);
  void serve_again_here(const Election& e);
  void serve_also(const Election& e);
  void arrive_at_provider();
  [[nodiscard]] bool provides(std::uint8_t prop) const;
  [[nodiscard]] bool is_candidate(std::uint16_t agent, std::uint8_t prop) const;
  // The own request (agent.cpp).
  void on_reply(const wire::Reply& r);
  void look_ahead();
  void send_request(bool resend);
  void confirm_crossing();
  void ask_for_entry();
  [[nodiscard]] bool hold_entry();
  // The walk (agent.cpp).
  void move();
  [[nodiscard]] bool depart();
  [[nodiscard]] bool may_depart() const;
  void arrive();
  void trace_arrival();

  // Failures and inheritance (failover.cpp).
  void on_heartbeat(std::uint16_t sender, std::uint32_t sent_tick, const wire::Heartbeat& h);
  void on_warning(const wire::Warning& w);
  void forget_failed(std::uint16_t a);
  void on_inherit(const wire::Inherit& b);
  void on_return(const wire::Return& r);
  void apply_control();
  void announce_restart();
  void break_here();
  void repair_here();
  void check_liveness();
  void send_heartbeats();
  void open_failover(std::uint32_t failure_id, std::uint16_t failed, std::uint16_t task);
  void bid_failover(FailoverElection& f);
  void decide_failovers();
  void start_pending();
  [[nodiscard]] Status start_inheritance(const FailoverElection& f);
  [[nodiscard]] Status start_return();
  // `leaving`: the owner of the task it stops running (traced as an inheritor's return, the
  // point from which its Büchi state is free), or kNoAgent.
  [[nodiscard]] Status resume_own_task(std::uint16_t leaving = kNoAgent, std::uint32_t failure = 0);
  // Resumes at once, or (moving) on arrival at the end of the current edge.
  void resume_when_standing(std::uint16_t leaving, std::uint32_t failure);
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
  [[nodiscard]] std::int32_t failover_bid(const FailoverElection& f);
  [[nodiscard]] bool live_own(std::uint16_t agent) const { return liveness_.live_own(agent); }
  [[nodiscard]] bool free_for_failover() const;
  [[nodiscard]] AgentMode base_mode() const;
  void broadcast(const PeerMessage& m);
  [[nodiscard]] std::uint8_t group_of(std::uint16_t agent) const {
    return team_.agent_group[agent];
  }
  void warn(std::uint16_t failed, wire::FailureKind kind, std::uint32_t failure_id,
            std::uint16_t task, std::uint32_t state, RegionId region);
  [[nodiscard]] Status boot_foreign(const TeamView& team, const ModelView& model,
                                    const RestartInfo& restart,
                                    const planner::PlannerWorkspace& workspace,
                                    const FailoverStorage& failover);

  void set_mode(AgentMode m);

  TeamView team_{};
  ModelView model_{};      // the model being executed (own, or an inherited task's)
  ModelView own_model_{};  // this agent's own task
  FailoverStorage failover_{};
  planner::PlannerWorkspace ws_{};
  double speed_ = 1.0;      // the robot's own speed (m/s), whatever task it runs
  std::uint16_t task_ = 0;  // whose task this agent runs
  std::uint32_t tick_ = 0;
  double now_ = 0.0;
  AgentMode mode_ = AgentMode::kNormal;

  Motion motion_;
  Requester requester_;
  ElectionTable elections_;
  Helping helping_;
  Liveness liveness_;
  FailoverTable failovers_;
  planner::PlanBuffer<> union_plan_;
  Bridge bridge_;
  Health health_;
  Pending pending_;
  Effects fx_;
};

}  // namespace couplet::firmware
