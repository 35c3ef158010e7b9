#include "firmware/core/requester.h"

namespace couplet::firmware {

void Requester::reset() {
  out_ = {};
  first_sent_at_ = 0.0;
}

std::optional<std::uint32_t> Requester::covered_index() const {
  if (!out_.active || (out_.replied & out_.chi) != out_.chi) return std::nullopt;
  return out_.index;
}

bool Requester::resend_due(double now, double ultimate_time) const {
  return (out_.replied & out_.chi) != out_.chi && now - out_.sent_at >= ultimate_time - kEps;
}

void Requester::open(std::uint32_t index, PropSet chi, double te, bool inside, double now) {
  out_ = {};
  out_.active = true;
  out_.id = next_id_++;
  out_.index = index;
  out_.chi = chi;
  out_.sent_at = now;
  out_.inside = inside;
  first_sent_at_ = now;
  te_ = te > 0.0 ? te : 0.0;
}

wire::Request Requester::message(bool resend, double now, std::uint16_t self,
                                 const ModelView& model, planner::StateId c) {
  wire::Request r;
  r.request_id = out_.id;
  r.requester = self;
  r.chi = resend ? missing() : out_.chi;
  r.region = model.region_global[model.state_region[c]];
  r.buchi_state = model.state_q[c];
  r.product_state = c;
  const double elapsed = now - first_sent_at_;
  const double te = resend ? (te_ > elapsed ? te_ - elapsed : 0.0) : te_;
  r.t_e_ms = to_ms(te);
  if (resend) {
    if (out_.resends < 0xFF) ++out_.resends;
    out_.sent_at = now;
  }
  r.resend_count = out_.resends;
  return r;
}

ReplyVerdict Requester::on_reply(const wire::Reply& r) {
  const PropSet bit = PropSet{1} << r.proposition;
  const bool current = out_.active && r.request_id == out_.id;
  const bool taken = (out_.replied & bit) != 0;
  if (!current || (out_.chi & bit) == 0 || (taken && out_.helper[r.proposition] != r.helper)) {
    // A helper that arrived for a request already served (or finished) by another one: nothing
    // will confirm it otherwise, so release it now (or with the crossing, if one is under way).
    if (current && out_.inside) {
      out_.extra.set(r.helper);
      return ReplyVerdict::kLater;
    }
    return !current || taken ? ReplyVerdict::kRelease : ReplyVerdict::kIgnored;
  }
  if (taken) return ReplyVerdict::kDuplicate;
  out_.replied |= bit;
  out_.helper[r.proposition] = r.helper;
  return ReplyVerdict::kAccepted;
}

bool Requester::forget_helper(std::uint16_t failed) {
  if (!out_.active || out_.inside) return false;
  for (std::uint8_t q = 0; q < kMaxPropositions; ++q) {
    const PropSet bit = PropSet{1} << q;
    if ((out_.replied & bit) && out_.helper[q] == failed) out_.replied &= ~bit;
  }
  return true;
}

bool Requester::arrive(std::uint32_t index) {
  if (!out_.active) return false;
  if (!out_.inside && index == out_.index) {
    out_.inside = true;
    return false;
  }
  return out_.inside;
}

wire::Confirm Requester::crossing_confirm(std::uint16_t self, std::uint16_t agent_count,
                                          Status& st) const {
  wire::Confirm c;
  c.requester = self;
  c.request_id = out_.id;
  c.propositions = out_.chi;
  const auto listed = [&](std::uint16_t h) {
    for (std::uint16_t x : c.helpers)
      if (x == h) return true;
    return false;
  };
  for (std::uint8_t p = 0; p < kMaxPropositions; ++p)
    if (((out_.chi >> p) & 1u) && !listed(out_.helper[p])) {
      const Status pushed = c.helpers.push_back(out_.helper[p]);
      if (pushed != Status::kOk) st = pushed;
    }
  for (std::uint16_t h = 0; h < agent_count; ++h)
    if (out_.extra.test(h) && !listed(h) && !c.helpers.full()) {
      const Status pushed = c.helpers.push_back(h);
      if (pushed != Status::kOk) st = pushed;
    }
  return c;
}

}  // namespace couplet::firmware
