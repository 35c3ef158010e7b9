// Elections among the candidates of a request (Sec. V-B): one per (requester, request,
// proposition), decided by every candidate alike from the same bids. A helper already serving the
// proposition wins first, then the lower balanced cost (Eq. 1), then the lower agent id.
#pragma once

#include <bitset>
#include <cstdint>

#include "firmware/core/team.h"
#include "shared/core/fixed_vector.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

struct Election {
  std::uint16_t requester = 0;
  std::uint32_t request_id = 0;
  std::uint8_t prop = 0;
  bool have_request = false;  // a bid may arrive before the request
  bool decided = false;
  bool have_winner = false;
  std::uint16_t winner = 0;
  std::bitset<kMaxAgents> candidates;
  std::bitset<kMaxAgents> bids_from;
  std::int32_t best_cost = 0;
  std::uint16_t best_bidder = 0;
  bool best_serving = false;
  bool any_bid = false;
  bool bid_sent = false;
  bool my_real_bid = false;  // this agent offered a detour (not a decline, not serving)
  bool my_serving = false;   // this agent bid as already serving
  double t_e = 0.0;          // requester's T_e as of now (seconds)
  double decided_at = 0.0;
  double opened_at = 0.0;

  // Takes a bid (once per bidder, none after the decision).
  void record(const wire::Bid& b);
  // Starts again from scratch, keeping who asked for what.
  void restart();
};

// Bid order: a helper already serving the proposition first, then the balanced cost, then the
// lower agent id.
[[nodiscard]] bool better_bid(bool serving_a, std::int32_t cost_a, std::uint16_t id_a,
                              bool serving_b, std::int32_t cost_b, std::uint16_t id_b);

class ElectionTable {
 public:
  // Without every bid, an election goes ahead this many ticks after the request.
  static constexpr double kTimeoutTicks = 4.0;

  void clear() { elections_.clear(); }
  [[nodiscard]] Election* find(std::uint16_t requester, std::uint32_t id, std::uint8_t prop);
  // A new election, making room by forgetting the oldest decided one; nullptr when every entry
  // is still undecided.
  [[nodiscard]] Election* open(std::uint16_t requester, std::uint32_t id, std::uint8_t prop);
  // A bid for (requester, request, proposition): taken by its election, opened for it when
  // `may_open` (this agent is a candidate; the request may come later). False when ignored.
  [[nodiscard]] bool on_bid(const wire::Bid& b, bool may_open);
  // Decides every election whose candidates have all bid, or whose timeout (`timeout` seconds)
  // has passed, in table order; `won(e)` runs for each one `self` won.
  template <class Won>
  void decide(double now, double timeout, std::uint16_t self, Won&& won) {
    for (Election& e : elections_) {
      if (e.decided || !e.have_request) continue;
      // All candidates' bids are in (lockstep: the tick after the request), or a candidate
      // stayed silent past the bound and the election goes ahead without it.
      const bool complete = (e.bids_from & e.candidates) == e.candidates;
      if (!complete && now - e.opened_at < timeout - kEps) continue;
      e.decided = true;
      e.decided_at = now;
      e.have_winner = e.any_bid && (e.best_serving || e.best_cost != kDecline);
      e.winner = e.best_bidder;
      if (e.have_winner && e.winner == self) won(e);
    }
  }
  // Forgets elections decided more than `age` seconds ago (a re-sent request then opens a fresh
  // one).
  void forget_decided(double now, double age);
  // Forgets every election of `requester`.
  void drop_requester(std::uint16_t requester);
  // This agent has offered a detour for another proposition in an undecided election.
  [[nodiscard]] bool offered_detour_besides(const Election& e) const;
  // This agent bid "already serving" in an undecided election (it waits for it where it is).
  [[nodiscard]] bool awaiting_serving_decision() const;

  [[nodiscard]] Election* begin() { return elections_.begin(); }
  [[nodiscard]] Election* end() { return elections_.end(); }
  [[nodiscard]] std::size_t size() const { return elections_.size(); }
  [[nodiscard]] Election& operator[](std::size_t i) { return elections_[i]; }
  void remove(std::size_t i) { elections_.swap_remove(i); }

 private:
  [[nodiscard]] bool evict_decided();
  FixedVector<Election, kMaxElections> elections_;
};

}  // namespace couplet::firmware
