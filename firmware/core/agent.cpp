#include "firmware/core/agent.h"

#include "shared/planner/detour.h"
#include "shared/planner/horizon.h"
#include "shared/planner/lasso.h"

namespace couplet::firmware {

namespace {

constexpr int kMaxStepsPerTick = 256;

}  // namespace

Status AgentCore::boot(const TeamView& team, const ModelView& model, planner::StateId start,
                       const planner::PlannerWorkspace& workspace,
                       const FailoverStorage& failover) {
  if (team.agent_count == 0 || team.self >= team.agent_count || team.agent_count > kMaxAgents ||
      team.agent_group.size() < team.agent_count || !(team.tick > 0.0) || !(model.speed > 0.0f))
    return Status::kInvalidArgument;
  if (start >= model.graph.state_count) return Status::kOutOfRange;
  team_ = team;
  model_ = model;
  own_model_ = model;
  failover_ = failover;
  speed_ = model.speed;
  task_ = team.self;
  ws_ = workspace;
  fx_.bind(team.self, motion_, model_, liveness_);

  planner::LassoQuery q{start, model.accepting_states, team.alpha};
  COUPLET_TRY(planner::plan_lasso(model.graph, q, ws_, motion_.plan()));
  motion_.reset();
  mode_ = AgentMode::kNormal;
  requester_.reset();
  elections_.clear();
  helping_.clear();
  fx_.reset_stats();
  liveness_.reset(team.tick);
  failovers_.clear();
  health_ = {};
  pending_ = {};
  bridge_ = {};
  return Status::kOk;
}

std::uint32_t AgentCore::region_global(planner::StateId s) const {
  return model_.region_global[model_.state_region[s]];
}

void AgentCore::trace_boot(std::uint32_t tick) {
  tick_ = tick;
  now_ = tick * team_.tick;
  fx_.begin_step(now_);
  fx_.trace_boot(BootKind::kFresh, 0);
  fx_.trace_plan(motion_.plan());
}

// The arrival at the current state (and the visit, when it is accepting: e.g. a delivery).
void AgentCore::trace_arrival() {
  const bool accepting = model_.accepting[motion_.current_state()] != 0;
  fx_.trace_arrive(accepting);
  if (accepting) {
    ++fx_.stats().accepting_visits;
    fx_.trace_accept();
  }
}

void AgentCore::set_mode(AgentMode m) {
  if (m == mode_) return;
  mode_ = m;
  fx_.trace_mode(m);
}

bool AgentCore::provides(std::uint8_t prop) const {
  return team_.provides(team_.self, prop);
}

bool AgentCore::is_candidate(std::uint16_t agent, std::uint8_t prop) const {
  return agent < team_.agent_count && live_own(agent) && team_.provides(agent, prop);
}

Status AgentCore::step(std::uint32_t tick, std::span<const Incoming> inbox) {
  tick_ = tick;
  now_ = tick * team_.tick;
  fx_.begin_step(now_);
  apply_control();
  for (const Incoming& in : inbox) handle(in);
  check_liveness();
  elections_.decide(now_, ElectionTable::kTimeoutTicks * team_.tick, team_.self,
                    [this](Election& e) { win(e); });
  decide_failovers();
  start_pending();
  move();
  look_ahead();
  send_heartbeats();
  // Forget elections long decided (a re-sent request then opens a fresh one).
  elections_.forget_decided(now_, 4.0 * team_.ultimate_time);
  return fx_.fault() ? fx_.fault()->status : Status::kOk;
}

void AgentCore::handle(const Incoming& in) {
  if (const std::optional<Forgery> f = forgery(team_, requester_, in)) {
    ++fx_.stats().forged;
    fx_.trace_forged(in.sender, f->claimed, f->reason, type_of(in.message));
    return;
  }
  ++fx_.stats().received;
  liveness_.heard(in.sender, in.tick);
  if (const auto* hb = std::get_if<wire::Heartbeat>(&in.message)) {
    on_heartbeat(in.sender, in.tick, *hb);
  } else if (const auto* w = std::get_if<wire::Warning>(&in.message)) {
    on_warning(*w);
  } else if (const auto* ib = std::get_if<wire::Inherit>(&in.message)) {
    on_inherit(*ib);
  } else if (const auto* rt = std::get_if<wire::Return>(&in.message)) {
    on_return(*rt);
  } else if (const auto* r = std::get_if<wire::Request>(&in.message)) {
    on_request(in.sender, in.tick, *r);
  } else if (const auto* b = std::get_if<wire::Bid>(&in.message)) {
    on_bid(*b);
  } else if (const auto* rp = std::get_if<wire::Reply>(&in.message)) {
    on_reply(*rp);
  } else if (const auto* c = std::get_if<wire::Confirm>(&in.message)) {
    on_confirm(*c);
  }
}

// --- requests of others: elections and helping ------------------------------------------------

void AgentCore::on_request(std::uint16_t sender, std::uint32_t sent_tick, const wire::Request& r) {
  if (r.requester == team_.self || r.requester != sender || task_ != team_.self || health_.broken) {
    ++fx_.stats().ignored;
    return;
  }
  for (std::uint8_t p = 0; p < kMaxPropositions; ++p) {
    if (((r.chi >> p) & 1u) == 0 || !provides(p)) continue;
    Election* e = elections_.find(r.requester, r.request_id, p);
    if (e != nullptr && e->decided) {
      // A duplicate of the first send changes nothing. A re-send means the Reply for p has not
      // come within T_u: nobody could help, or the winner could not take it after all (it had
      // started back from an earlier help, say). Every candidate sees the same re-send, so all
      // elect again; a winner that does serve it bids "already serving" and keeps it.
      if (e->have_winner && r.resend_count == 0) continue;
      e->restart();
    }
    if (e == nullptr) e = elections_.open(r.requester, r.request_id, p);
    if (e == nullptr) {
      ++fx_.stats().ignored;
      continue;
    }
    if (e->bid_sent) continue;  // a duplicate while the election runs
    e->have_request = true;
    e->opened_at = now_;
    for (std::uint16_t a = 0; a < team_.agent_count; ++a)
      if (a != r.requester && is_candidate(a, p)) e->candidates.set(a);
    e->t_e = r.t_e_ms / 1000.0 - (now_ - sent_tick * team_.tick);
    send_bid(*e);
  }
}

// Eq. 1 (or a decline, or "already serving") to the other candidates, and to itself.
void AgentCore::send_bid(Election& e) {
  bool serving = false;
  const std::int32_t cost = my_bid(e, serving);
  e.bid_sent = true;
  e.my_real_bid = !serving && cost != kDecline;
  e.my_serving = serving;
  const wire::Bid bid{
      e.request_id, e.requester, e.prop,
      cost,         team_.self,  static_cast<std::uint8_t>(serving ? wire::kBidAlreadyServing : 0)};
  for (std::uint16_t a = 0; a < team_.agent_count; ++a)
    if (a != team_.self && e.candidates.test(a)) {
      fx_.send(a, bid);
      ++fx_.stats().sent_bid;
    }
  fx_.trace_bid(e.requester, e.request_id, e.prop, cost);
  on_bid(bid);
}

std::int32_t AgentCore::my_bid(Election& e, bool& serving) {
  serving = false;
  if (health_.broken || requester_.active() || task_ != team_.self ||
      bridge_.transfer != Transfer::kNone || pending_.inherit || pending_.replan)
    return kDecline;
  switch (helping_.offer(e.requester, e.request_id, e.prop, now_, team_.ultimate_time,
                         motion_.standing_at_via())) {
    case Offer::kServing:
      serving = true;
      return 0;
    case Offer::kRefuse:
      return kDecline;
    case Offer::kPrice:
      break;
  }
  // One detour at a time: decline a second proposition while a bid for another one is open.
  if (elections_.offered_detour_besides(e)) return kDecline;
  // Walking back from the last help: the detour leads to the plan's next accepting state, and
  // the helper gets there before it helps again, so its own task keeps progressing.
  if (motion_.detour_busy()) return kDecline;
  PricedDetour d;
  if (motion_.price_detour(model_, ws_, e.prop, d) != Status::kOk) return kDecline;
  const double arrival = d.offset + d.detour.cost_to_via / speed_;
  return wire::to_fixed_cost(
      planner::balanced_cost(arrival, e.t_e, team_.beta, d.detour.cost, d.cost_minus));
}

void AgentCore::on_bid(const wire::Bid& b) {
  if (!elections_.on_bid(b, provides(b.proposition))) ++fx_.stats().ignored;
}

void AgentCore::win(Election& e) {
  // Failed, or gone to another task since it bid: the requester re-sends after T_u and every
  // candidate elects again.
  if (health_.broken || task_ != team_.self || bridge_.transfer != Transfer::kNone ||
      pending_.inherit) {
    ++fx_.stats().ignored;
    return;
  }
  if (helping_.empty() && motion_.standing_at_via() && helping_.prop() == e.prop) {
    serve_again_here(e);
    return;
  }
  if (!helping_.empty()) {
    serve_also(e);
    return;
  }
  PricedDetour d;
  if (motion_.detour_elected() || motion_.price_detour(model_, ws_, e.prop, d) != Status::kOk ||
      motion_.adopt_detour(d) != Status::kOk) {
    ++fx_.stats().ignored;  // the requester re-sends after T_u and a new election follows
    return;
  }
  fx_.fail(helping_.add(e.requester, e.request_id, e.prop), FaultSite::kServed);
  helping_.begin_run(e.prop, now_);
  set_mode(AgentMode::kLocked);
  fx_.trace_elected(e.requester, e.request_id, e.prop, wire::to_fixed_cost(d.detour.cost));
  if (motion_.join_detour()) arrive_at_provider();
}

// Still at the providing state of the last detour: lock again here.
void AgentCore::serve_again_here(const Election& e) {
  fx_.fail(helping_.add(e.requester, e.request_id, e.prop), FaultSite::kServed);
  set_mode(AgentMode::kLocked);
  fx_.trace_elected(e.requester, e.request_id, e.prop, 0);
  arrive_at_provider();
}

// Already locked for the same proposition: serve this request too (Sec. V-B).
void AgentCore::serve_also(const Election& e) {
  if (helping_.serves(e.requester, e.request_id, e.prop)) {
    // Re-elected for a request it serves (a re-send): say so again if it is there.
    if (helping_.at_provider())
      fx_.send_reply(e.requester, e.request_id, e.prop, Effects::Repeat::kYes);
    return;
  }
  if (helping_.prop() != e.prop || helping_.full()) {
    ++fx_.stats().ignored;
    return;
  }
  fx_.fail(helping_.add(e.requester, e.request_id, e.prop), FaultSite::kServed);
  fx_.trace_elected(e.requester, e.request_id, e.prop, 0);
  if (helping_.at_provider()) {
    fx_.send_reply(e.requester, e.request_id, e.prop, Effects::Repeat::kNo);
    helping_.mark_last_replied();
  }
}

void AgentCore::arrive_at_provider() {
  helping_.set_at_provider(true);
  fx_.trace_wait_begin(WaitReason::kLocked);
  helping_.reply_all([this](const Served& s) {
    fx_.send_reply(s.requester, s.request_id, s.prop, Effects::Repeat::kNo);
  });
}

void AgentCore::on_confirm(const wire::Confirm& c) {
  if (!helping_.confirm(c.requester, c.request_id)) {
    ++fx_.stats().ignored;
    return;
  }
  fx_.trace_confirm_received(c.requester, c.request_id, c.propositions);
  if (helping_.empty()) {
    helping_.set_at_provider(false);
    set_mode(base_mode());
    fx_.trace_unlock();
  }
}

// --- the own request --------------------------------------------------------------------------

void AgentCore::on_reply(const wire::Reply& r) {
  if (r.requester != team_.self || r.proposition >= kMaxPropositions || r.helper >= kMaxAgents ||
      liveness_.peer(r.helper).failed) {
    ++fx_.stats().ignored;
    return;
  }
  switch (requester_.on_reply(r)) {
    case ReplyVerdict::kAccepted:
      fx_.trace_reply_received(r.helper, r.request_id, r.proposition);
      return;
    case ReplyVerdict::kDuplicate:
      return;
    case ReplyVerdict::kRelease: {
      wire::Confirm c;
      c.requester = team_.self;
      c.request_id = r.request_id;
      c.propositions = PropSet{1} << r.proposition;
      fx_.fail(c.helpers.push_back(r.helper), FaultSite::kConfirm);
      fx_.send(r.helper, c);
      ++fx_.stats().sent_confirm;
      ++fx_.stats().ignored;
      return;
    }
    case ReplyVerdict::kLater:
    case ReplyVerdict::kIgnored:
      ++fx_.stats().ignored;
      return;
  }
}

void AgentCore::look_ahead() {
  if (health_.broken || motion_.on_detour() || motion_.joining_detour() || !helping_.empty() ||
      bridge_.crossing)
    return;
  if (requester_.active()) {
    if (requester_.resend_due(now_, team_.ultimate_time)) send_request(true);
    return;
  }
  if (pending_.replan) return;
  // The held task's owner is back: the task goes back once this agent stands, and no new
  // request is made for it meanwhile (the owner may be asking for the same door).
  if (pending_.give_back) return;
  // Algorithm 2: the first state with req ≠ ∅ within T_H.
  auto h = planner::plan_horizon(motion_.plan(), {motion_.index(), speed_, team_.horizon});
  if (!h.ok() || !h->request) return;
  const planner::RequestPoint& rp = *h->request;
  const double te = rp.wait_time - (motion_.moving() ? motion_.travelled() : 0.0);
  // Already standing in the coupled region (a plan made there after a repair or a restart): the
  // stay has begun, and leaving it is the crossing to confirm.
  const bool inside = rp.index == motion_.index() && !motion_.moving();
  requester_.open(rp.index, model_.requirements[rp.requirement], te, inside, now_);
  send_request(false);
}

void AgentCore::send_request(bool resend) {
  const planner::StateId c = motion_.plan().state(requester_.outstanding().index);
  const wire::Request r = requester_.message(resend, now_, team_.self, model_, c);
  for (std::uint16_t a = 0; a < team_.agent_count; ++a) {
    if (a == team_.self) continue;
    bool provider = false;
    for (std::uint8_t p = 0; p < kMaxPropositions && !provider; ++p)
      provider = ((r.chi >> p) & 1u) && is_candidate(a, p);
    if (!provider) continue;
    fx_.send(a, r);
    if (resend)
      ++fx_.stats().resent_request;
    else
      ++fx_.stats().sent_request;
  }
  fx_.trace_request(resend, r.request_id, r.chi, r.t_e_ms);
  set_mode(AgentMode::kRequesting);
}

// Repaired on an edge whose end carries req (it broke on its way into the coupled region, its
// request reset and its helpers gone): a new request for that state, the agent waiting where it
// stands on the edge (T_e = 0), short of the region.
void AgentCore::ask_for_entry() {
  if (!motion_.moving() || motion_.on_detour() || bridge_.crossing || requester_.active()) return;
  const planner::Plan& p = motion_.plan();
  const std::uint32_t n = p.next(motion_.index());
  const std::uint8_t req = p.requirement(n);
  if (req == planner::kNoRequirement) return;
  requester_.open(n, model_.requirements[req], 0.0, false, now_);
  pending_.entry = true;
  send_request(false);
}

// True while a repaired agent must stay short of the coupled region its edge leads into.
bool AgentCore::hold_entry() {
  if (!pending_.entry) return false;
  const std::optional<std::uint32_t> covered = requester_.covered_index();
  if (!requester_.active() || (covered && *covered == requester_.outstanding().index)) {
    pending_.entry = false;
    if (motion_.end_wait()) fx_.trace_wait_end();
    return false;
  }
  if (motion_.begin_wait()) fx_.trace_wait_begin(WaitReason::kReplies);
  return true;
}

// Left the coupled region: Confirm to every helper (Algorithm 3, lines 15–16).
void AgentCore::confirm_crossing() {
  Status st = Status::kOk;
  const wire::Confirm c = requester_.crossing_confirm(team_.self, team_.agent_count, st);
  fx_.fail(st, FaultSite::kConfirm);
  for (std::uint16_t h : c.helpers) {
    fx_.send(h, c);
    ++fx_.stats().sent_confirm;
  }
  fx_.trace_confirm_sent(c.request_id, c.propositions);
  requester_.finish();
  set_mode(base_mode());
}

// --- the walk ---------------------------------------------------------------------------------

bool AgentCore::may_depart() const {
  if (health_.broken) return false;
  // A helper that offered to keep serving from where it stands waits for the election.
  if (elections_.awaiting_serving_decision()) return false;
  return motion_.may_leave(!helping_.empty(), requester_.covered_index());
}

void AgentCore::move() {
  if (health_.broken) return;  // stands (or stays on its edge) until repaired
  if (hold_entry()) return;
  double budget = team_.tick;
  for (int steps = 0; steps < kMaxStepsPerTick; ++steps) {
    if (!motion_.moving() && (pending_.inherit || pending_.give_back)) start_pending();
    if (!motion_.moving() && !depart()) return;
    if (!motion_.travel(budget)) return;
    arrive();
  }
}

// Leaves the current state when it may; false when it stays.
bool AgentCore::depart() {
  if (!may_depart()) {
    if (!helping_.at_provider() && motion_.begin_wait())
      fx_.trace_wait_begin(requester_.active() ? WaitReason::kReplies : WaitReason::kElection);
    return false;
  }
  // The end of a transfer walk: cross the bridge into the other product (Algorithm 4).
  if (bridge_.transfer != Transfer::kNone && motion_.at_gamma()) {
    motion_.depart(static_cast<double>(bridge_.weight) / speed_);
    bridge_.crossing = true;
    if (motion_.end_wait()) fx_.trace_wait_end();
    fx_.trace_depart(bridge_.region, std::nullopt);
    return true;
  }
  if (motion_.in_waiting_cycle()) return false;  // once in it, the agent stays
  std::uint32_t idx = 0;
  planner::StateId next = 0;
  float w = 0.0f;
  if (!motion_.next_position(idx, next, w)) return false;
  motion_.depart(static_cast<double>(w) / speed_);
  if (motion_.end_wait()) fx_.trace_wait_end();
  fx_.trace_depart(region_global(next), next);
  return true;
}

void AgentCore::arrive() {
  if (bridge_.crossing) {
    cross_bridge_arrived();
    return;
  }
  fx_.fail(motion_.advance(), FaultSite::kDetour);
  trace_arrival();
  if (motion_.at_via() && !helping_.empty() && !helping_.at_provider()) arrive_at_provider();
  if (!motion_.on_detour() && requester_.arrive(motion_.index())) confirm_crossing();
  if (pending_.replan) {
    pending_.replan = false;
    fx_.fail(resume_own_task(pending_.leaving, pending_.leaving_failure), FaultSite::kResume);
    // Entered covered after a repair on the edge: the stay is the new plan's first state.
    if (requester_.active() && requester_.inside()) requester_.rebase(motion_.index());
  }
}

}  // namespace couplet::firmware
