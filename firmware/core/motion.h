// Where the agent walks (docs/design.md §3.8–3.9): its lasso plan, or a helper's detour R+ back
// into it, and how far along the current edge it is. No messages, no traces: the core orders the
// rest.
#pragma once

#include <cstdint>
#include <optional>

#include "firmware/core/team.h"
#include "shared/core/status.h"
#include "shared/planner/detour.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::firmware {

// A detour priced for a bid or an election (Eq. 1): R+ in Motion::candidate(), R− as its cost.
struct PricedDetour {
  planner::Detour detour;
  double cost_minus = 0.0;         // cost(R−): the way it would have walked
  std::uint32_t target_index = 0;  // plan index R+ leads back to
  double offset = 0.0;             // seconds until it can start it (the rest of the current edge)
};

class Motion {
 public:
  // Stands still at the plan's first state, with no detour.
  void reset();
  // Back to the plan's first state, forgetting any detour (a new plan was installed).
  void restart_walk();
  // A plan of one state with no cost: the agent stands there.
  [[nodiscard]] Status stand_at(planner::StateId s);

  [[nodiscard]] planner::PlanBuffer<>& plan() { return plan_; }
  [[nodiscard]] const planner::Plan& plan() const { return plan_; }
  [[nodiscard]] const planner::Path& detour() const { return detour_; }
  [[nodiscard]] planner::StateId current_state() const;
  // The position after the current one and the weight of the edge to it; false at a detour's
  // end.
  [[nodiscard]] bool next_position(std::uint32_t& index, planner::StateId& next, float& w) const;
  [[nodiscard]] std::uint32_t index() const { return index_; }
  [[nodiscard]] bool moving() const { return moving_; }
  [[nodiscard]] bool on_detour() const { return on_detour_; }
  [[nodiscard]] double travelled() const { return travelled_; }
  [[nodiscard]] double edge_time() const { return edge_time_; }
  // On a detour, at its providing state v (moving on from it or not).
  [[nodiscard]] bool at_via() const { return on_detour_ && index_ == detour_via_; }
  // Standing at v of the last detour (a helper just unlocked there).
  [[nodiscard]] bool standing_at_via() const { return at_via() && !moving_; }
  // Elected for a detour it has not joined yet (at the end of the current edge).
  [[nodiscard]] bool detour_elected() const { return detour_pending_ || detour_swap_; }
  // Walking a detour, or elected for one it has not joined yet.
  [[nodiscard]] bool detour_busy() const { return on_detour_ || detour_elected(); }
  // Elected while moving along the plan: the detour starts at the next state.
  [[nodiscard]] bool joining_detour() const { return detour_pending_; }
  // At the plan's γ off any detour (a transfer walk's bridge starts there).
  [[nodiscard]] bool at_gamma() const { return !on_detour_ && index_ == plan_.gamma(); }
  // In a suffix that costs nothing: a waiting cycle the agent never leaves.
  [[nodiscard]] bool in_waiting_cycle() const {
    return !on_detour_ && !detour_pending_ && index_ >= plan_.gamma() && plan_.suffix_cost() <= 0.0;
  }

  // Prices R+ for `prop` into candidate() and R− from where the agent is (or where its edge
  // leads). kNotFound when no region provides `prop` or no detour exists; others from the
  // planner.
  [[nodiscard]] Status price_detour(const ModelView& model, const planner::PlannerWorkspace& ws,
                                    std::uint8_t prop, PricedDetour& out);
  // Takes candidate() as the detour to walk (elected): now, or from the end of the current edge
  // when walking back from a previous one. kCapacityExceeded when it does not fit.
  [[nodiscard]] Status adopt_detour(const PricedDetour& priced);
  // Steps onto the adopted detour when standing (or marks it for the next arrival when moving).
  // True when the agent stands at its providing state now.
  [[nodiscard]] bool join_detour();

  // Leaving on an edge that takes `seconds`.
  void depart(double seconds);
  // Spends up to `budget` seconds along the edge; true when it arrived (budget keeps the rest).
  [[nodiscard]] bool travel(double& budget);
  // The position after an arrival along the plan or the detour. kCapacityExceeded when the
  // detour elected on the way back does not fit.
  [[nodiscard]] Status advance();
  // The start of a wait (true when it was not waiting yet) and its end (true when it was).
  [[nodiscard]] bool begin_wait();
  [[nodiscard]] bool end_wait();
  // Whether it may leave its state: not while it serves at v, nor across (or into) a couple-edge
  // unless its request is `covered` (every proposition replied) at that plan index.
  [[nodiscard]] bool may_leave(bool serving, std::optional<std::uint32_t> covered) const;

 private:
  planner::PlanBuffer<> plan_;
  planner::PathBuffer<> detour_;          // the detour being walked
  planner::PathBuffer<> candidate_;       // detours priced for bids (never the one being walked)
  planner::PathBuffer<> pending_detour_;  // elected on the way back while moving: next detour
  bool detour_swap_ = false;
  std::uint32_t pending_via_ = 0;
  bool on_detour_ = false;
  bool detour_pending_ = false;      // elected while moving: join the detour on arrival
  std::uint32_t detour_via_ = 0;     // index of v in detour_
  std::uint32_t detour_resume_ = 0;  // plan index the detour leads back to
  std::uint32_t index_ = 0;          // index in plan_ (or detour_ when on_detour_)
  bool moving_ = false;
  double travelled_ = 0.0;  // seconds along the current edge
  double edge_time_ = 0.0;
  bool waiting_ = false;  // a wait has been traced and not ended
};

}  // namespace couplet::firmware
