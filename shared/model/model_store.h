// Static storage for one product model, filled from a validated model image at boot: the product
// graph and its reverse (for detours), per-state region/Büchi/accepting tables and the region and
// requirement labels translated to the deployment's global proposition bits.
#pragma once

#include <cstdint>

#include "shared/core/capacity.h"
#include "shared/core/region_id.h"
#include "shared/core/status.h"
#include "shared/image/reader.h"
#include "shared/model/model_view.h"
#include "shared/planner/graph.h"

namespace couplet::model {

template <std::size_t kV = kMaxProductStates, std::size_t kE = kMaxProductEdges,
          std::size_t kR = kMaxRegions>
class ModelStore {
 public:
  [[nodiscard]] static constexpr std::size_t bytes() { return sizeof(ModelStore); }

  // kCapacityExceeded when the image's product does not fit; kCorrupt when a proposition's
  // global id is outside the deployment's 64.
  [[nodiscard]] Status load(const image::ImageView& img, std::uint8_t group) {
    const std::uint32_t n = img.product_state_count();
    const std::uint32_t m = img.product_edge_count();
    const std::uint32_t nr = img.region_count();
    if (n > kV || m > kE || nr > kR || img.requirement_count() > kMaxRequirements)
      return Status::kCapacityExceeded;
    COUPLET_TRY(graph_.assign_csr(
        n, m, [&](std::uint32_t s) { return img.product_begin(s); },
        [&](std::uint32_t e) { return img.product_target(e); },
        [&](std::uint32_t e) { return img.product_weight(e); },
        [&](std::uint32_t e) { return img.product_requirement(e); }));
    COUPLET_TRY(reverse_.build(graph_.view()));
    PropSet global_bit[kMaxPropositions] = {};
    for (std::uint32_t p = 0; p < img.prop_count(); ++p) {
      const std::uint8_t g = img.prop_global(p);
      if (g >= kMaxPropositions) return Status::kCorrupt;
      global_bit[p] = PropSet{1} << g;
    }
    const auto to_global = [&](PropSet local) {
      PropSet out = 0;
      for (std::uint32_t p = 0; p < img.prop_count(); ++p)
        if ((local >> p) & 1u) out |= global_bit[p];
      return out;
    };
    for (std::uint32_t r = 0; r < nr; ++r) {
      region_global_[r] = img.region_global(r);
      region_labels_[r] = to_global(img.region_labels(r));
    }
    n_accepting_ = 0;
    for (std::uint32_t s = 0; s < n; ++s) {
      state_region_[s] = img.state_region(s);
      state_q_[s] = static_cast<std::uint8_t>(img.state_buchi(s));
      accepting_[s] = img.accepting(s) ? 1 : 0;
      if (accepting_[s]) accepting_states_[n_accepting_++] = s;
    }
    n_requirements_ = img.requirement_count();
    for (std::uint32_t i = 0; i < n_requirements_; ++i)
      requirements_[i] = to_global(img.requirement(i));
    states_ = n;
    regions_ = nr;
    speed_ = img.speed();
    group_ = group;
    return Status::kOk;
  }

  [[nodiscard]] ModelView view() const {
    ModelView v;
    v.graph = graph_.view();
    v.reverse = reverse_.view();
    v.state_region = {state_region_, states_};
    v.state_q = {state_q_, states_};
    v.accepting = {accepting_, states_};
    v.accepting_states = {accepting_states_, n_accepting_};
    v.region_global = {region_global_, regions_};
    v.region_labels = {region_labels_, regions_};
    v.requirements = {requirements_, n_requirements_};
    v.speed = speed_;
    v.group = group_;
    return v;
  }

 private:
  planner::StaticGraph<kV, kE> graph_;
  planner::ReverseGraph<kV, kE> reverse_;
  std::uint32_t state_region_[kV] = {};
  std::uint8_t state_q_[kV] = {};
  std::uint8_t accepting_[kV] = {};
  planner::StateId accepting_states_[kV] = {};
  RegionId region_global_[kR] = {};
  PropSet region_labels_[kR] = {};
  PropSet requirements_[kMaxRequirements] = {};
  std::uint32_t states_ = 0;
  std::uint32_t regions_ = 0;
  std::uint32_t n_accepting_ = 0;
  std::uint32_t n_requirements_ = 0;
  float speed_ = 1.0f;
  std::uint8_t group_ = 0;
};

}  // namespace couplet::model
