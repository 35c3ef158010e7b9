#include "firmware/core/motion.h"

#include "shared/core/fixed_vector.h"
#include "shared/planner/horizon.h"

namespace couplet::firmware {

void Motion::reset() {
  restart_walk();
  moving_ = false;
  travelled_ = edge_time_ = 0.0;
}

void Motion::restart_walk() {
  detour_.clear();
  on_detour_ = detour_pending_ = detour_swap_ = false;
  index_ = 0;
}

Status Motion::stand_at(planner::StateId s) {
  const std::uint8_t none = planner::kNoRequirement;
  const float zero = 0.0f;
  return plan_.assign(std::span<const planner::StateId>(&s, 1),
                      std::span<const std::uint8_t>(&none, 1), std::span<const float>(&zero, 1), 0);
}

planner::StateId Motion::current_state() const {
  return on_detour_ ? detour_.state(index_) : plan_.state(index_);
}

bool Motion::next_position(std::uint32_t& index, planner::StateId& next, float& w) const {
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

Status Motion::price_detour(const ModelView& model, const planner::PlannerWorkspace& ws,
                            std::uint8_t prop, PricedDetour& out) {
  FixedVector<std::uint32_t, kMaxRegions> providing;
  for (std::uint32_t r = 0; r < model.region_labels.size(); ++r)
    if ((model.region_labels[r] >> prop) & 1u) COUPLET_TRY(providing.push_back(r));
  if (providing.empty()) return Status::kNotFound;
  planner::DetourQuery q{0, 0, model.state_region, providing.span()};
  out.offset = 0.0;
  if (on_detour_) {
    // On the way back from a help: R− is the rest of that way, R+ a new detour from the next
    // node to the same plan state.
    std::uint32_t from = index_;
    if (moving_) {
      from = index_ + 1;
      out.offset = edge_time_ - travelled_;
    }
    if (from >= detour_.size()) return Status::kOutOfRange;
    out.cost_minus = 0.0;
    for (std::uint32_t k = from; k + 1 < detour_.size(); ++k)
      out.cost_minus += static_cast<double>(detour_.weight(k));
    out.target_index = detour_resume_;
    q.from = detour_.state(from);
  } else {
    std::uint32_t from_index = index_;
    if (moving_) {
      from_index = plan_.next(index_);
      out.offset = edge_time_ - travelled_;
    }
    // R−: the plan from here to its next accepting state.
    out.target_index = from_index;
    for (std::uint32_t k = 0; k < plan_.size(); ++k) {
      if (model.accepting[plan_.state(out.target_index)]) break;
      out.target_index = plan_.next(out.target_index);
    }
    auto walk = planner::plan_walk_cost(plan_, from_index, out.target_index);
    if (!walk.ok()) return walk.status();
    out.cost_minus = *walk;
    q.from = plan_.state(from_index);
  }
  q.to = plan_.state(out.target_index);
  auto d = planner::find_detour(model.graph, model.reverse, q, ws, candidate_);
  if (!d.ok()) return d.status();
  out.detour = *d;
  return Status::kOk;
}

Status Motion::adopt_detour(const PricedDetour& priced) {
  const bool swap = on_detour_ && moving_;
  COUPLET_TRY(swap ? pending_detour_.copy_from(candidate_) : detour_.copy_from(candidate_));
  if (swap) {
    // The new detour starts at the node this edge leads to: switch to it on arrival.
    detour_swap_ = true;
    pending_via_ = priced.detour.via_index;
  } else {
    detour_via_ = priced.detour.via_index;
  }
  detour_resume_ = priced.target_index;
  return Status::kOk;
}

bool Motion::join_detour() {
  if (detour_swap_) return false;
  if (moving_) {
    detour_pending_ = true;  // the detour starts at the state this edge leads to
    return false;
  }
  on_detour_ = true;
  index_ = 0;
  return detour_via_ == 0;
}

void Motion::depart(double seconds) {
  moving_ = true;
  travelled_ = 0.0;
  edge_time_ = seconds;
}

bool Motion::travel(double& budget) {
  const double need = edge_time_ - travelled_;
  if (need > budget + kEps) {
    travelled_ += budget;
    return false;
  }
  budget -= need > 0.0 ? need : 0.0;
  moving_ = false;
  travelled_ = 0.0;
  return true;
}

Status Motion::advance() {
  if (!on_detour_) {
    index_ = plan_.next(index_);
    if (detour_pending_) {
      detour_pending_ = false;
      on_detour_ = true;
      index_ = 0;
    }
    return Status::kOk;
  }
  ++index_;
  if (detour_swap_) {  // elected on the way back: the new detour starts here
    detour_swap_ = false;
    const Status st = detour_.copy_from(pending_detour_);
    index_ = 0;
    detour_via_ = pending_via_;
    return st;
  }
  if (index_ + 1 >= detour_.size()) {  // back on the plan
    on_detour_ = false;
    index_ = detour_resume_;
    detour_.clear();
  }
  return Status::kOk;
}

bool Motion::begin_wait() {
  if (waiting_) return false;
  waiting_ = true;
  return true;
}

bool Motion::end_wait() {
  if (!waiting_) return false;
  waiting_ = false;
  return true;
}

bool Motion::may_leave(bool serving, std::optional<std::uint32_t> covered) const {
  if (on_detour_) return !(index_ == detour_via_ && serving);
  if (detour_pending_) return true;
  // Leaving a req state crosses its couple-edge; entering one starts the coupled stay
  // (docs/design.md §3.9: wait at the predecessor until every proposition is replied).
  if (plan_.requirement(index_) != planner::kNoRequirement && covered != index_) return false;
  const std::uint32_t n = plan_.next(index_);
  if (plan_.requirement(n) != planner::kNoRequirement && covered != n) return false;
  return true;
}

}  // namespace couplet::firmware
