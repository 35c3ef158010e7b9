#include "firmware/core/helping.h"

namespace couplet::firmware {

bool Helping::serves(std::uint16_t requester) const {
  for (const Served& s : served_)
    if (s.requester == requester) return true;
  return false;
}

bool Helping::serves(std::uint16_t requester, std::uint32_t id) const {
  for (const Served& s : served_)
    if (s.requester == requester && s.request_id == id) return true;
  return false;
}

bool Helping::serves(std::uint16_t requester, std::uint32_t id, std::uint8_t prop) const {
  for (const Served& s : served_)
    if (s.requester == requester && s.request_id == id && s.prop == prop) return true;
  return false;
}

Status Helping::add(std::uint16_t requester, std::uint32_t id, std::uint8_t prop) {
  return served_.push_back({requester, id, prop, false});
}

Offer Helping::offer(std::uint16_t requester, std::uint32_t id, std::uint8_t prop, double now,
                     double ultimate_time, bool standing_at_provider) const {
  const bool fresh = now - since_ < ultimate_time - kEps;
  if (!served_.empty())
    return prop_ == prop && (fresh || serves(requester, id)) ? Offer::kServing : Offer::kRefuse;
  // Just unlocked and still standing where it provided this proposition: serve again at once
  // (Sec. V-B, a request overlapping the one just confirmed).
  if (standing_at_provider && prop_ == prop && fresh) return Offer::kServing;
  return Offer::kPrice;
}

bool Helping::confirm(std::uint16_t requester, std::uint32_t id) {
  return remove_if([&](const Served& s) { return s.requester == requester && s.request_id == id; });
}

bool Helping::drop_requester(std::uint16_t requester) {
  return remove_if([&](const Served& s) { return s.requester == requester; });
}

}  // namespace couplet::firmware
