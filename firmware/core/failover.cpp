// Failures and task inheritance (paper Sec. VI, Algorithm 4; docs/design.md §3.10): liveness
// by heartbeats within a group, Warning (the broken agent itself, or the lowest-id live member of
// a crashed agent's group), the inheritance election among the least important capable groups
// with union-model bids, the walk over a bridge into the inherited product, and the way back
// when the owner returns. Every agent sees the same messages in the same ticks, so all of them
// agree on who failed and who runs which task without a coordinator.
#include "firmware/core/failover.h"

#include <limits>
#include <utility>

#include "firmware/core/agent.h"
#include "shared/image/reader.h"
#include "shared/planner/lasso.h"

namespace couplet::firmware {

std::uint8_t requirement_index(const ModelView& m, PropSet props) {
  for (std::size_t i = 0; i < m.requirements.size(); ++i)
    if (m.requirements[i] == props) return static_cast<std::uint8_t>(i);
  return planner::kNoRequirement;
}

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
    case AgentMode::kCount:
      break;
  }
  return wire::Mode::kNormal;
}

void FailoverElection::record(const wire::Inherit& b) {
  if (b.inheritor >= kMaxAgents || bids_from.test(b.inheritor) || !candidates.test(b.inheritor))
    return;
  bids_from.set(b.inheritor);
  costs[b.inheritor] = b.cost;
}

void FailoverTable::sort() {
  for (std::size_t i = 1; i < elections_.size(); ++i)
    for (std::size_t j = i; j > 0 && elections_[j].failure_id < elections_[j - 1].failure_id; --j)
      std::swap(elections_[j], elections_[j - 1]);
}

bool FailoverTable::known(std::uint32_t failure_id) const {
  for (const FailoverElection& f : elections_)
    if (f.failure_id == failure_id) return true;
  return false;
}

Status FailoverTable::keep_early(const wire::Inherit& b) {
  return early_.push_back(b);
}

void FailoverTable::take_early(FailoverElection& f) {
  for (std::size_t i = 0; i < early_.size();)
    if (early_[i].failure_id == f.failure_id) {
      f.record(early_[i]);
      early_.swap_remove(i);
    } else {
      ++i;
    }
}

FailoverElection* FailoverTable::find_open(std::uint32_t failure_id) {
  for (FailoverElection& f : elections_)
    if (f.failure_id == failure_id && !f.decided && !f.closed) return &f;
  return nullptr;
}

AgentMode AgentCore::base_mode() const {
  if (health_.broken) return AgentMode::kBroken;
  // Inside a coupled region (entered after a repair on the edge into it): until the Confirm.
  if (requester_.active() && requester_.inside()) return AgentMode::kRequesting;
  if (task_ != team_.self || bridge_.transfer != Transfer::kNone || bridge_.crossing)
    return AgentMode::kInheriting;
  return AgentMode::kNormal;
}

bool AgentCore::free_for_failover() const {
  return !health_.broken && helping_.empty() && !requester_.active() && !motion_.on_detour() &&
         !motion_.joining_detour() && bridge_.transfer == Transfer::kNone && !bridge_.crossing &&
         !pending_.replan && task_ == team_.self && model_.group == own_model_.group;
}

// To every other agent, failed ones too: a broken agent still listens (it must know who runs its
// task), and a frame for a crashed one is simply not sent.
void AgentCore::broadcast(const PeerMessage& m) {
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (a != team_.self) fx_.send(a, m);
}

void AgentCore::peer_link_lost(std::uint16_t peer) {
  if (peer >= kMaxAgents || peer == team_.self || !liveness_.peer(peer).heard) return;
  liveness_.link_lost(peer, tick_);
}

// --- liveness ----------------------------------------------------------------------------------

void AgentCore::send_heartbeats() {
  if (!liveness_.heartbeat_due(tick_)) return;
  wire::Heartbeat hb;
  hb.product_state = motion_.current_state();
  hb.region = region_global(hb.product_state);
  hb.mode = wire_mode_of(mode_);
  hb.group = model_.group;
  hb.task = task_;
  const std::uint8_t g = group_of(team_.self);
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (a != team_.self && group_of(a) == g) fx_.send(a, hb);
}

void AgentCore::on_heartbeat(std::uint16_t sender, std::uint32_t, const wire::Heartbeat& h) {
  if (sender >= team_.agent_count || sender == team_.self) return;
  liveness_.on_heartbeat(sender, h, health_.restarted, team_.agent_count);
}

void AgentCore::check_liveness() {
  const Silent lost = liveness_.silent(team_, tick_);
  if (lost.agents.none()) return;
  for (std::uint16_t a = 0; a < team_.agent_count; ++a) {
    if (!lost.agents.test(a)) continue;
    PeerInfo& p = liveness_.peer(a);
    if (lost.reporter != team_.self) {
      // Another member reports it; this one stops counting on it only when the Warning comes.
      // If the reporter is gone too, the bound runs again from now.
      if (lost.reporter == kNoAgent) p.last_heard = tick_;
      continue;
    }
    warn(a, wire::FailureKind::kCrash, failure_id_of(tick_, a), p.task, p.last_state,
         p.last_region);
  }
}

// Broadcasts the Warning for `failed` (which ran `task`'s task, last seen at `state`) and acts
// on it here too.
void AgentCore::warn(std::uint16_t failed, wire::FailureKind kind, std::uint32_t failure_id,
                     std::uint16_t task, std::uint32_t state, RegionId region) {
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
  fx_.trace_warning_sent(failed, failure_id, kind);
  on_warning(w);
}

// --- host control --------------------------------------------------------------------------

void AgentCore::apply_control() {
  if (health_.announce_restart) {
    health_.announce_restart = false;
    announce_restart();
  }
  if (health_.break_requested) {
    health_.break_requested = false;
    if (!health_.broken) break_here();
  }
  if (health_.repair_requested) {
    health_.repair_requested = false;
    if (health_.broken) repair_here();
  }
}

void AgentCore::announce_restart() {
  // Request ids from before the crash may still sit in the helpers' election tables: start a
  // fresh range, above anything the previous life can have used by this tick.
  requester_.restart_ids((tick_ << 4) + 1);
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (PeerInfo& p = liveness_.peer(a); !p.failed) {
      p.last_heard = tick_;
      p.heard = true;
    }
  // It may stand in another group's workspace, in that group's product.
  const bool foreign = model_.group != own_model_.group;
  fx_.trace_boot(foreign ? BootKind::kRestartForeign : BootKind::kRestart,
                 foreign ? model_.group : 0);
  fx_.trace_plan(motion_.plan());
  fx_.trace_restart();
  wire::Return r{0, team_.self, motion_.current_state()};
  broadcast(r);
  fx_.trace_return(team_.self, 0, ReturnRole::kRepaired);
  if (bridge_.transfer != Transfer::kNone) set_mode(AgentMode::kInheriting);
}

void AgentCore::break_here() {
  health_.broken = true;
  health_.failure_id = failure_id_of(tick_, team_.self);
  fx_.trace_break(health_.failure_id);
  // Whatever it was doing is abandoned: its helpers and requesters learn it from the Warning
  // and act on their own.
  requester_.reset();
  helping_.clear();
  pending_.inherit = pending_.give_back = pending_.entry = false;
  const planner::StateId s = motion_.current_state();
  warn(team_.self, wire::FailureKind::kBreak, health_.failure_id, task_, s, region_global(s));
  set_mode(AgentMode::kBroken);
}

void AgentCore::repair_here() {
  health_.broken = false;
  pending_.give_back = pending_.inherit = false;
  helping_.clear();
  fx_.trace_repair(health_.failure_id);
  const wire::Return r{health_.failure_id, team_.self, motion_.current_state()};
  broadcast(r);
  fx_.trace_return(team_.self, health_.failure_id, ReturnRole::kRepaired);
  on_return(r);
  const std::uint16_t leaving = task_ != team_.self ? task_ : kNoAgent;
  const std::uint32_t failure = leaving != kNoAgent ? liveness_.peer(leaving).failure_id : 0;
  task_ = team_.self;
  resume_when_standing(leaving, failure);
  set_mode(base_mode());
  // The helpers of the request it had let go at the Warning: an edge into a coupled region is
  // finished only once it is covered again.
  if (pending_.replan) ask_for_entry();
}

void AgentCore::resume_when_standing(std::uint16_t leaving, std::uint32_t failure) {
  if (motion_.moving()) {
    pending_.replan = true;  // finishes the edge it stopped on, then replans
    pending_.leaving = leaving;
    pending_.leaving_failure = failure;
  } else {
    fx_.fail(resume_own_task(leaving, failure), FaultSite::kResume);
  }
}

// --- Warning and the election ---------------------------------------------------------------

void AgentCore::on_warning(const wire::Warning& w) {
  const std::uint16_t a = w.failed_agent;
  if (a >= team_.agent_count) return;
  if (a == team_.self && !health_.broken) {
    // Reported crashed while alive (a link dropped for longer than the bound): it says it is
    // back at once, so whoever inherits its task returns it.
    const wire::Return r{w.failure_id, team_.self, motion_.current_state()};
    broadcast(r);
    fx_.trace_return(team_.self, w.failure_id, ReturnRole::kRepaired);
    return;
  }
  PeerInfo& p = liveness_.peer(a);
  if (p.failed) return;  // idempotent: one failure, however many reports
  p.failed = true;
  p.crashed = w.kind == wire::FailureKind::kCrash;
  p.failure_id = w.failure_id;
  fx_.trace_warning_received(a, w.failure_id, w.kind);
  // A restarted agent's book may not know who ran what; the reporter's does.
  const std::uint16_t task = health_.restarted && w.task < team_.agent_count ? w.task
                             : p.task < team_.agent_count                    ? p.task
                                                                             : w.task;
  forget_failed(a);
  // Inheritance elections lose the candidate.
  for (FailoverElection& f : failovers_) f.candidates.reset(a);
  if (pending_.inherit && a == team_.self) pending_.inherit = false;
  open_failover(w.failure_id, a, task);
}

// What `a`'s failure undoes in the requests: served ones, elections, the own request.
void AgentCore::forget_failed(std::uint16_t a) {
  // A helper serving the failed requester unlocks (it would wait for a Confirm forever).
  if (helping_.drop_requester(a) && helping_.empty()) {
    helping_.set_at_provider(false);
    set_mode(base_mode());
    fx_.trace_unlock_failed(a);
  }
  // Elections: the failed requester's are void; a failed candidate is no longer waited for; a
  // failed winner's election is open again for the requester's re-send.
  elections_.drop_requester(a);
  for (Election& e : elections_) {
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
  }
  // The own request: a proposition the failed agent held (or was to hold) is asked for again,
  // unless the agent is already inside the coupled region (nothing to undo there).
  if (requester_.forget_helper(a)) {
    // Ask again when the failed agent held, or could have been elected for, a missing one.
    bool provider = false;
    for (std::uint8_t q = 0; q < kMaxPropositions && !provider; ++q)
      provider = ((requester_.missing() >> q) & 1u) != 0 && team_.provides(a, q);
    if (provider) send_request(true);
  }
}

void AgentCore::open_failover(std::uint32_t failure_id, std::uint16_t failed, std::uint16_t task) {
  if (task >= team_.agent_count || team_.groups.empty()) return;
  const std::uint8_t g = group_of(task);
  // An earlier election for the same task is over: this failure takes its place.
  for (FailoverElection& f : failovers_)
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
  FailoverElection f;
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
  const auto held = [this](std::uint16_t t) { return runner_of(t) != kNoAgent; };
  const auto pending = [this](std::uint32_t id) {
    return pending_.inherit && pending_.failure == id;
  };
  if (failovers_.add(f, held, pending) != Status::kOk) {
    ++fx_.stats().ignored;
    return;
  }
  FailoverElection& mine = failovers_.back();
  failovers_.take_early(mine);
  if (mine.candidates.test(team_.self)) bid_failover(mine);
}

std::int32_t AgentCore::failover_bid(const FailoverElection& f) {
  if (!free_for_failover() || task_ != team_.self || pending_.inherit) return kDecline;
  planner::StateId from = motion_.current_state();
  double offset = 0.0;
  if (motion_.moving()) {
    std::uint32_t idx = 0;
    float w = 0.0f;
    if (!motion_.next_position(idx, from, w)) return kDecline;
    const double edge = motion_.edge_time() > 0.0 ? motion_.edge_time() : 1.0;
    offset = static_cast<double>(w) * (1.0 - motion_.travelled() / edge);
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

void AgentCore::bid_failover(FailoverElection& f) {
  const std::int32_t cost = failover_bid(f);
  const wire::Inherit bid{f.failure_id, team_.self, cost};
  broadcast(bid);
  fx_.trace_inherit_bid(f.failed, f.failure_id, cost);
  on_inherit(bid);
}

void AgentCore::on_inherit(const wire::Inherit& b) {
  FailoverElection* f = failovers_.find_open(b.failure_id);
  if (f == nullptr) {
    // A bid that overtook the Warning of its failure (links of different senders are not
    // ordered in realtime) is kept for the election the Warning opens: dropping it would let
    // this agent elect another winner than the others.
    if (failovers_.known(b.failure_id) || failovers_.keep_early(b) != Status::kOk)
      ++fx_.stats().ignored;
    return;
  }
  f->record(b);
}

void AgentCore::decide_failovers() {
  failovers_.sort();
  for (FailoverElection& f : failovers_) {
    if (f.closed) continue;
    if (f.decided) {
      // Nobody could take the task: elect again after T_u (every agent does, at the same tick).
      if (runner_of(f.task) == kNoAgent && liveness_.peer(f.task).failed &&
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
    if (!complete && now_ - f.opened_at < FailoverTable::kTimeoutTicks * team_.tick - kEps)
      continue;
    f.decided = true;
    f.decided_at = now_;
    // The minimum among the candidates still live and free (ties: the lower id); one that an
    // earlier election of this tick took is not free.
    if (!f.pick(team_.agent_count, [this](std::uint16_t x) { return live_own(x); })) continue;
    // The winner runs the task from now on, in every agent's book.
    liveness_.peer(f.best).task = f.task;
    if (f.best == team_.self) {
      pending_.inherit = true;
      pending_.failure = f.failure_id;
    }
  }
}

void AgentCore::start_pending() {
  if (motion_.moving() || health_.broken) return;
  if (pending_.give_back && !requester_.active() && helping_.empty()) {
    pending_.give_back = false;
    fx_.fail(start_return(), FaultSite::kReturn);
    return;
  }
  if (!pending_.inherit || !free_for_failover()) return;
  pending_.inherit = false;
  for (const FailoverElection& f : failovers_)
    if (f.failure_id == pending_.failure && !f.closed) {
      if (start_inheritance(f) != Status::kOk) {
        // The plan is gone (the agent moved on meanwhile): give the task back to the election.
        liveness_.peer(team_.self).task = team_.self;
        task_ = team_.self;
        ++fx_.stats().ignored;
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
  COUPLET_TRY(motion_.plan().assign({states, n}, {req, n}, {weights, n}, n - 1));
  const planner::StateId entry = union_plan_.state(n);
  bridge_.to = u.local_state(entry);
  bridge_.weight = union_plan_.weight(n - 1);
  bridge_.group = target_group;
  bridge_.task = target_task;
  bridge_.region = u.region_global[u.state_region[entry]];
  bridge_.transfer = inherit ? Transfer::kInherit : Transfer::kReturn;
  motion_.restart_walk();
  return Status::kOk;
}

Status AgentCore::start_inheritance(const FailoverElection& f) {
  const Result<model::UnionPlan> p = plan_union(f.group, true, motion_.current_state());
  if (!p.ok()) return p.status();
  const Result<image::ImageView> img = image::ImageView::from_bytes(team_.groups[f.group].image);
  if (!img.ok()) return img.status();
  COUPLET_TRY(failover_.inherited->load(*img, f.group));
  const model::UnionModel u = failover_.union_store->model();
  COUPLET_TRY(install_transfer(u, *p, true, f.group, f.task));
  task_ = f.task;
  set_mode(AgentMode::kInheriting);
  fx_.trace_inherit(f.task, f.failure_id, f.group, wire::to_fixed_cost(p->cost));
  fx_.trace_plan(motion_.plan());
  return Status::kOk;
}

Status AgentCore::start_return() {
  const std::uint16_t owner = task_;
  const std::uint32_t failure = liveness_.peer(owner).failure_id;
  task_ = team_.self;
  liveness_.peer(team_.self).task = team_.self;
  return resume_own_task(owner, failure);
}

Status AgentCore::resume_own_task(std::uint16_t leaving, std::uint32_t failure) {
  // The event comes after the plan is in place: its state is where the way back starts (the
  // reverse search may start from another Büchi state of the same region, like the inheritance).
  const auto returned = [&] {
    if (leaving != kNoAgent) fx_.trace_return(leaving, failure, ReturnRole::kInheritor);
  };
  if (model_.group == own_model_.group) {
    bridge_.transfer = Transfer::kNone;
    bridge_.crossing = false;
    COUPLET_TRY(replan_here());
    returned();
    set_mode(base_mode());
    return Status::kOk;
  }
  if (leaving == kNoAgent) leaving = team_.self;
  // In another group's workspace: back through the union model (the reverse search).
  const Result<model::UnionPlan> p = plan_union(model_.group, false, motion_.current_state());
  if (!p.ok()) return p.status();
  const model::UnionModel u = failover_.union_store->model();
  COUPLET_TRY(install_transfer(u, *p, false, own_model_.group, team_.self));
  set_mode(base_mode());
  returned();
  fx_.trace_plan(motion_.plan());
  return Status::kOk;
}

Status AgentCore::replan_here() {
  const planner::StateId s = motion_.current_state();
  planner::LassoQuery q{s, model_.accepting_states, team_.alpha};
  COUPLET_TRY(planner::plan_lasso(model_.graph, q, ws_, motion_.plan()));
  motion_.restart_walk();
  fx_.trace_plan(motion_.plan());
  return Status::kOk;
}

void AgentCore::cross_bridge_arrived() {
  bridge_.crossing = false;
  if (pending_.replan) {
    // Repaired on the bridge (it broke there): it runs its own task again, not the one the
    // bridge led to, which has been elected anew meanwhile.
    bridge_.task = team_.self;
  }
  const bool inherit = bridge_.transfer == Transfer::kInherit;
  bridge_.transfer = Transfer::kNone;
  model_ = inherit ? failover_.inherited->view() : own_model_;
  task_ = bridge_.task;
  planner::LassoQuery q{bridge_.to, model_.accepting_states, team_.alpha};
  const Status st = planner::plan_lasso(model_.graph, q, ws_, motion_.plan());
  motion_.restart_walk();
  if (st != Status::kOk) {
    // No lasso from the entry state (it had one in the union search): stand there.
    fx_.fail(motion_.stand_at(bridge_.to), FaultSite::kBridge);
    fx_.fail(st, FaultSite::kBridge);
  }
  fx_.trace_model(bridge_.task, bridge_.group);
  trace_arrival();
  fx_.trace_plan(motion_.plan());
  if (pending_.replan) {
    pending_.replan = false;
    task_ = team_.self;
    fx_.fail(resume_own_task(pending_.leaving, pending_.leaving_failure), FaultSite::kResume);
  }
  set_mode(base_mode());
}

void AgentCore::on_return(const wire::Return& r) {
  const std::uint16_t a = r.agent;
  if (a >= team_.agent_count) return;
  PeerInfo& p = liveness_.peer(a);
  p.failed = p.crashed = false;
  p.task = a;
  p.last_heard = tick_;
  p.heard = true;
  // Its elections from before are over (a restarted agent numbers its requests afresh).
  elections_.drop_requester(a);
  // Whoever ran its task goes back to its own (in every agent's book at once).
  for (std::uint16_t x = 0; x < team_.agent_count; ++x) {
    if (x == a || liveness_.peer(x).task != a) continue;
    liveness_.peer(x).task = x;
    if (x == team_.self && task_ == a) {
      if (bridge_.transfer == Transfer::kInherit && model_.group == own_model_.group &&
          !bridge_.crossing && !requester_.active()) {
        // Still walking to the bridge: turn around where it stands.
        task_ = team_.self;
        resume_when_standing(a, p.failure_id);
      } else {
        pending_.give_back = true;
      }
    }
  }
  if (pending_.inherit)
    for (const FailoverElection& f : failovers_)
      if (f.failure_id == pending_.failure && f.task == a) pending_.inherit = false;
  for (FailoverElection& f : failovers_)
    if (f.task == a) f.closed = true;
}

namespace {

constexpr std::uint32_t kNoRegion = std::numeric_limits<std::uint32_t>::max();

// The local index of global region `global` in `m`, or kNoRegion.
std::uint32_t local_region(const ModelView& m, RegionId global) {
  for (std::uint32_t r = 0; r < m.region_global.size(); ++r)
    if (m.region_global[r] == global) return r;
  return kNoRegion;
}

// The product states at local region r (at most `cap`) into `out`; returns how many.
std::uint32_t states_at(const ModelView& m, std::uint32_t r, planner::StateId* out,
                        std::uint32_t cap) {
  std::uint32_t n = 0;
  for (std::uint32_t s = 0; s < m.state_region.size() && n < cap; ++s)
    if (m.state_region[s] == r) out[n++] = s;
  return n;
}

// Where the own task starts afresh at local region `local`, as at boot: in the automaton's
// initial state when the product has that state at this region; otherwise in a state the
// automaton reaches in one step from its initial state on this region's label (as a union
// bridge enters a task); the one with the cheapest lasso; any state of the region when none is.
Result<planner::StateId> fresh_start(const TeamView& team, const ModelView& model,
                                     std::uint32_t local,
                                     const planner::PlannerWorkspace& workspace) {
  const std::uint8_t own = team.agent_group[team.self];
  planner::StateId at[kMaxBuchiStates];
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
  if (best_status != Status::kOk) return best_status;
  return best;
}

}  // namespace

Status AgentCore::boot_restart(const TeamView& team, const ModelView& model,
                               const RestartInfo& restart,
                               const planner::PlannerWorkspace& workspace,
                               const FailoverStorage& failover) {
  if (team.agent_count == 0 || team.self >= team.agent_count) return Status::kInvalidArgument;
  const std::uint32_t local = local_region(model, restart.region);
  if (local != kNoRegion) {
    const Result<planner::StateId> start = fresh_start(team, model, local, workspace);
    if (!start.ok()) return start.status();
    COUPLET_TRY(boot(team, model, *start, workspace, failover));
  } else {
    COUPLET_TRY(boot_foreign(team, model, restart, workspace, failover));
  }
  health_.restarted = true;
  health_.announce_restart = true;
  for (std::uint16_t a = 0; a < team.agent_count; ++a)
    if (restart.down.test(a) && a != team.self)
      liveness_.peer(a).failed = liveness_.peer(a).crashed = true;
  return Status::kOk;
}

// Crashed in another group's workspace (while inheriting): walk back through the union model.
Status AgentCore::boot_foreign(const TeamView& team, const ModelView& model,
                               const RestartInfo& restart,
                               const planner::PlannerWorkspace& workspace,
                               const FailoverStorage& failover) {
  if (failover.inherited == nullptr || failover.union_store == nullptr) return Status::kNotFound;
  const std::uint8_t own = team.agent_group[team.self];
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
  const std::uint32_t r = local_region(model_, restart.region);
  planner::StateId at[kMaxBuchiStates];
  const std::uint32_t n = states_at(model_, r, at, kMaxBuchiStates);
  if (n == 0) return Status::kNotFound;
  // Stands in that task's product as if it had just entered it (a bridge's entry: one step of
  // the automaton from its initial state on this region's label), else in its first state.
  bool entry[kMaxBuchiStates] = {};
  std::uint32_t pick = 0;
  if (mark_entries(*img, model_, r, at, n, entry))
    while (!entry[pick]) ++pick;
  COUPLET_TRY(motion_.stand_at(at[pick]));
  COUPLET_TRY(resume_own_task());
  fx_.clear_traces();
  return Status::kOk;
}

}  // namespace couplet::firmware
