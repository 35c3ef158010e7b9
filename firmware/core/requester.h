// The requester role (Algorithm 2, docs/design.md §3.9): this agent's own request for the next
// couple-edge within its horizon — who replied for which proposition, when to send it again,
// and whom to confirm when it leaves the coupled region.
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>

#include "firmware/core/team.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

struct Outstanding {  // this agent's own request (one at a time)
  bool active = false;
  std::uint32_t id = 0;
  std::uint32_t index = 0;  // plan index c of the state carrying req
  PropSet chi = 0;
  PropSet replied = 0;
  std::uint16_t helper[kMaxPropositions] = {};
  double sent_at = 0.0;
  std::uint8_t resends = 0;       // saturates: a re-send never reads as a first send
  bool inside = false;            // arrived at c: in the coupled region
  std::bitset<kMaxAgents> extra;  // helpers that arrived late, while inside: confirmed too
};

// What a Reply for this agent means to its request.
enum class ReplyVerdict : std::uint8_t {
  kAccepted,   // the first helper for one of its propositions
  kDuplicate,  // the same helper for the same proposition again
  kRelease,    // a helper it no longer needs: confirm it now so it unlocks
  kLater,      // a late helper while inside the coupled region: confirmed with the crossing
  kIgnored,    // not about its current request
};

class Requester {
 public:
  // Forgets the request (ids keep counting).
  void reset();
  // Request ids start at `first` (a restarted agent starts a range its previous life never used).
  void restart_ids(std::uint32_t first) { next_id_ = first; }

  [[nodiscard]] const Outstanding& outstanding() const { return out_; }
  // The id the next request gets: every id this agent has used is below it.
  [[nodiscard]] std::uint32_t next_id() const { return next_id_; }
  [[nodiscard]] bool active() const { return out_.active; }
  [[nodiscard]] bool inside() const { return out_.inside; }
  [[nodiscard]] PropSet missing() const { return out_.chi & ~out_.replied; }
  // The plan index whose request has every proposition replied (it may cross there).
  [[nodiscard]] std::optional<std::uint32_t> covered_index() const;
  // Replies are missing and the last send is T_u old.
  [[nodiscard]] bool resend_due(double now, double ultimate_time) const;

  // A new request for plan index `index` asking for `chi`, the agent waiting there in `te`
  // seconds; `inside` when it already stands in the coupled region.
  void open(std::uint32_t index, PropSet chi, double te, bool inside, double now);
  // The Request to send now: a re-send asks only for the missing propositions, with T_e counted
  // down since the first send. `c` is the plan state carrying req, in `model`.
  [[nodiscard]] wire::Request message(bool resend, double now, std::uint16_t self,
                                      const ModelView& model, planner::StateId c);
  // A Reply addressed to this agent from a live helper, proposition < kMaxPropositions.
  [[nodiscard]] ReplyVerdict on_reply(const wire::Reply& r);
  // `failed` failed: the propositions it held are open again. True when the request is still
  // outside its coupled region (a re-send may then be needed).
  [[nodiscard]] bool forget_helper(std::uint16_t failed);
  // An arrival at plan index `index`: true when it just left the coupled region.
  [[nodiscard]] bool arrive(std::uint32_t index);
  // The Confirm for the crossing (Algorithm 3, lines 15–16): each helper once, the late ones too.
  // `st` keeps kCapacityExceeded when a helper did not fit.
  [[nodiscard]] wire::Confirm crossing_confirm(std::uint16_t self, std::uint16_t agent_count,
                                               Status& st) const;
  void finish() { out_.active = false; }
  // The plan was made anew while inside the coupled region: the stay is at `index` now.
  void rebase(std::uint32_t index) { out_.index = index; }

 private:
  Outstanding out_{};
  double te_ = 0.0;  // T_e of the outstanding request when it was first sent
  double first_sent_at_ = 0.0;
  std::uint32_t next_id_ = 1;
};

}  // namespace couplet::firmware
