#include "firmware/core/effects.h"

namespace couplet::firmware {

namespace {

using E = wire::TraceEvent;

PropSet bit(std::uint8_t prop) {
  return PropSet{1} << prop;
}

std::int32_t kind_value(wire::FailureKind kind) {
  return static_cast<std::int32_t>(kind);
}

}  // namespace

void Effects::bind(std::uint16_t self, const Motion& motion, const ModelView& model,
                   const Liveness& liveness) {
  self_ = self;
  motion_ = &motion;
  model_ = &model;
  liveness_ = &liveness;
}

void Effects::begin_step(double now) {
  now_ = now;
  outbox_.clear();
  traces_.clear();
  forged_traced_ = 0;
}

void Effects::send(std::uint16_t to, const PeerMessage& m) {
  if (liveness_->unreachable(to)) return;
  const Status st = outbox_.push_back({to, m});
  if (st != Status::kOk) ++lost_messages_;
  fail(st, FaultSite::kOutbox);
}

void Effects::send_reply(std::uint16_t requester, std::uint32_t id, std::uint8_t prop,
                         Repeat repeat) {
  send(requester, wire::Reply{self_, requester, id, prop});
  ++stats_.sent_reply;
  if (repeat == Repeat::kNo) emit(E::kReplySent, requester, id, bit(prop));
}

void Effects::fail(Status s, FaultSite site) {
  if (s == Status::kOk) return;
  ++errors_;
  if (fault_) return;
  fault_ = Fault{s, site, to_ms(now_)};
  wire::Trace t = stamp(E::kFault);
  t.other = static_cast<std::uint16_t>(site);
  t.value = static_cast<std::int32_t>(s);
  // The fault is the one event that must reach the host: it takes the last slot when full.
  if (traces_.push_back(t) != Status::kOk) {
    traces_.back() = t;
    ++lost_traces_;
  }
}

wire::Trace Effects::stamp(wire::TraceEvent ev) const {
  wire::Trace t;
  t.time_ms = to_ms(now_);
  t.agent = self_;
  t.event = ev;
  const planner::StateId s = motion_->current_state();
  t.region = model_->region_global[model_->state_region[s]];
  t.product_state = s;
  return t;
}

void Effects::record(const wire::Trace& t) {
  const Status st = traces_.push_back(t);
  if (st != Status::kOk) ++lost_traces_;
  fail(st, FaultSite::kTraces);
}

void Effects::emit(wire::TraceEvent ev, std::optional<std::uint16_t> other,
                   std::optional<std::uint32_t> request, PropSet props, std::int32_t value) {
  wire::Trace t = stamp(ev);
  t.other = other;
  t.request_id = request;
  t.props = props;
  t.value = value;
  record(t);
}

void Effects::trace_boot(BootKind kind, std::uint8_t group) {
  emit(E::kBoot, {}, {}, group, static_cast<std::int32_t>(kind));
}

void Effects::trace_plan(const planner::Plan& plan) {
  emit(E::kPlan, {}, plan.gamma(), 0, static_cast<std::int32_t>(plan.size()));
}

void Effects::trace_arrive(bool accepting) {
  const wire::Arrival a = accepting ? wire::Arrival::kAccepting : wire::Arrival::kOrdinary;
  emit(E::kArrive, {}, {}, 0, static_cast<std::int32_t>(a));
}

void Effects::trace_accept() {
  emit(E::kAccept, {}, {});
}

void Effects::trace_depart(RegionId region, std::optional<planner::StateId> next) {
  // `other` is an agent field on the wire (< kMaxAgents): a region id it cannot hold is left out
  // rather than cut, and the host reads the region from `next`.
  std::optional<std::uint16_t> to;
  if (region < kMaxAgents) to = static_cast<std::uint16_t>(region);
  emit(E::kDepart, to, next);
}

void Effects::trace_request(bool resend, std::uint32_t id, PropSet chi, std::uint32_t te_ms) {
  emit(resend ? E::kRequestResent : E::kRequestSent, {}, id, chi, static_cast<std::int32_t>(te_ms));
}

void Effects::trace_bid(std::uint16_t requester, std::uint32_t id, std::uint8_t prop,
                        std::int32_t cost) {
  emit(E::kBidSent, requester, id, bit(prop), cost);
}

void Effects::trace_elected(std::uint16_t requester, std::uint32_t id, std::uint8_t prop,
                            std::int32_t cost) {
  emit(E::kElected, requester, id, bit(prop), cost);
}

void Effects::trace_reply_received(std::uint16_t helper, std::uint32_t id, std::uint8_t prop) {
  emit(E::kReplyReceived, helper, id, bit(prop));
}

void Effects::trace_wait_begin(WaitReason reason) {
  emit(E::kWaitBegin, {}, {}, 0, static_cast<std::int32_t>(reason));
}

void Effects::trace_wait_end() {
  emit(E::kWaitEnd, {}, {});
}

void Effects::trace_confirm_sent(std::uint32_t id, PropSet chi) {
  emit(E::kConfirmSent, {}, id, chi);
}

void Effects::trace_confirm_received(std::uint16_t requester, std::uint32_t id, PropSet props) {
  emit(E::kConfirmReceived, requester, id, props);
}

void Effects::trace_unlock() {
  emit(E::kUnlock, {}, {});
}

void Effects::trace_unlock_failed(std::uint16_t requester) {
  emit(E::kUnlock, requester, {}, 0, static_cast<std::int32_t>(UnlockReason::kRequesterFailed));
}

void Effects::trace_warning_sent(std::uint16_t failed, std::uint32_t failure,
                                 wire::FailureKind kind) {
  emit(E::kWarningSent, failed, failure, 0, kind_value(kind));
}

void Effects::trace_warning_received(std::uint16_t failed, std::uint32_t failure,
                                     wire::FailureKind kind) {
  emit(E::kWarningReceived, failed, failure, 0, kind_value(kind));
}

void Effects::trace_inherit_bid(std::uint16_t failed, std::uint32_t failure, std::int32_t cost) {
  emit(E::kInheritBid, failed, failure, 0, cost);
}

void Effects::trace_inherit(std::uint16_t task, std::uint32_t failure, std::uint8_t group,
                            std::int32_t cost) {
  emit(E::kInherit, task, failure, group, cost);
}

void Effects::trace_model(std::uint16_t task, std::uint8_t group) {
  emit(E::kModel, task, {}, group);
}

void Effects::trace_return(std::uint16_t agent, std::uint32_t failure, ReturnRole role) {
  emit(E::kReturn, agent, failure, 0, static_cast<std::int32_t>(role));
}

void Effects::trace_break(std::uint32_t failure) {
  emit(E::kBreak, {}, failure);
}

void Effects::trace_repair(std::uint32_t failure) {
  emit(E::kRepair, {}, failure);
}

void Effects::trace_restart() {
  emit(E::kRepair, {}, 0u, 0, 1);
}

void Effects::trace_mode(AgentMode mode) {
  emit(E::kMode, {}, {}, 0, static_cast<std::int32_t>(mode));
}

void Effects::trace_forged(std::uint16_t sender, std::uint16_t claimed, wire::ForgedReason reason,
                           wire::MessageType type) {
  if (forged_traced_ >= kMaxForgedTraces) return;
  ++forged_traced_;
  emit(E::kForged, claimed, sender, static_cast<PropSet>(reason), static_cast<std::int32_t>(type));
}

}  // namespace couplet::firmware
