// What the planner and the agent's collaboration logic need of one product model (own task or an
// inherited one), as read-only spans over static storage that the boot code filled from a model
// image.
#pragma once

#include <cstdint>
#include <span>

#include "shared/core/region_id.h"
#include "shared/logic/guard.h"
#include "shared/planner/graph.h"

namespace couplet::model {

struct ModelView {
  planner::GraphView graph;                            // the product C_n, couple-edges included
  planner::GraphView reverse;                          // the same edges reversed (detour searches)
  std::span<const std::uint32_t> state_region;         // local region index of each product state
  std::span<const std::uint8_t> state_q;               // Büchi state of each product state
  std::span<const std::uint8_t> accepting;             // 1 = accepting product state
  std::span<const planner::StateId> accepting_states;  // the accepting states, ascending
  std::span<const RegionId> region_global;             // global region id of each local region
  std::span<const PropSet> region_labels;              // global propositions labelling each region
  std::span<const PropSet> requirements;               // τ of each requirement index, global bits
  float speed = 1.0f;                                  // m/s
  std::uint8_t group = 0;                              // whose task this model is
};

}  // namespace couplet::model
