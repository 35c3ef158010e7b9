#include "firmware/core/elections.h"

namespace couplet::firmware {

bool better_bid(bool serving_a, std::int32_t cost_a, std::uint16_t id_a, bool serving_b,
                std::int32_t cost_b, std::uint16_t id_b) {
  if (serving_a != serving_b) return serving_a;
  if (cost_a != cost_b) return cost_a < cost_b;
  return id_a < id_b;
}

void Election::record(const wire::Bid& b) {
  if (decided || b.bidder >= kMaxAgents || bids_from.test(b.bidder)) return;
  bids_from.set(b.bidder);
  const bool serving = (b.flags & wire::kBidAlreadyServing) != 0;
  if (!any_bid || better_bid(serving, b.cost, b.bidder, best_serving, best_cost, best_bidder)) {
    any_bid = true;
    best_serving = serving;
    best_cost = b.cost;
    best_bidder = b.bidder;
  }
}

void Election::restart() {
  Election fresh;
  fresh.requester = requester;
  fresh.request_id = request_id;
  fresh.prop = prop;
  *this = fresh;
}

Election* ElectionTable::find(std::uint16_t requester, std::uint32_t id, std::uint8_t prop) {
  for (Election& e : elections_)
    if (e.requester == requester && e.request_id == id && e.prop == prop) return &e;
  return nullptr;
}

Election* ElectionTable::open(std::uint16_t requester, std::uint32_t id, std::uint8_t prop) {
  if (elections_.full() && !evict_decided()) return nullptr;
  Election e;
  e.requester = requester;
  e.request_id = id;
  e.prop = prop;
  if (elections_.push_back(e) != Status::kOk) return nullptr;
  return &elections_.back();
}

bool ElectionTable::on_bid(const wire::Bid& b, bool may_open) {
  Election* e = find(b.requester, b.request_id, b.proposition);
  if (e == nullptr && may_open) e = open(b.requester, b.request_id, b.proposition);
  if (e == nullptr) return false;
  e->record(b);
  return true;
}

// Decided elections are kept only to recognise re-sends; when the table is full the oldest goes
// (a busy door fills the table well within the 4·T_u they would otherwise stay).
bool ElectionTable::evict_decided() {
  std::size_t oldest = elections_.size();
  for (std::size_t i = 0; i < elections_.size(); ++i)
    if (elections_[i].decided &&
        (oldest == elections_.size() || elections_[i].decided_at < elections_[oldest].decided_at))
      oldest = i;
  if (oldest == elections_.size()) return false;
  elections_.swap_remove(oldest);
  return true;
}

void ElectionTable::forget_decided(double now, double age) {
  for (std::size_t i = 0; i < elections_.size();) {
    if (elections_[i].decided && now - elections_[i].decided_at > age)
      elections_.swap_remove(i);
    else
      ++i;
  }
}

void ElectionTable::drop_requester(std::uint16_t requester) {
  for (std::size_t i = 0; i < elections_.size();)
    if (elections_[i].requester == requester)
      elections_.swap_remove(i);
    else
      ++i;
}

bool ElectionTable::offered_detour_besides(const Election& e) const {
  for (const Election& o : elections_)
    if (&o != &e && !o.decided && o.my_real_bid && o.prop != e.prop) return true;
  return false;
}

bool ElectionTable::awaiting_serving_decision() const {
  for (const Election& e : elections_)
    if (!e.decided && e.bid_sent && e.my_serving) return true;
  return false;
}

}  // namespace couplet::firmware
