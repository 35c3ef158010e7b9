// Failures and task inheritance (paper Sec. VI, Algorithm 4; docs/design.md §3.10): the inheritance
// elections one agent keeps, the walk to a bridge into another group's product and back, and
// what a break, a repair or a restart leaves to do. The AgentCore members that act on these
// live in failover.cpp.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>

#include "firmware/core/team.h"
#include "shared/core/fixed_vector.h"
#include "shared/image/reader.h"
#include "shared/planner/path.h"

namespace couplet::firmware {

// The id of the failure of `agent` declared at `tick` (every agent derives the same one).
[[nodiscard]] inline std::uint32_t failure_id_of(std::uint32_t tick, std::uint16_t agent) {
  return (tick << 8) | (agent & 0xFFu);
}
// Index of `props` in the model's requirement table, or kNoRequirement when it has none.
[[nodiscard]] std::uint8_t requirement_index(const ModelView& m, PropSet props);
// Marks the states at[0..n) (all at local region r of `m`, the product of `img`) that enter the
// task afresh there: their Büchi state is one automaton step from the initial one on r's label,
// as a bridge enters a task. Returns whether any is.
[[nodiscard]] bool mark_entries(const image::ImageView& img, const ModelView& m, std::uint32_t r,
                                const planner::StateId* at, std::uint32_t n, bool* out);
[[nodiscard]] wire::Mode wire_mode_of(AgentMode m);

struct FailoverElection {  // one inheritance election (Sec. VI)
  std::uint32_t failure_id = 0;
  std::uint16_t failed = 0;
  std::uint16_t task = 0;  // owner of the orphaned task
  std::uint8_t group = 0;  // the task's group
  std::bitset<kMaxAgents> candidates;
  std::bitset<kMaxAgents> bids_from;
  std::array<std::int32_t, kMaxAgents> costs{};
  std::int32_t best_cost = 0;
  std::uint16_t best = 0;
  bool any_bid = false;
  bool decided = false;
  bool closed = false;  // the owner returned, or another failure took over
  double opened_at = 0.0;
  double decided_at = 0.0;

  // Takes an Inherit bid from a candidate (once each).
  void record(const wire::Inherit& b);
  // The minimum bid among the candidates that bid and are still `live` (ties: the lower id).
  // True when it is a real bid (not a decline).
  template <class Live>
  [[nodiscard]] bool pick(std::uint16_t agent_count, Live&& live) {
    any_bid = false;
    for (std::uint16_t x = 0; x < agent_count; ++x) {
      if (!candidates.test(x) || !bids_from.test(x) || !live(x)) continue;
      if (!any_bid || costs[x] < best_cost) {
        any_bid = true;
        best_cost = costs[x];
        best = x;
      }
    }
    return any_bid && best_cost != kDecline;
  }
};

class FailoverTable {
 public:
  // Without every bid, an inheritance election goes ahead this many ticks after the Warning.
  static constexpr double kTimeoutTicks = 4.0;

  [[nodiscard]] FailoverElection* begin() { return elections_.begin(); }
  [[nodiscard]] FailoverElection* end() { return elections_.end(); }
  [[nodiscard]] const FailoverElection* begin() const { return elections_.begin(); }
  [[nodiscard]] const FailoverElection* end() const { return elections_.end(); }
  // In failure order, so every agent (whatever its table's order) assigns the same winners.
  void sort();
  // The open election for `failure_id`, or nullptr.
  [[nodiscard]] FailoverElection* find_open(std::uint32_t failure_id);
  // Adds `f`. A full table forgets the oldest closed election; failing that, the oldest decided
  // one that `held(task)` and is not `pending(failure_id)`. kCapacityExceeded when none may go.
  template <class Held, class Pending>
  [[nodiscard]] Status add(const FailoverElection& f, Held&& held, Pending&& pending) {
    if (elections_.full()) {
      std::size_t drop = elections_.size();
      for (int pass = 0; pass < 2 && drop == elections_.size(); ++pass)
        for (std::size_t i = 0; i < elections_.size(); ++i) {
          const FailoverElection& x = elections_[i];
          const bool ok =
              pass == 0 ? x.closed : x.decided && held(x.task) && !pending(x.failure_id);
          if (ok && (drop == elections_.size() || x.failure_id < elections_[drop].failure_id))
            drop = i;
        }
      if (drop < elections_.size()) elections_.swap_remove(drop);
    }
    return elections_.push_back(f);
  }
  [[nodiscard]] FailoverElection& back() { return elections_.back(); }
  // Whether an election for `failure_id` is in the table (open, decided or closed).
  [[nodiscard]] bool known(std::uint32_t failure_id) const;
  // An Inherit bid for a failure whose Warning has not come yet (its link was faster): kept for
  // the election the Warning opens. kCapacityExceeded when kMaxAgents bids wait already.
  [[nodiscard]] Status keep_early(const wire::Inherit& b);
  // Records into `f` the bids kept for its failure, and forgets them.
  void take_early(FailoverElection& f);
  void clear() {
    elections_.clear();
    early_.clear();
  }

 private:
  FixedVector<FailoverElection, kMaxFailovers> elections_;
  FixedVector<wire::Inherit, kMaxAgents> early_;
};

enum class Transfer : std::uint8_t { kNone, kInherit, kReturn };

// A walk over a bridge into another product (an inheritance, or the way back).
struct Bridge {
  Transfer transfer = Transfer::kNone;  // walking to a bridge
  bool crossing = false;                // on the bridge edge
  planner::StateId to = 0;              // target state, in the target model
  float weight = 0.0f;
  std::uint8_t group = 0;
  std::uint16_t task = 0;
  RegionId region = 0;  // global region of the target
};

// Failures of this agent itself and the host's control requests.
struct Health {
  bool broken = false;
  bool break_requested = false;
  bool repair_requested = false;
  bool announce_restart = false;
  bool restarted = false;
  std::uint32_t failure_id = 0;
};

// Work that waits until the agent is free and standing.
struct Pending {
  bool inherit = false;  // won an election; starts once free and standing
  std::uint32_t failure = 0;
  bool give_back = false;            // the owner of the held task is back
  bool replan = false;               // repaired mid-edge: replan on arrival
  std::uint16_t leaving = kNoAgent;  // resume_own_task's arguments for that replan
  std::uint32_t leaving_failure = 0;
  // Repaired on an edge into a coupled region: it stops short of the region until its new
  // request is covered (docs/failures.md, Repair and return).
  bool entry = false;
};

}  // namespace couplet::firmware
