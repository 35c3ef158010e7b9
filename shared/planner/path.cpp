#include "shared/planner/path.h"

namespace couplet::planner {

double Path::cost() const {
  double c = 0.0;
  for (std::uint32_t i = 0; i < size_; ++i) c += static_cast<double>(weights_[i]);
  return c;
}

Status Path::push_back(StateId s) {
  if (size_ >= states_.size()) return Status::kCapacityExceeded;
  states_[size_] = s;
  weights_[size_] = 0.0f;
  req_[size_] = kNoRequirement;
  ++size_;
  return Status::kOk;
}

Status Path::resize(std::uint32_t n) {
  if (n > states_.size()) return Status::kCapacityExceeded;
  for (std::uint32_t i = size_; i < n; ++i) {
    states_[i] = kNoState;
    weights_[i] = 0.0f;
    req_[i] = kNoRequirement;
  }
  size_ = n;
  return Status::kOk;
}

Status Path::annotate(const GraphView& g) {
  for (std::uint32_t i = 0; i < size_; ++i)
    if (states_[i] >= g.state_count) return Status::kOutOfRange;
  for (std::uint32_t i = 0; i + 1 < size_; ++i) {
    const std::optional<std::uint32_t> e = edge_between(g, states_[i], states_[i + 1]);
    if (!e) return Status::kNotFound;
    set_leaving(i, g.weights[*e], g.requirement[*e]);
  }
  if (size_ > 0) set_leaving(size_ - 1, 0.0f, kNoRequirement);
  return Status::kOk;
}

Status Path::assign(std::span<const StateId> states, std::span<const std::uint8_t> req,
                    std::span<const float> weights) {
  if (req.size() != states.size() || weights.size() != states.size())
    return Status::kInvalidArgument;
  if (states.size() > states_.size()) return Status::kCapacityExceeded;
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!(weights[i] >= 0.0f) || !(weights[i] <= 3.0e38f)) return Status::kInvalidArgument;
  size_ = static_cast<std::uint32_t>(states.size());
  for (std::uint32_t i = 0; i < size_; ++i) {
    states_[i] = states[i];
    set_leaving(i, weights[i], req[i]);
  }
  return Status::kOk;
}

Status Path::copy_from(const Path& other) {
  if (&other == this) return Status::kOk;
  return Path::assign(other.states(), other.requirements(), other.weights());
}

std::uint32_t Plan::couple_edge_count() const {
  std::uint32_t n = 0;
  for (std::uint32_t i = 0; i < size(); ++i)
    if (requirement(i) != kNoRequirement) ++n;
  return n;
}

Status Plan::annotate_lasso(const GraphView& g, std::uint32_t gamma) {
  if (empty() || gamma >= size()) return Status::kInvalidArgument;
  COUPLET_TRY(Path::annotate(g));
  const std::uint32_t last = size() - 1;
  const std::optional<std::uint32_t> e = edge_between(g, state(last), state(gamma));
  if (!e) return Status::kNotFound;
  set_leaving(last, g.weights[*e], g.requirement[*e]);
  gamma_ = gamma;
  update_costs();
  return Status::kOk;
}

Status Plan::assign(std::span<const StateId> states, std::span<const std::uint8_t> req,
                    std::span<const float> weights, std::uint32_t gamma) {
  if (states.empty() || gamma >= states.size()) return Status::kInvalidArgument;
  COUPLET_TRY(Path::assign(states, req, weights));
  gamma_ = gamma;
  update_costs();
  return Status::kOk;
}

Status Plan::copy_from(const Plan& other) {
  if (&other == this) return Status::kOk;
  if (other.empty()) {
    clear();
    return Status::kOk;
  }
  return assign(other.states(), other.requirements(), other.weights(), other.gamma());
}

void Plan::update_costs() {
  prefix_cost_ = 0.0;
  suffix_cost_ = 0.0;
  for (std::uint32_t i = 0; i < size(); ++i)
    (i < gamma_ ? prefix_cost_ : suffix_cost_) += static_cast<double>(weight(i));
}

}  // namespace couplet::planner
