// Failures and task inheritance (paper Sec. VI, Algorithm 4; docs/design.md §3.10): liveness
// by heartbeats within a group, Warning (the broken agent itself, or the lowest-id live member of
// a crashed agent's group), the inheritance election among the least important capable groups
// with union-model bids, the walk over a bridge into the inherited product, and the way back
// when the owner returns. Every agent sees the same messages in the same ticks, so all of them
// agree on who failed and who runs which task without a coordinator.
#include <cmath>
#include <limits>
#include <utility>

#include "firmware/core/agent.h"
#include "shared/image/reader.h"
#include "shared/planner/lasso.h"

namespace couplet::firmware {

namespace {

constexpr double kFailoverTimeoutTicks = 4.0;

std::uint32_t failure_id_of(std::uint32_t tick, std::uint16_t agent) {
  return (tick << 8) | (agent & 0xFFu);
}

// Index of `props` in the model's requirement table, or kNoRequirement when it has none.
std::uint8_t requirement_index(const ModelView& m, PropSet props) {
  for (std::size_t i = 0; i < m.requirements.size(); ++i)
    if (m.requirements[i] == props) return static_cast<std::uint8_t>(i);
  return planner::kNoRequirement;
}

// Marks the states at[0..n) (all at local region r of `m`, the product of `img`) that enter the
// task afresh there: their Büchi state is one automaton step from the initial one on r's label,
// as a bridge enters a task. Returns whether any is.
bool mark_entries(const image::ImageView& img, const ModelView& m, std::uint32_t r,
                  const planner::StateId* at, std::uint32_t n, bool* out) {
  bool any = false;
  const PropSet label = img.region_labels(r);
  const std::uint32_t q0 = img.buchi_initial();
  for (std::uint32_t e = img.buchi_begin(q0); e < img.buchi_end(q0); ++e)
    for (std::uint32_t c = img.guard_begin(e); c < img.guard_end(e); ++c)
      if (img.cube(c).holds(label))
        for (std::uint32_t i = 0; i < n; ++i)
          if (m.state_q[at[i]] == img.buchi_target(e)) out[i] = any = true;
  return any;
}

wire::Mode wire_mode_of(AgentMode m) {
  switch (m) {
    case AgentMode::kNormal:
      return wire::Mode::kNormal;
    case AgentMode::kRequesting:
      return wire::Mode::kWaiting;
    case AgentMode::kLocked:
      return wire::Mode::kLocked;
    case AgentMode::kBroken:
      return wire::Mode::kBroken;
    case AgentMode::kInheriting:
      return wire::Mode::kInheriting;
  }
  return wire::Mode::kNormal;
}

}  // namespace

std::uint16_t AgentCore::runner_of(std::uint16_t owner) const {
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (!peers_[a].failed && peers_[a].task == owner) return a;
  return kNoAgent;
}

bool AgentCore::live_own(std::uint16_t agent) const {
  return agent < kMaxAgents && !peers_[agent].failed && peers_[agent].task == agent;
}

AgentMode AgentCore::base_mode() const {
  if (broken_) return AgentMode::kBroken;
  if (task_ != team_.self || transfer_ != Transfer::kNone || bridging_)
    return AgentMode::kInheriting;
  return AgentMode::kNormal;
}

bool AgentCore::free_for_failover() const {
  return !broken_ && served_.empty() && !outstanding_.active && !on_detour_ && !detour_pending_ &&
         transfer_ == Transfer::kNone && !bridging_ && !replan_pending_ && task_ == team_.self &&
         model_.group == own_model_.group;
}

// To every other agent, failed ones too: a broken agent still listens (it must know who runs its
// task), and a frame for a crashed one is simply not sent.
void AgentCore::broadcast(const PeerMessage& m) {
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (a != team_.self) send(a, m);
}

// A lost link shortens the bound to one more heartbeat period of silence (a link that drops and
// comes back is not a crash).
void AgentCore::peer_link_lost(std::uint16_t peer) {
  if (peer >= kMaxAgents || peer == team_.self || !peers_[peer].heard) return;
  const std::uint32_t bound = kHeartbeatMisses * heartbeat_period_;
  const std::uint32_t soon =
      tick_ + heartbeat_period_ > bound ? tick_ + heartbeat_period_ - bound : 0;
  if (peers_[peer].last_heard > soon) peers_[peer].last_heard = soon;
}

// --- liveness ----------------------------------------------------------------------------------

void AgentCore::send_heartbeats() {
  if (heartbeat_sent_ && tick_ - last_heartbeat_tick_ < heartbeat_period_) return;
  heartbeat_sent_ = true;
  last_heartbeat_tick_ = tick_;
  wire::Heartbeat hb;
  hb.product_state = current_state();
  hb.region = static_cast<std::uint16_t>(region_global(hb.product_state));
  hb.mode = wire_mode_of(mode_);
  hb.group = model_.group;
  hb.task = task_;
  const std::uint8_t g = group_of(team_.self);
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (a != team_.self && group_of(a) == g) send(a, hb);
}

void AgentCore::on_heartbeat(std::uint16_t sender, std::uint32_t, const wire::Heartbeat& h) {
  if (sender >= team_.agent_count || sender == team_.self) return;
  PeerInfo& p = peers_[sender];
  p.last_state = h.product_state;
  p.last_region = h.region;
  p.last_group = h.group;
  // A restarted agent learns from its group who is away on another task, or broken; the others
  // know it from the elections they took part in.
  if (restarted_ && !p.failed) {
    if (h.task < team_.agent_count) p.task = h.task;
    if (h.mode == wire::Mode::kBroken) p.failed = true;
  }
}

void AgentCore::check_liveness() {
  const std::uint32_t bound = kHeartbeatMisses * heartbeat_period_;
  const std::uint8_t g = group_of(team_.self);
  std::bitset<kMaxAgents> lost;
  for (std::uint16_t a = 0; a < team_.agent_count; ++a) {
    if (a == team_.self || group_of(a) != g || peers_[a].failed) continue;
    const std::uint32_t heard = peers_[a].heard ? peers_[a].last_heard : 0;
    if (tick_ > heard + bound) lost.set(a);
  }
  if (lost.none()) return;
  // The lowest-id live member of the group reports (every member computes the same one).
  std::uint16_t reporter = kNoAgent;
  for (std::uint16_t a = 0; a < team_.agent_count && reporter == kNoAgent; ++a)
    if (group_of(a) == g && !peers_[a].failed && !lost.test(a)) reporter = a;
  for (std::uint16_t a = 0; a < team_.agent_count; ++a) {
    if (!lost.test(a)) continue;
    if (reporter != team_.self) {
      // Another member reports it; this one stops counting on it only when the Warning comes.
      // If the reporter is gone too, the bound runs again from now.
      if (reporter == kNoAgent) peers_[a].last_heard = tick_;
      continue;
    }
    warn(a, wire::FailureKind::kCrash, failure_id_of(tick_, a), peers_[a].task,
         peers_[a].last_state, peers_[a].last_region);
  }
}

// Broadcasts the Warning for `failed` (which ran `task`'s task, last seen at `state`) and acts
// on it here too.
void AgentCore::warn(std::uint16_t failed, wire::FailureKind kind, std::uint32_t failure_id,
                     std::uint16_t task, std::uint32_t state, std::uint16_t region) {
  wire::Warning w;
  w.failure_id = failure_id;
  w.failed_agent = failed;
  w.reporter = team_.self;
  w.kind = kind;
  w.task = task;
  w.group = group_of(task);
  w.product_state = state;
  w.region = region;
  for (std::size_t h = 0; h < team_.groups.size(); ++h)
    if ((team_.groups[h].inherits >> w.group) & 1u) w.capacity_mask |= 1u << h;
  broadcast(w);
  trace(wire::TraceEvent::kWarningSent, failed, true, failure_id, true, 0,
        kind == wire::FailureKind::kCrash ? 1 : 0);
  on_warning(w);
}

// --- host control --------------------------------------------------------------------------

void AgentCore::apply_control() {
  if (announce_restart_) {
    announce_restart_ = false;
    // Request ids from before the crash may still sit in the helpers' election tables: start a
    // fresh range, above anything the previous life can have used by this tick.
    next_request_id_ = (tick_ << 4) + 1;
    for (std::uint16_t a = 0; a < team_.agent_count; ++a)
      if (!peers_[a].failed) {
        peers_[a].last_heard = tick_;
        peers_[a].heard = true;
      }
    // Value 2: it stands in another group's workspace, in that group's product (props).
    const bool foreign = model_.group != own_model_.group;
    trace(wire::TraceEvent::kBoot, 0, false, 0, false, foreign ? model_.group : 0, foreign ? 2 : 1);
    trace_plan();
    trace(wire::TraceEvent::kRepair, 0, false, 0, true, 0, 1);
    wire::Return r{0, team_.self, current_state()};
    broadcast(r);
    trace(wire::TraceEvent::kReturn, team_.self, true, 0, true, 0, 0);
    if (transfer_ != Transfer::kNone) set_mode(AgentMode::kInheriting);
  }
  if (break_requested_) {
    break_requested_ = false;
    if (!broken_) {
      broken_ = true;
      my_failure_id_ = failure_id_of(tick_, team_.self);
      trace(wire::TraceEvent::kBreak, 0, false, my_failure_id_, true);
      // Whatever it was doing is abandoned: its helpers and requesters learn it from the
      // Warning and act on their own.
      outstanding_ = {};
      served_.clear();
      at_provider_ = false;
      inherit_pending_ = return_pending_ = false;
      warn(team_.self, wire::FailureKind::kBreak, my_failure_id_, task_, current_state(),
           static_cast<std::uint16_t>(region_global(current_state())));
      set_mode(AgentMode::kBroken);
    }
  }
  if (repair_requested_) {
    repair_requested_ = false;
    if (broken_) {
      broken_ = false;
      return_pending_ = inherit_pending_ = false;
      served_.clear();
      at_provider_ = false;
      trace(wire::TraceEvent::kRepair, 0, false, my_failure_id_, true, 0, 0);
      const wire::Return r{my_failure_id_, team_.self, current_state()};
      broadcast(r);
      trace(wire::TraceEvent::kReturn, team_.self, true, my_failure_id_, true, 0, 0);
      on_return(r);
      const std::uint16_t leaving = task_ != team_.self ? task_ : kNoAgent;
      const std::uint32_t failure = leaving != kNoAgent ? peers_[leaving].failure_id : 0;
      task_ = team_.self;
      if (moving_) {
        replan_pending_ = true;  // finishes the edge it stopped on, then replans
        resume_leaving_ = leaving;
        resume_failure_ = failure;
      } else {
        fail(resume_own_task(leaving, failure));
      }
      set_mode(base_mode());
    }
  }
}

// --- Warning and the election ---------------------------------------------------------------

void AgentCore::on_warning(const wire::Warning& w) {
  const std::uint16_t a = w.failed_agent;
  if (a >= team_.agent_count) return;
  if (a == team_.self && !broken_) {
    // Reported crashed while alive (a link dropped for longer than the bound): it says it is
    // back at once, so whoever inherits its task returns it.
    const wire::Return r{w.failure_id, team_.self, current_state()};
    broadcast(r);
    trace(wire::TraceEvent::kReturn, team_.self, true, w.failure_id, true, 0, 0);
    return;
  }
  PeerInfo& p = peers_[a];
  if (p.failed) return;  // idempotent: one failure, however many reports
  p.failed = true;
  p.crashed = w.kind == wire::FailureKind::kCrash;
  p.failure_id = w.failure_id;
  trace(wire::TraceEvent::kWarningReceived, a, true, w.failure_id, true, 0,
        w.kind == wire::FailureKind::kCrash ? 1 : 0);
  // A restarted agent's book may not know who ran what; the reporter's does.
  const std::uint16_t task = restarted_ && w.task < team_.agent_count ? w.task
                             : p.task < team_.agent_count             ? p.task
                                                                      : w.task;

  // A helper serving the failed requester unlocks (it would wait for a Confirm forever).
  bool served_any = false;
  for (std::size_t i = 0; i < served_.size();) {
    if (served_[i].requester == a) {
      served_.swap_remove(i);
      served_any = true;
    } else {
      ++i;
    }
  }
  if (served_any && served_.empty()) {
    at_provider_ = false;
    set_mode(base_mode());
    trace(wire::TraceEvent::kUnlock, a, true, 0, false, 0, 1);
  }
  // Elections: the failed requester's are void; a failed candidate is no longer waited for; a
  // failed winner's election is open again for the requester's re-send.
  for (std::size_t i = 0; i < elections_.size();) {
    Election& e = elections_[i];
    if (e.requester == a) {
      elections_.swap_remove(i);
      continue;
    }
    e.candidates.reset(a);
    if (e.decided && e.have_winner && e.winner == a) e.have_winner = false;
    if (!e.decided && e.any_bid && e.best_bidder == a) {
      // The favourite is gone: every candidate bids again (all see this Warning in the same
      // tick), so the best of the live ones wins without keeping every bid.
      e.bids_from.reset();
      e.any_bid = false;
      e.opened_at = now_;
      if (e.bid_sent && e.candidates.test(team_.self)) send_bid(e);
    }
    ++i;
  }
  // The own request: a proposition the failed agent held (or was to hold) is asked for again,
  // unless the agent is already inside the coupled region (nothing to undo there).
  if (outstanding_.active && !outstanding_.inside) {
    for (std::uint8_t q = 0; q < kMaxPropositions; ++q) {
      const PropSet bit = PropSet{1} << q;
      if ((outstanding_.replied & bit) && outstanding_.helper[q] == a) outstanding_.replied &= ~bit;
    }
    // Ask again when the failed agent held, or could have been elected for, a missing one.
    bool provider = false;
    for (std::uint8_t q = 0; q < kMaxPropositions && !provider; ++q)
      provider = ((outstanding_.chi & ~outstanding_.replied) >> q & 1u) != 0 &&
                 q < team_.prop_providers.size() &&
                 ((team_.prop_providers[q] >> group_of(a)) & 1u) != 0;
    if (provider) send_request(true);
  }
  // Inheritance elections lose the candidate.
  for (Failover& f : failovers_) f.candidates.reset(a);
  if (inherit_pending_ && a == team_.self) inherit_pending_ = false;
  open_failover(w.failure_id, a, task);
}

void AgentCore::open_failover(std::uint32_t failure_id, std::uint16_t failed, std::uint16_t task) {
  if (task >= team_.agent_count || team_.groups.empty()) return;
  const std::uint8_t g = group_of(task);
  // An earlier election for the same task is over: this failure takes its place.
  for (Failover& f : failovers_)
    if (f.task == task && !f.closed) f.closed = true;
  // Candidates: the live agents on their own task whose group may take over g's task, of the
  // lowest importance among those (the virtual order O).
  std::int32_t lowest = std::numeric_limits<std::int32_t>::max();
  for (std::uint16_t x = 0; x < team_.agent_count; ++x) {
    const std::uint8_t h = group_of(x);
    if (x == task || !live_own(x) || h >= team_.groups.size()) continue;
    if (((team_.groups[h].inherits >> g) & 1u) == 0) continue;
    if (team_.groups[h].importance < lowest) lowest = team_.groups[h].importance;
  }
  Failover f;
  f.failure_id = failure_id;
  f.failed = failed;
  f.task = task;
  f.group = g;
  f.opened_at = now_;
  if (lowest == std::numeric_limits<std::int32_t>::max()) {
    // Nobody may take it over now: a decided election without a winner, elected again after
    // T_u (a candidate may be free by then).
    f.decided = true;
    f.decided_at = now_;
  }
  for (std::uint16_t x = 0; x < team_.agent_count && !f.decided; ++x) {
    const std::uint8_t h = group_of(x);
    if (x == task || !live_own(x) || h >= team_.groups.size()) continue;
    if (((team_.groups[h].inherits >> g) & 1u) && team_.groups[h].importance == lowest)
      f.candidates.set(x);
  }
  // A full table forgets the oldest closed election; failing that, the oldest decided one
  // whose task is held (never a pending winner's, nor one waiting to be elected again).
  if (failovers_.full()) {
    std::size_t drop = failovers_.size();
    for (int pass = 0; pass < 2 && drop == failovers_.size(); ++pass)
      for (std::size_t i = 0; i < failovers_.size(); ++i) {
        const Failover& x = failovers_[i];
        const bool ok = pass == 0 ? x.closed
                                  : x.decided && runner_of(x.task) != kNoAgent &&
                                        !(inherit_pending_ && pending_failure_ == x.failure_id);
        if (ok && (drop == failovers_.size() || x.failure_id < failovers_[drop].failure_id))
          drop = i;
      }
    if (drop < failovers_.size()) failovers_.swap_remove(drop);
  }
  if (failovers_.push_back(f) != Status::kOk) {
    ++stats_.ignored;
    return;
  }
  Failover& mine = failovers_.back();
  if (mine.candidates.test(team_.self)) bid_failover(mine);
}

std::int32_t AgentCore::failover_bid(const Failover& f) {
  if (!free_for_failover() || task_ != team_.self || inherit_pending_) return kDecline;
  planner::StateId from = current_state();
  double offset = 0.0;
  if (moving_) {
    std::uint32_t idx = 0;
    float w = 0.0f;
    if (!next_position(idx, from, w)) return kDecline;
    offset = static_cast<double>(w) * (1.0 - travelled_ / (edge_time_ > 0.0 ? edge_time_ : 1.0));
  }
  const Result<model::UnionPlan> p = plan_union(f.group, true, from);
  if (!p.ok()) return kDecline;
  const model::UnionModel u = failover_.union_store->model();
  // The walk to the bridge stays in the own product and needs no more than the own task's
  // collaboration; a coupled bridge is not walked (the requests name own-product states).
  for (std::uint32_t i = 0; i < p->entry_index; ++i) {
    if (u.part(union_plan_.state(i)) != model::Part::kOwn) return kDecline;
    const std::uint8_t r = union_plan_.requirement(i);
    if (r == planner::kNoRequirement) continue;
    if (i + 1 == p->entry_index ||
        requirement_index(own_model_, u.requirements[r]) == planner::kNoRequirement)
      return kDecline;
  }
  return wire::to_fixed_cost(p->cost + offset);
}

void AgentCore::bid_failover(Failover& f) {
  const std::int32_t cost = failover_bid(f);
  const wire::Inherit bid{f.failure_id, team_.self, cost};
  broadcast(bid);
  trace(wire::TraceEvent::kInheritBid, f.failed, true, f.failure_id, true, 0, cost);
  on_inherit(bid);
}

void AgentCore::on_inherit(const wire::Inherit& b) {
  for (Failover& f : failovers_) {
    if (f.failure_id != b.failure_id || f.decided || f.closed) continue;
    if (b.inheritor >= kMaxAgents || f.bids_from.test(b.inheritor) ||
        !f.candidates.test(b.inheritor))
      return;
    f.bids_from.set(b.inheritor);
    f.costs[b.inheritor] = b.cost;
    return;
  }
  ++stats_.ignored;
}

void AgentCore::decide_failovers() {
  // In failure order, so every agent (whatever its table's order) assigns the same winners.
  for (std::size_t i = 1; i < failovers_.size(); ++i)
    for (std::size_t j = i; j > 0 && failovers_[j].failure_id < failovers_[j - 1].failure_id; --j)
      std::swap(failovers_[j], failovers_[j - 1]);
  for (Failover& f : failovers_) {
    if (f.closed) continue;
    if (f.decided) {
      // Nobody could take the task: elect again after T_u (every agent does, at the same tick).
      if (runner_of(f.task) == kNoAgent && peers_[f.task].failed &&
          now_ - f.decided_at >= team_.ultimate_time - kEps) {
        const std::uint32_t id = f.failure_id;
        const std::uint16_t failed = f.failed, task = f.task;
        f.closed = true;
        open_failover(id, failed, task);
        return;  // the table changed
      }
      continue;
    }
    const bool complete = (f.bids_from & f.candidates) == f.candidates;
    if (!complete && now_ - f.opened_at < kFailoverTimeoutTicks * team_.tick - kEps) continue;
    f.decided = true;
    f.decided_at = now_;
    // The minimum among the candidates still live and free (ties: the lower id); one that an
    // earlier election of this tick took is not free.
    f.any_bid = false;
    for (std::uint16_t x = 0; x < team_.agent_count; ++x) {
      if (!f.candidates.test(x) || !f.bids_from.test(x) || !live_own(x)) continue;
      if (!f.any_bid || f.costs[x] < f.best_cost) {
        f.any_bid = true;
        f.best_cost = f.costs[x];
        f.best = x;
      }
    }
    if (!f.any_bid || f.best_cost == kDecline) continue;
    // The winner runs the task from now on, in every agent's book.
    peers_[f.best].task = f.task;
    if (f.best == team_.self) {
      inherit_pending_ = true;
      pending_failure_ = f.failure_id;
    }
  }
}

void AgentCore::start_pending() {
  if (moving_ || broken_) return;
  if (return_pending_ && !outstanding_.active && served_.empty()) {
    return_pending_ = false;
    fail(start_return());
    return;
  }
  if (!inherit_pending_ || !free_for_failover()) return;
  inherit_pending_ = false;
  for (const Failover& f : failovers_)
    if (f.failure_id == pending_failure_ && !f.closed) {
      if (start_inheritance(f) != Status::kOk) {
        // The plan is gone (the agent moved on meanwhile): give the task back to the election.
        peers_[team_.self].task = team_.self;
        task_ = team_.self;
        ++stats_.ignored;
      }
      return;
    }
}

// --- union plans, transfers and bridges -------------------------------------------------------

Result<model::UnionPlan> AgentCore::plan_union(std::uint8_t g, bool inherit,
                                               planner::StateId local) {
  if (failover_.union_store == nullptr || failover_.inherited == nullptr)
    return Status::kUnavailable;
  const std::uint8_t own = group_of(team_.self);
  if (g >= team_.groups.size() || own >= team_.groups.size() || team_.groups[g].image.empty() ||
      team_.groups[own].image.empty())
    return Status::kNotFound;
  const Result<image::ImageView> mine = image::ImageView::from_bytes(team_.groups[own].image);
  const Result<image::ImageView> theirs = image::ImageView::from_bytes(team_.groups[g].image);
  if (!mine.ok()) return mine.status();
  if (!theirs.ok()) return theirs.status();
  COUPLET_TRY(failover_.union_store->build(*mine, *theirs));
  const model::UnionModel u = failover_.union_store->model();
  const planner::StateId from = inherit ? u.union_state(model::Part::kOwn, local)
                                        : u.union_state(model::Part::kInherited, local);
  if (from >= u.state_count()) return Status::kOutOfRange;
  return inherit ? model::plan_inheritance(u, from, team_.alpha, ws_, union_plan_)
                 : model::plan_return(u, from, team_.alpha, ws_, union_plan_);
}

Status AgentCore::install_transfer(const model::UnionModel& u, const model::UnionPlan& p,
                                   bool inherit, std::uint8_t target_group,
                                   std::uint16_t target_task) {
  const std::uint32_t n = p.entry_index;
  if (n == 0 || n >= union_plan_.size()) return Status::kInvalidArgument;
  const model::Part source = inherit ? model::Part::kOwn : model::Part::kInherited;
  planner::StateId states[kMaxPlanLength];
  std::uint8_t req[kMaxPlanLength];
  float weights[kMaxPlanLength];
  if (n > kMaxPlanLength) return Status::kCapacityExceeded;
  for (std::uint32_t i = 0; i < n; ++i) {
    const planner::StateId s = union_plan_.state(i);
    if (u.part(s) != source) return Status::kInvalidArgument;
    states[i] = u.local_state(s);
    weights[i] = i + 1 < n ? union_plan_.weight(i) : 0.0f;
    req[i] = planner::kNoRequirement;
    const std::uint8_t r = union_plan_.requirement(i);
    if (r != planner::kNoRequirement) {
      // A coupled bridge is not walked (failover_bid declines it too).
      if (i + 1 == n) return Status::kNotFound;
      req[i] = requirement_index(model_, u.requirements[r]);
      if (req[i] == planner::kNoRequirement) return Status::kNotFound;
    }
  }
  COUPLET_TRY(plan_.assign({states, n}, {req, n}, {weights, n}, n - 1));
  const planner::StateId entry = union_plan_.state(n);
  bridge_to_ = u.local_state(entry);
  bridge_weight_ = union_plan_.weight(n - 1);
  bridge_group_ = target_group;
  bridge_task_ = target_task;
  bridge_region_ = static_cast<std::uint16_t>(u.region_global[u.state_region[entry]]);
  transfer_ = inherit ? Transfer::kInherit : Transfer::kReturn;
  on_detour_ = detour_pending_ = detour_swap_ = false;
  detour_.clear();
  index_ = 0;
  return Status::kOk;
}

Status AgentCore::start_inheritance(const Failover& f) {
  const Result<model::UnionPlan> p = plan_union(f.group, true, current_state());
  if (!p.ok()) return p.status();
  const Result<image::ImageView> img = image::ImageView::from_bytes(team_.groups[f.group].image);
  if (!img.ok()) return img.status();
  COUPLET_TRY(failover_.inherited->load(*img, f.group));
  const model::UnionModel u = failover_.union_store->model();
  COUPLET_TRY(install_transfer(u, *p, true, f.group, f.task));
  task_ = f.task;
  set_mode(AgentMode::kInheriting);
  trace(wire::TraceEvent::kInherit, f.task, true, f.failure_id, true, f.group,
        wire::to_fixed_cost(p->cost));
  trace_plan();
  return Status::kOk;
}

Status AgentCore::start_return() {
  const std::uint16_t owner = task_;
  const std::uint32_t failure = peers_[owner].failure_id;
  task_ = team_.self;
  peers_[team_.self].task = team_.self;
  return resume_own_task(owner, failure);
}

Status AgentCore::resume_own_task(std::uint16_t leaving, std::uint32_t failure) {
  // The event comes after the plan is in place: its state is where the way back starts (the
  // reverse search may start from another Büchi state of the same region, like the inheritance).
  const auto returned = [&] {
    if (leaving != kNoAgent) trace(wire::TraceEvent::kReturn, leaving, true, failure, true, 0, 1);
  };
  if (model_.group == own_model_.group) {
    transfer_ = Transfer::kNone;
    bridging_ = false;
    COUPLET_TRY(replan_here());
    returned();
    set_mode(base_mode());
    return Status::kOk;
  }
  if (leaving == kNoAgent) leaving = team_.self;
  // In another group's workspace: back through the union model (the reverse search).
  const Result<model::UnionPlan> p = plan_union(model_.group, false, current_state());
  if (!p.ok()) return p.status();
  const model::UnionModel u = failover_.union_store->model();
  COUPLET_TRY(install_transfer(u, *p, false, own_model_.group, team_.self));
  set_mode(base_mode());
  returned();
  trace_plan();
  return Status::kOk;
}

Status AgentCore::replan_here() {
  const planner::StateId s = current_state();
  planner::LassoQuery q{s, model_.accepting_states, team_.alpha};
  COUPLET_TRY(planner::plan_lasso(model_.graph, q, ws_, plan_));
  index_ = 0;
  on_detour_ = detour_pending_ = detour_swap_ = false;
  detour_.clear();
  trace_plan();
  return Status::kOk;
}

void AgentCore::cross_bridge_arrived() {
  bridging_ = false;
  if (replan_pending_) {
    // Repaired on the bridge (it broke there): it runs its own task again, not the one the
    // bridge led to, which has been elected anew meanwhile.
    bridge_task_ = team_.self;
  }
  const bool inherit = transfer_ == Transfer::kInherit;
  transfer_ = Transfer::kNone;
  model_ = inherit ? failover_.inherited->view() : own_model_;
  task_ = bridge_task_;
  planner::LassoQuery q{bridge_to_, model_.accepting_states, team_.alpha};
  const Status st = planner::plan_lasso(model_.graph, q, ws_, plan_);
  index_ = 0;
  if (st != Status::kOk) {
    // No lasso from the entry state (it had one in the union search): stand there.
    fail(stand_at(bridge_to_));
    fail(st);
  }
  trace(wire::TraceEvent::kModel, bridge_task_, true, 0, false, bridge_group_);
  trace_arrival();
  trace_plan();
  if (replan_pending_) {
    replan_pending_ = false;
    task_ = team_.self;
    fail(resume_own_task(resume_leaving_, resume_failure_));
  }
  set_mode(base_mode());
}

void AgentCore::on_return(const wire::Return& r) {
  const std::uint16_t a = r.agent;
  if (a >= team_.agent_count) return;
  PeerInfo& p = peers_[a];
  p.failed = p.crashed = false;
  p.task = a;
  p.last_heard = tick_;
  p.heard = true;
  // Its elections from before are over (a restarted agent numbers its requests afresh).
  for (std::size_t i = 0; i < elections_.size();)
    if (elections_[i].requester == a)
      elections_.swap_remove(i);
    else
      ++i;
  // Whoever ran its task goes back to its own (in every agent's book at once).
  for (std::uint16_t x = 0; x < team_.agent_count; ++x) {
    if (x == a || peers_[x].task != a) continue;
    peers_[x].task = x;
    if (x == team_.self && task_ == a) {
      if (transfer_ == Transfer::kInherit && model_.group == own_model_.group && !bridging_ &&
          !outstanding_.active) {
        // Still walking to the bridge: turn around where it stands.
        task_ = team_.self;
        if (moving_) {
          replan_pending_ = true;
          resume_leaving_ = a;
          resume_failure_ = p.failure_id;
        } else {
          fail(resume_own_task(a, p.failure_id));
        }
      } else {
        return_pending_ = true;
      }
    }
  }
  if (inherit_pending_)
    for (const Failover& f : failovers_)
      if (f.failure_id == pending_failure_ && f.task == a) inherit_pending_ = false;
  for (Failover& f : failovers_)
    if (f.task == a) f.closed = true;
}

Status AgentCore::boot_restart(const TeamView& team, const ModelView& model,
                               const RestartInfo& restart,
                               const planner::PlannerWorkspace& workspace,
                               const FailoverStorage& failover) {
  if (team.agent_count == 0 || team.self >= team.agent_count) return Status::kInvalidArgument;
  const std::uint8_t own = team.agent_group[team.self];
  const auto region_in = [&](const ModelView& m) -> std::uint32_t {
    for (std::uint32_t r = 0; r < m.region_global.size(); ++r)
      if (m.region_global[r] == restart.region) return r;
    return std::numeric_limits<std::uint32_t>::max();
  };
  const auto states_at = [](const ModelView& m, std::uint32_t r, planner::StateId* out,
                            std::uint32_t cap) {
    std::uint32_t n = 0;
    for (std::uint32_t s = 0; s < m.state_region.size() && n < cap; ++s)
      if (m.state_region[s] == r) out[n++] = s;
    return n;
  };
  planner::StateId at[kMaxBuchiStates];
  const std::uint32_t local = region_in(model);
  if (local != std::numeric_limits<std::uint32_t>::max()) {
    // The task starts afresh here, as at boot: in the automaton's initial state when the
    // product has that state at this region; otherwise in a state the automaton reaches in one
    // step from its initial state on this region's label (as a union bridge enters a task); the
    // one with the cheapest lasso; any state of the region when none is.
    const std::uint32_t n = states_at(model, local, at, kMaxBuchiStates);
    if (n == 0) return Status::kNotFound;
    bool fresh[kMaxBuchiStates] = {};
    bool any_fresh = false;
    if (own < team.groups.size() && !team.groups[own].image.empty()) {
      const Result<image::ImageView> img = image::ImageView::from_bytes(team.groups[own].image);
      if (img.ok()) {
        for (std::uint32_t i = 0; i < n; ++i)
          if (model.state_q[at[i]] == img->buchi_initial()) fresh[i] = any_fresh = true;
        if (!any_fresh) any_fresh = mark_entries(*img, model, local, at, n, fresh);
      }
    }
    Status best_status = Status::kNotFound;
    planner::StateId best = at[0];
    double best_cost = 0.0;
    planner::PlanBuffer<> trial;
    for (std::uint32_t i = 0; i < n; ++i) {
      if (any_fresh && !fresh[i]) continue;
      planner::LassoQuery q{at[i], model.accepting_states, team.alpha};
      if (planner::plan_lasso(model.graph, q, workspace, trial) != Status::kOk) continue;
      const double c = trial.total_cost(team.alpha);
      if (best_status != Status::kOk || c < best_cost) {
        best_status = Status::kOk;
        best = at[i];
        best_cost = c;
      }
    }
    COUPLET_TRY(best_status);
    COUPLET_TRY(boot(team, model, best, workspace, failover));
  } else {
    // Crashed in another group's workspace (while inheriting): walk back through the union model.
    if (failover.inherited == nullptr || failover.union_store == nullptr) return Status::kNotFound;
    std::uint8_t found = 0xFF;
    for (std::uint8_t g = 0; g < team.groups.size() && found == 0xFF; ++g) {
      if (g == own || team.groups[g].image.empty()) continue;
      const Result<image::ImageView> img = image::ImageView::from_bytes(team.groups[g].image);
      if (!img.ok()) continue;
      for (std::uint32_t r = 0; r < img->region_count(); ++r)
        if (img->region_global(r) == restart.region) found = g;
    }
    if (found == 0xFF) return Status::kNotFound;
    const Result<image::ImageView> img = image::ImageView::from_bytes(team.groups[found].image);
    if (!img.ok()) return img.status();
    // The own task's lasso from its usual start keeps boot()'s checks; it is replaced below.
    const planner::StateId any_own = model.accepting_states.empty() ? 0 : model.accepting_states[0];
    COUPLET_TRY(boot(team, model, any_own, workspace, failover));
    COUPLET_TRY(failover.inherited->load(*img, found));
    model_ = failover.inherited->view();
    const std::uint32_t r = region_in(model_);
    const std::uint32_t n = states_at(model_, r, at, kMaxBuchiStates);
    if (n == 0) return Status::kNotFound;
    // Stands in that task's product as if it had just entered it (a bridge's entry: one step of
    // the automaton from its initial state on this region's label), else in its first state.
    bool entry[kMaxBuchiStates] = {};
    std::uint32_t pick = 0;
    if (mark_entries(*img, model_, r, at, n, entry))
      while (!entry[pick]) ++pick;
    COUPLET_TRY(stand_at(at[pick]));
    COUPLET_TRY(resume_own_task());
    traces_.clear();
  }
  restarted_ = true;
  announce_restart_ = true;
  for (std::uint16_t a = 0; a < team.agent_count; ++a)
    if (restart.down.test(a) && a != team.self) peers_[a].failed = peers_[a].crashed = true;
  return Status::kOk;
}

}  // namespace couplet::firmware
