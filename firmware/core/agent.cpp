#include "firmware/core/agent.h"

#include <cmath>
#include <limits>

#include "shared/planner/detour.h"
#include "shared/planner/horizon.h"
#include "shared/planner/lasso.h"

namespace couplet::firmware {

namespace {

constexpr int kMaxStepsPerTick = 256;
constexpr double kElectionTimeoutTicks = 4.0;

// Bid order: a helper already serving the proposition first (Sec. V-B), then the balanced cost,
// then the lower agent id.
bool better(bool serving_a, std::int32_t cost_a, std::uint16_t id_a, bool serving_b,
            std::int32_t cost_b, std::uint16_t id_b) {
  if (serving_a != serving_b) return serving_a;
  if (cost_a != cost_b) return cost_a < cost_b;
  return id_a < id_b;
}

std::uint32_t to_ms(double seconds) {
  if (!(seconds > 0.0)) return 0;
  const double ms = std::round(seconds * 1000.0);
  return ms >= 4.0e9 ? 4000000000u : static_cast<std::uint32_t>(ms);
}

}  // namespace

const char* to_string(AgentMode mode) {
  switch (mode) {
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
  }
  return "unknown";
}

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

  planner::LassoQuery q{start, model.accepting_states, team.alpha};
  COUPLET_TRY(planner::plan_lasso(model.graph, q, ws_, plan_));
  detour_.clear();
  first_sent_at_ = 0.0;

  on_detour_ = detour_pending_ = detour_swap_ = false;
  index_ = 0;
  moving_ = false;
  travelled_ = edge_time_ = 0.0;
  mode_ = AgentMode::kNormal;
  outstanding_ = {};
  elections_.clear();
  served_.clear();
  at_provider_ = false;
  stats_ = {};
  for (std::uint16_t a = 0; a < kMaxAgents; ++a) {
    peers_[a] = PeerInfo{};
    peers_[a].task = a;
  }
  failovers_.clear();
  broken_ = break_requested_ = repair_requested_ = announce_restart_ = restarted_ = false;
  inherit_pending_ = return_pending_ = replan_pending_ = bridging_ = false;
  transfer_ = Transfer::kNone;
  my_failure_id_ = 0;
  heartbeat_sent_ = false;
  last_heartbeat_tick_ = 0;
  const double period = std::round(kHeartbeatSeconds / team.tick);
  heartbeat_period_ = period < 1.0 ? 1u : static_cast<std::uint32_t>(period);
  return Status::kOk;
}

planner::StateId AgentCore::current_state() const {
  return on_detour_ ? detour_.state(index_) : plan_.state(index_);
}

std::uint32_t AgentCore::region_global(planner::StateId s) const {
  return model_.region_global[model_.state_region[s]];
}

bool AgentCore::next_position(std::uint32_t& index, planner::StateId& next, float& w) const {
  if (on_detour_) {
    if (index_ + 1 >= detour_.size()) return false;
    index = index_ + 1;
    next = detour_.state(index);
    w = detour_.weight(index_);
    return true;
  }
  index = plan_.next(index_);
  next = plan_.state(index);
  w = plan_.weight(index_);
  return true;
}

void AgentCore::trace(wire::TraceEvent ev, std::uint16_t other, bool has_other,
                      std::uint32_t request, bool has_request, PropSet props, std::int32_t value) {
  wire::Trace t;
  t.time_ms = to_ms(now_);
  t.agent = team_.self;
  t.event = ev;
  const planner::StateId s = current_state();
  t.region = static_cast<std::uint16_t>(region_global(s));
  t.product_state = s;
  if (has_other) t.other = other;
  if (has_request) t.request_id = request;
  t.props = props;
  t.value = value;
  fail(traces_.push_back(t));
}

void AgentCore::trace_boot(std::uint32_t tick) {
  tick_ = tick;
  now_ = tick * team_.tick;
  traces_.clear();
  trace(wire::TraceEvent::kBoot);
  trace_plan();
}

void AgentCore::trace_plan() {
  trace(wire::TraceEvent::kPlan, 0, false, plan_.gamma(), true, 0,
        static_cast<std::int32_t>(plan_.size()));
}

// The arrival at the current state (and the visit, when it is accepting: e.g. a delivery).
void AgentCore::trace_arrival() {
  const bool accepting = model_.accepting[current_state()] != 0;
  trace(wire::TraceEvent::kArrive, 0, false, 0, false, 0, accepting ? 1 : 0);
  if (accepting) {
    ++stats_.accepting_visits;
    trace(wire::TraceEvent::kAccept);
  }
}

// A plan of one state with no cost: the agent stands there.
Status AgentCore::stand_at(planner::StateId s) {
  const std::uint8_t none = planner::kNoRequirement;
  const float zero = 0.0f;
  return plan_.assign(std::span<const planner::StateId>(&s, 1),
                      std::span<const std::uint8_t>(&none, 1), std::span<const float>(&zero, 1), 0);
}

void AgentCore::send(std::uint16_t to, const PeerMessage& m) {
  // Nothing goes to an agent known to have crashed until it says it is back: whether a frame to
  // a dead link is refused or lost depends on when the OS notices, not on the protocol.
  if (to < kMaxAgents && peers_[to].crashed) return;
  fail(outbox_.push_back({to, m}));
}

void AgentCore::set_mode(AgentMode m) {
  if (m == mode_) return;
  mode_ = m;
  trace(wire::TraceEvent::kMode, 0, false, 0, false, 0, static_cast<std::int32_t>(m));
}

bool AgentCore::provides(std::uint8_t prop) const {
  return prop < team_.prop_providers.size() &&
         ((team_.prop_providers[prop] >> team_.agent_group[team_.self]) & 1u) != 0;
}

bool AgentCore::is_candidate(std::uint16_t agent, std::uint8_t prop) const {
  return agent < team_.agent_count && live_own(agent) && prop < team_.prop_providers.size() &&
         ((team_.prop_providers[prop] >> team_.agent_group[agent]) & 1u) != 0;
}

Status AgentCore::step(std::uint32_t tick, std::span<const Incoming> inbox) {
  tick_ = tick;
  now_ = tick * team_.tick;
  outbox_.clear();
  traces_.clear();
  apply_control();
  for (const Incoming& in : inbox) handle(in);
  check_liveness();
  decide_elections();
  decide_failovers();
  start_pending();
  move();
  look_ahead();
  send_heartbeats();
  // Forget elections long decided (a re-sent request then opens a fresh one).
  for (std::size_t i = 0; i < elections_.size();) {
    if (elections_[i].decided && now_ - elections_[i].decided_at > 4.0 * team_.ultimate_time)
      elections_.swap_remove(i);
    else
      ++i;
  }
  return errors_ == 0 ? Status::kOk : Status::kCapacityExceeded;
}

void AgentCore::handle(const Incoming& in) {
  ++stats_.received;
  if (in.sender < kMaxAgents) {
    PeerInfo& p = peers_[in.sender];
    if (!p.heard || in.tick > p.last_heard) p.last_heard = in.tick;
    p.heard = true;
  }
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

// Decided elections are kept only to recognise re-sends; when the table is full the oldest goes
// (a busy door fills 32 entries well within the 4·T_u they would otherwise stay).
bool AgentCore::evict_decided_election() {
  std::size_t oldest = elections_.size();
  for (std::size_t i = 0; i < elections_.size(); ++i)
    if (elections_[i].decided &&
        (oldest == elections_.size() || elections_[i].decided_at < elections_[oldest].decided_at))
      oldest = i;
  if (oldest == elections_.size()) return false;
  elections_.swap_remove(oldest);
  return true;
}

AgentCore::Election* AgentCore::find_election(std::uint16_t requester, std::uint32_t id,
                                              std::uint8_t p) {
  for (Election& e : elections_)
    if (e.requester == requester && e.request_id == id && e.prop == p) return &e;
  return nullptr;
}

void AgentCore::on_request(std::uint16_t sender, std::uint32_t sent_tick, const wire::Request& r) {
  if (r.requester == team_.self || r.requester != sender || task_ != team_.self || broken_) {
    ++stats_.ignored;
    return;
  }
  for (std::uint8_t p = 0; p < kMaxPropositions; ++p) {
    if (((r.chi >> p) & 1u) == 0 || !provides(p)) continue;
    Election* e = find_election(r.requester, r.request_id, p);
    if (e != nullptr && e->decided) {
      // A duplicate of the first send changes nothing. A re-send means the Reply for p has not
      // come within T_u: nobody could help, or the winner could not take it after all (it had
      // started back from an earlier help, say). Every candidate sees the same re-send, so all
      // elect again; a winner that does serve it bids "already serving" and keeps it.
      if (e->have_winner && r.resend_count == 0) continue;
      const std::uint16_t req = e->requester;
      *e = Election{};
      e->requester = req;
      e->request_id = r.request_id;
      e->prop = p;
    }
    if (e == nullptr) {
      if (elections_.full() && !evict_decided_election()) {
        ++stats_.ignored;
        continue;
      }
      fail(elections_.push_back(Election{}));
      e = &elections_.back();
      e->requester = r.requester;
      e->request_id = r.request_id;
      e->prop = p;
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
      send(a, bid);
      ++stats_.sent_bid;
    }
  trace(wire::TraceEvent::kBidSent, e.requester, true, e.request_id, true, PropSet{1} << e.prop,
        cost);
  on_bid(bid);
}

std::int32_t AgentCore::my_bid(Election& e, bool& serving) {
  serving = false;
  if (broken_ || outstanding_.active || task_ != team_.self || transfer_ != Transfer::kNone ||
      inherit_pending_ || replan_pending_)
    return kDecline;
  // Sec. V-B reuses a locked helper for overlapping requests; a queue of requesters would then
  // keep it locked for good and starve its own task. After T_u of continuous service it lets
  // another candidate take the next request (it still keeps those it serves).
  const bool fresh = now_ - serving_since_ < team_.ultimate_time - kEps;
  if (!served_.empty()) {
    bool same = false;
    for (const Served& s : served_)
      same = same || (s.requester == e.requester && s.request_id == e.request_id);
    if (serving_prop_ == e.prop && (fresh || same)) {
      serving = true;
      return 0;
    }
    return kDecline;
  }
  // Just unlocked and still standing where it provided this proposition: serve again at once
  // (Sec. V-B, a request overlapping the one just confirmed).
  if (on_detour_ && index_ == detour_via_ && !moving_ && serving_prop_ == e.prop && fresh) {
    serving = true;
    return 0;
  }
  // One detour at a time: decline a second proposition while a bid for another one is open.
  for (const Election& o : elections_)
    if (&o != &e && !o.decided && o.my_real_bid && o.prop != e.prop) return kDecline;
  // Walking back from the last help: the detour leads to the plan's next accepting state, and
  // the helper gets there before it helps again, so its own task keeps progressing.
  if (on_detour_ || detour_pending_ || detour_swap_) return kDecline;
  planner::Detour d;
  double cost_minus = 0.0, offset = 0.0;
  std::uint32_t target_index = 0;
  if (compute_detour(e.prop, d, cost_minus, target_index, offset) != Status::kOk) return kDecline;
  const double arrival = offset + d.cost_to_via / speed_;
  return wire::to_fixed_cost(
      planner::balanced_cost(arrival, e.t_e, team_.beta, d.cost, cost_minus));
}

Status AgentCore::compute_detour(std::uint8_t prop, planner::Detour& out, double& cost_minus,
                                 std::uint32_t& target_index, double& offset) {
  FixedVector<std::uint32_t, kMaxRegions> providing;
  for (std::uint32_t r = 0; r < model_.region_labels.size(); ++r)
    if ((model_.region_labels[r] >> prop) & 1u) COUPLET_TRY(providing.push_back(r));
  if (providing.empty()) return Status::kNotFound;
  if (on_detour_) {
    // On the way back from a help: R− is the rest of that way, R+ a new detour from the next
    // node to the same plan state.
    std::uint32_t from = index_;
    offset = 0.0;
    if (moving_) {
      from = index_ + 1;
      offset = edge_time_ - travelled_;
    }
    if (from >= detour_.size()) return Status::kOutOfRange;
    cost_minus = 0.0;
    for (std::uint32_t k = from; k + 1 < detour_.size(); ++k)
      cost_minus += static_cast<double>(detour_.weight(k));
    target_index = detour_resume_;
    planner::DetourQuery q{detour_.state(from), plan_.state(detour_resume_), model_.state_region,
                           providing.span()};
    auto d = planner::find_detour(model_.graph, model_.reverse, q, ws_, candidate_);
    if (!d.ok()) return d.status();
    out = *d;
    return Status::kOk;
  }
  std::uint32_t from_index = index_;
  offset = 0.0;
  if (moving_) {
    from_index = plan_.next(index_);
    offset = edge_time_ - travelled_;
  }
  // R−: the plan from here to its next accepting state.
  target_index = from_index;
  for (std::uint32_t k = 0; k < plan_.size(); ++k) {
    if (model_.accepting[plan_.state(target_index)]) break;
    target_index = plan_.next(target_index);
  }
  auto walk = planner::plan_walk_cost(plan_, from_index, target_index);
  if (!walk.ok()) return walk.status();
  cost_minus = *walk;

  planner::DetourQuery q{plan_.state(from_index), plan_.state(target_index), model_.state_region,
                         providing.span()};
  auto d = planner::find_detour(model_.graph, model_.reverse, q, ws_, candidate_);
  if (!d.ok()) return d.status();
  out = *d;
  return Status::kOk;
}

void AgentCore::on_bid(const wire::Bid& b) {
  Election* e = find_election(b.requester, b.request_id, b.proposition);
  if (e == nullptr) {
    if (!provides(b.proposition) || (elections_.full() && !evict_decided_election())) {
      ++stats_.ignored;
      return;
    }
    fail(elections_.push_back(Election{}));
    e = &elections_.back();
    e->requester = b.requester;
    e->request_id = b.request_id;
    e->prop = b.proposition;
  }
  if (e->decided || b.bidder >= kMaxAgents || e->bids_from.test(b.bidder)) return;
  e->bids_from.set(b.bidder);
  const bool serving = (b.flags & wire::kBidAlreadyServing) != 0;
  if (!e->any_bid ||
      better(serving, b.cost, b.bidder, e->best_serving, e->best_cost, e->best_bidder)) {
    e->any_bid = true;
    e->best_serving = serving;
    e->best_cost = b.cost;
    e->best_bidder = b.bidder;
  }
}

void AgentCore::decide_elections() {
  for (Election& e : elections_) {
    if (e.decided || !e.have_request) continue;
    // All candidates' bids are in (lockstep: the tick after the request), or a candidate stayed
    // silent past the bound and the election goes ahead without it.
    const bool complete = (e.bids_from & e.candidates) == e.candidates;
    if (!complete && now_ - e.opened_at < kElectionTimeoutTicks * team_.tick - kEps) continue;
    e.decided = true;
    e.decided_at = now_;
    e.have_winner = e.any_bid && (e.best_serving || e.best_cost != kDecline);
    e.winner = e.best_bidder;
    if (e.have_winner && e.winner == team_.self) win(e);
  }
}

void AgentCore::win(Election& e) {
  // Failed, or gone to another task since it bid: the requester re-sends after T_u and every
  // candidate elects again.
  if (broken_ || task_ != team_.self || transfer_ != Transfer::kNone || inherit_pending_) {
    ++stats_.ignored;
    return;
  }
  if (served_.empty() && on_detour_ && index_ == detour_via_ && !moving_ &&
      serving_prop_ == e.prop) {
    // Still at the providing state of the last detour: lock again here.
    fail(served_.push_back({e.requester, e.request_id, e.prop, false}));
    set_mode(AgentMode::kLocked);
    trace(wire::TraceEvent::kElected, e.requester, true, e.request_id, true, PropSet{1} << e.prop,
          0);
    arrive_at_provider();
    return;
  }
  if (!served_.empty()) {
    bool already = false;
    for (const Served& s : served_)
      already = already ||
                (s.requester == e.requester && s.request_id == e.request_id && s.prop == e.prop);
    if (already) {
      // Re-elected for a request it serves (a re-send): say so again if it is there.
      if (at_provider_) {
        send(e.requester, wire::Reply{team_.self, e.requester, e.request_id, e.prop});
        ++stats_.sent_reply;
      }
      return;
    }
    if (serving_prop_ != e.prop || served_.full()) {
      ++stats_.ignored;
      return;
    }
    fail(served_.push_back({e.requester, e.request_id, e.prop, false}));
    trace(wire::TraceEvent::kElected, e.requester, true, e.request_id, true, PropSet{1} << e.prop,
          0);
    if (at_provider_) {
      send(e.requester, wire::Reply{team_.self, e.requester, e.request_id, e.prop});
      ++stats_.sent_reply;
      served_.back().replied = true;
      trace(wire::TraceEvent::kReplySent, e.requester, true, e.request_id, true,
            PropSet{1} << e.prop);
    }
    return;
  }
  planner::Detour d;
  double cost_minus = 0.0, offset = 0.0;
  std::uint32_t target_index = 0;
  const bool walking_back = on_detour_;
  if (detour_pending_ || detour_swap_ ||
      compute_detour(e.prop, d, cost_minus, target_index, offset) != Status::kOk ||
      (walking_back && moving_ ? pending_detour_.copy_from(candidate_)
                               : detour_.copy_from(candidate_)) != Status::kOk) {
    ++stats_.ignored;  // the requester re-sends after T_u and a new election follows
    return;
  }
  if (walking_back && moving_) {
    // The new detour starts at the node this edge leads to: switch to it on arrival.
    detour_swap_ = true;
    pending_via_ = d.via_index;
  } else {
    detour_via_ = d.via_index;
  }
  detour_resume_ = target_index;
  fail(served_.push_back({e.requester, e.request_id, e.prop, false}));
  serving_prop_ = e.prop;
  serving_since_ = now_;
  set_mode(AgentMode::kLocked);
  trace(wire::TraceEvent::kElected, e.requester, true, e.request_id, true, PropSet{1} << e.prop,
        wire::to_fixed_cost(d.cost));
  if (walking_back && moving_) return;
  if (moving_) {
    detour_pending_ = true;  // the detour starts at the state this edge leads to
  } else {
    on_detour_ = true;
    index_ = 0;
    if (detour_via_ == 0) arrive_at_provider();
  }
}

void AgentCore::arrive_at_provider() {
  at_provider_ = true;
  trace(wire::TraceEvent::kWaitBegin, 0, false, 0, false, 0, kWaitLocked);
  for (Served& s : served_)
    if (!s.replied) {
      send(s.requester, wire::Reply{team_.self, s.requester, s.request_id, s.prop});
      ++stats_.sent_reply;
      s.replied = true;
      trace(wire::TraceEvent::kReplySent, s.requester, true, s.request_id, true,
            PropSet{1} << s.prop);
    }
}

void AgentCore::on_reply(const wire::Reply& r) {
  if (r.requester != team_.self || r.proposition >= kMaxPropositions || r.helper >= kMaxAgents ||
      peers_[r.helper].failed) {
    ++stats_.ignored;
    return;
  }
  const PropSet bit = PropSet{1} << r.proposition;
  const bool current = outstanding_.active && r.request_id == outstanding_.id;
  if (!current || (outstanding_.chi & bit) == 0 ||
      ((outstanding_.replied & bit) != 0 && outstanding_.helper[r.proposition] != r.helper)) {
    // A helper that arrived for a request already served (or finished) by another one: nothing
    // will confirm it otherwise, so release it now (or with the crossing, if one is under way).
    if (current && outstanding_.inside) {
      outstanding_.extra.set(r.helper);
    } else if (!current || (outstanding_.replied & bit) != 0) {
      wire::Confirm c;
      c.requester = team_.self;
      c.request_id = r.request_id;
      c.propositions = bit;
      fail(c.helpers.push_back(r.helper));
      send(r.helper, c);
      ++stats_.sent_confirm;
    }
    ++stats_.ignored;
    return;
  }
  if ((outstanding_.replied & bit) != 0) return;
  outstanding_.replied |= bit;
  outstanding_.helper[r.proposition] = r.helper;
  trace(wire::TraceEvent::kReplyReceived, r.helper, true, r.request_id, true, bit);
}

void AgentCore::on_confirm(const wire::Confirm& c) {
  bool any = false;
  for (std::size_t i = 0; i < served_.size();) {
    if (served_[i].requester == c.requester && served_[i].request_id == c.request_id) {
      served_.swap_remove(i);
      any = true;
    } else {
      ++i;
    }
  }
  if (!any) {
    ++stats_.ignored;
    return;
  }
  trace(wire::TraceEvent::kConfirmReceived, c.requester, true, c.request_id, true, c.propositions);
  if (served_.empty()) {
    at_provider_ = false;
    set_mode(base_mode());
    trace(wire::TraceEvent::kUnlock);
  }
}

bool AgentCore::may_depart() const {
  if (broken_) return false;
  // A helper that offered to keep serving from where it stands waits for the election.
  for (const Election& e : elections_)
    if (!e.decided && e.bid_sent && e.my_serving) return false;
  if (on_detour_) return !(index_ == detour_via_ && !served_.empty());
  if (detour_pending_) return true;
  const auto covered = [&](std::uint32_t i) {
    return outstanding_.active && outstanding_.index == i &&
           (outstanding_.replied & outstanding_.chi) == outstanding_.chi;
  };
  // Leaving a req state crosses its couple-edge; entering one starts the coupled stay
  // (Semantics 9: wait at the predecessor until every proposition is replied).
  if (plan_.requirement(index_) != planner::kNoRequirement && !covered(index_)) return false;
  const std::uint32_t n = plan_.next(index_);
  if (plan_.requirement(n) != planner::kNoRequirement && !covered(n)) return false;
  return true;
}

void AgentCore::move() {
  if (broken_) return;  // stands (or stays on its edge) until repaired
  double budget = team_.tick;
  for (int steps = 0; steps < kMaxStepsPerTick; ++steps) {
    if (!moving_ && (inherit_pending_ || return_pending_)) start_pending();
    if (!moving_) {
      if (!may_depart()) {
        if (!waiting_traced_ && !at_provider_) {
          waiting_traced_ = true;
          trace(wire::TraceEvent::kWaitBegin, 0, false, 0, false, 0,
                outstanding_.active ? kWaitReplies : kWaitElection);
        }
        return;
      }
      // The end of a transfer walk: cross the bridge into the other product (Algorithm 4).
      if (transfer_ != Transfer::kNone && !on_detour_ && index_ == plan_.gamma()) {
        moving_ = true;
        bridging_ = true;
        travelled_ = 0.0;
        edge_time_ = static_cast<double>(bridge_weight_) / speed_;
        if (waiting_traced_) {
          waiting_traced_ = false;
          trace(wire::TraceEvent::kWaitEnd);
        }
        trace(wire::TraceEvent::kDepart, bridge_region_, true);
      } else if (!on_detour_ && !detour_pending_ && index_ >= plan_.gamma() &&
                 plan_.suffix_cost() <= 0.0) {
        // A plan whose suffix costs nothing is a waiting cycle: once in it, the agent stays.
        return;
      } else {
        std::uint32_t idx = 0;
        planner::StateId next = 0;
        float w = 0.0f;
        if (!next_position(idx, next, w)) return;
        moving_ = true;
        travelled_ = 0.0;
        edge_time_ = static_cast<double>(w) / speed_;
        if (waiting_traced_) {
          waiting_traced_ = false;
          trace(wire::TraceEvent::kWaitEnd);
        }
        trace(wire::TraceEvent::kDepart, static_cast<std::uint16_t>(region_global(next)), true,
              next, true);
      }
    }
    const double need = edge_time_ - travelled_;
    if (need > budget + kEps) {
      travelled_ += budget;
      return;
    }
    budget -= need > 0.0 ? need : 0.0;
    moving_ = false;
    travelled_ = 0.0;
    arrive();
  }
}

void AgentCore::arrive() {
  if (bridging_) {
    cross_bridge_arrived();
    return;
  }
  if (on_detour_) {
    ++index_;
    if (detour_swap_) {  // elected on the way back: the new detour starts here
      detour_swap_ = false;
      fail(detour_.copy_from(pending_detour_));
      index_ = 0;
      detour_via_ = pending_via_;
    } else if (index_ + 1 >= detour_.size()) {  // back on the plan
      on_detour_ = false;
      index_ = detour_resume_;
      detour_.clear();
    }
  } else {
    index_ = plan_.next(index_);
    if (detour_pending_) {
      detour_pending_ = false;
      on_detour_ = true;
      index_ = 0;
    }
  }
  trace_arrival();
  if (on_detour_ && index_ == detour_via_ && !served_.empty() && !at_provider_)
    arrive_at_provider();
  if (outstanding_.active && !on_detour_) {
    if (!outstanding_.inside && index_ == outstanding_.index) {
      outstanding_.inside = true;
    } else if (outstanding_.inside) {
      // Left the coupled region: Confirm to every helper (Algorithm 3, lines 15–16).
      wire::Confirm c;
      c.requester = team_.self;
      c.request_id = outstanding_.id;
      c.propositions = outstanding_.chi;
      for (std::uint8_t p = 0; p < kMaxPropositions; ++p)
        if ((outstanding_.chi >> p) & 1u) {
          bool dup = false;
          for (std::uint16_t h : c.helpers) dup = dup || h == outstanding_.helper[p];
          if (!dup) fail(c.helpers.push_back(outstanding_.helper[p]));
        }
      for (std::uint16_t h = 0; h < team_.agent_count; ++h) {
        if (!outstanding_.extra.test(h)) continue;
        bool dup = false;
        for (std::uint16_t x : c.helpers) dup = dup || x == h;
        if (!dup && !c.helpers.full()) fail(c.helpers.push_back(h));
      }
      for (std::uint16_t h : c.helpers) {
        send(h, c);
        ++stats_.sent_confirm;
      }
      trace(wire::TraceEvent::kConfirmSent, 0, false, outstanding_.id, true, outstanding_.chi);
      outstanding_.active = false;
      set_mode(base_mode());
    }
  }
  if (replan_pending_) {
    replan_pending_ = false;
    fail(resume_own_task(resume_leaving_, resume_failure_));
  }
}

void AgentCore::look_ahead() {
  if (broken_ || on_detour_ || detour_pending_ || !served_.empty() || bridging_ || replan_pending_)
    return;
  if (outstanding_.active) {
    if ((outstanding_.replied & outstanding_.chi) != outstanding_.chi &&
        now_ - outstanding_.sent_at >= team_.ultimate_time - kEps)
      send_request(true);
    return;
  }
  // Algorithm 2: the first state with req ≠ ∅ within T_H.
  auto h = planner::plan_horizon(plan_, {index_, speed_, team_.horizon});
  if (!h.ok() || !h->request) return;
  const planner::RequestPoint& rp = *h->request;
  outstanding_ = {};
  outstanding_.active = true;
  outstanding_.id = next_request_id_++;
  outstanding_.index = rp.index;
  outstanding_.chi = model_.requirements[rp.requirement];
  double te = rp.wait_time - (moving_ ? travelled_ : 0.0);
  outstanding_.sent_at = now_;
  first_sent_at_ = now_;
  // Already standing in the coupled region (a plan made there after a repair or a restart): the
  // stay has begun, and leaving it is the crossing to confirm.
  outstanding_.inside = rp.index == index_ && !moving_ && !on_detour_;
  te_ = te > 0.0 ? te : 0.0;
  send_request(false);
}

void AgentCore::send_request(bool resend) {
  const PropSet missing = outstanding_.chi & ~outstanding_.replied;
  const planner::StateId c = plan_.state(outstanding_.index);
  wire::Request r;
  r.request_id = outstanding_.id;
  r.requester = team_.self;
  r.chi = resend ? missing : outstanding_.chi;
  r.region = static_cast<std::uint16_t>(region_global(c));
  r.buchi_state = model_.state_q[c];
  r.product_state = c;
  const double elapsed = now_ - first_sent_at_;
  const double te = resend ? (te_ > elapsed ? te_ - elapsed : 0.0) : te_;
  r.t_e_ms = to_ms(te);
  if (resend) {
    if (outstanding_.resends < 0xFF) ++outstanding_.resends;
    outstanding_.sent_at = now_;
  }
  r.resend_count = outstanding_.resends;
  for (std::uint16_t a = 0; a < team_.agent_count; ++a) {
    if (a == team_.self) continue;
    bool provider = false;
    for (std::uint8_t p = 0; p < kMaxPropositions && !provider; ++p)
      provider = ((r.chi >> p) & 1u) && is_candidate(a, p);
    if (!provider) continue;
    send(a, r);
    if (resend)
      ++stats_.resent_request;
    else
      ++stats_.sent_request;
  }
  trace(resend ? wire::TraceEvent::kRequestResent : wire::TraceEvent::kRequestSent, 0, false,
        outstanding_.id, true, r.chi, static_cast<std::int32_t>(r.t_e_ms));
  set_mode(AgentMode::kRequesting);
}

}  // namespace couplet::firmware
