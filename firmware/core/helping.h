// The helper role (Algorithm 3): the requests a locked helper serves at one providing region,
// since when it serves there, and what it offers the next request for the same proposition.
#pragma once

#include <cstdint>

#include "firmware/core/team.h"
#include "shared/core/fixed_vector.h"

namespace couplet::firmware {

struct Served {
  std::uint16_t requester = 0;
  std::uint32_t request_id = 0;
  std::uint8_t prop = 0;
  bool replied = false;
};

// What a helper offers a request before any detour is priced.
enum class Offer : std::uint8_t {
  kServing,  // it serves (or just served) this proposition where it stands: bid "already serving"
  kRefuse,   // it serves something else, or its turn at the providing region is over
  kPrice,    // it serves nothing: price a detour
};

class Helping {
 public:
  void clear() {
    served_.clear();
    at_provider_ = false;
  }
  [[nodiscard]] bool empty() const { return served_.empty(); }
  [[nodiscard]] bool full() const { return served_.full(); }
  [[nodiscard]] std::size_t size() const { return served_.size(); }
  [[nodiscard]] bool serves(std::uint16_t requester) const;
  [[nodiscard]] bool serves(std::uint16_t requester, std::uint32_t id) const;
  [[nodiscard]] bool serves(std::uint16_t requester, std::uint32_t id, std::uint8_t prop) const;
  [[nodiscard]] std::uint8_t prop() const { return prop_; }
  [[nodiscard]] bool at_provider() const { return at_provider_; }
  void set_at_provider(bool at) { at_provider_ = at; }

  // Takes one more request to serve (kCapacityExceeded when kMaxServed are served).
  [[nodiscard]] Status add(std::uint16_t requester, std::uint32_t id, std::uint8_t prop);
  // A new run of service for `prop` begins at `now` (a detour to its providing region).
  void begin_run(std::uint8_t prop, double now) {
    prop_ = prop;
    since_ = now;
  }
  // Sec. V-B reuses a locked helper for overlapping requests; a queue of requesters would then
  // keep it locked for good and starve its own task. After T_u of continuous service it lets
  // another candidate take the next request (it still keeps those it serves).
  [[nodiscard]] Offer offer(std::uint16_t requester, std::uint32_t id, std::uint8_t prop,
                            double now, double ultimate_time, bool standing_at_provider) const;
  // The served requests not replied yet, marked replied; `reply(s)` runs for each.
  template <class Reply>
  void reply_all(Reply&& reply) {
    for (Served& s : served_)
      if (!s.replied) {
        s.replied = true;
        reply(s);
      }
  }
  void mark_last_replied() { served_.back().replied = true; }
  // Forgets the served entries of (requester, id); false when there were none.
  [[nodiscard]] bool confirm(std::uint16_t requester, std::uint32_t id);
  // Forgets the served entries of a failed requester; false when there were none.
  [[nodiscard]] bool drop_requester(std::uint16_t requester);

 private:
  template <class Match>
  bool remove_if(Match&& match) {
    bool any = false;
    for (std::size_t i = 0; i < served_.size();) {
      if (match(served_[i])) {
        served_.swap_remove(i);
        any = true;
      } else {
        ++i;
      }
    }
    return any;
  }

  FixedVector<Served, kMaxServed> served_;
  std::uint8_t prop_ = 0;
  double since_ = 0.0;  // start of the current run of service at one providing region
  bool at_provider_ = false;
};

}  // namespace couplet::firmware
