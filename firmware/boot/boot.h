// Boot of one agent from its deployment record: validates the record and every model image in
// it, loads the agent's own group's image into static storage, finds its start state in the
// image's starts table, fills the team and group tables (importance, capacity, the images of the
// tasks it may inherit) and plans the initial lasso (AgentCore::boot).
// Refusals come back as a Status plus one printable line naming what failed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/agent.h"
#include "shared/core/status.h"
#include "shared/deploy/deployment.h"
#include "shared/image/reader.h"
#include "shared/model/model_store.h"
#include "shared/model/model_view.h"
#include "shared/planner/storage.h"

namespace couplet::firmware {

// The big objects of an agent, each its own global (one instance per process): the model store
// and the planner's buffers are constant-initialised, so they cost nothing until boot touches
// the part a model needs.
struct AgentStorage {
  model::ModelStore<>& model;
  planner::PlannerStorage<kMaxProductStates>& planner;
  AgentCore& core;
  std::span<std::uint8_t, kMaxAgents> agent_group;
  std::span<std::uint64_t, kMaxPropositions> prop_providers;
  model::UnionStore<>& union_store;  // Algorithm 4, built when a task is to be inherited
  InheritedModelStore& inherited;    // the inherited task's model
  std::span<GroupInfo, kMaxGroups> groups;
};

[[nodiscard]] AgentStorage storage();

struct BootInfo {
  std::uint16_t self = 0;
  std::uint8_t group = 0;
  std::uint32_t image_index = 0;
  planner::StateId start = 0;
  TeamView team;
  ModelView model;
  std::uint32_t images = 0;
  // Sizes of the own image, for --info.
  std::uint32_t image_bytes = 0;
  std::uint32_t product_states = 0;
  std::uint32_t product_edges = 0;
  std::uint32_t regions = 0;
  std::uint32_t buchi_states = 0;
  std::uint32_t requirements = 0;
};

struct BootMessage {
  char text[160] = {};
};

// Validates the record (in place; it must outlive the agent) and its images. With `plan`, also
// loads the own model and plans the initial lasso into storage(). On failure `msg` holds one
// line such as "embedded model image for group 'collectors' is invalid: checksum mismatch".
//   kNotFound        the binary was never deployed
//   other statuses   from the record, image, model store or planner
// With `restart`, the agent comes back after a crash (AgentCore::boot_restart).
[[nodiscard]] Status boot_agent(std::span<const std::uint8_t> record, bool plan, BootInfo& out,
                                BootMessage& msg, const RestartInfo* restart = nullptr);

}  // namespace couplet::firmware
