// Test fixture for one AgentCore of the door deployment (tests/support/door.h) fed hand-built
// Incoming lists: agent `self` of a team whose groups are given (0 collectors with the door
// task, 1 belt_t providing o, 2 belt_m providing o2), booted on its group's model.
#pragma once

#include <doctest/doctest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "firmware/core/agent.h"
#include "host/image/image_writer.h"
#include "shared/image/reader.h"
#include "shared/model/model_store.h"
#include "shared/planner/storage.h"
#include "tests/support/door.h"

namespace couplet::testing {

inline constexpr std::uint8_t kCollectors = 0, kBelt = 1, kOther = 2;
inline constexpr std::uint8_t kSwitch = 1, kSwitch2 = 2;  // global propositions o, o2

// Collector `requester`'s Request `id` for the switch o at the door, waiting there in 4 s.
inline wire::Request switch_request(std::uint16_t requester, std::uint32_t id) {
  wire::Request r;
  r.request_id = id;
  r.requester = requester;
  r.chi = PropSet{1} << kSwitch;
  r.region = 1;  // the door
  r.t_e_ms = 4000;
  return r;
}

struct DoorAgent {
  std::vector<std::uint8_t> image;
  std::unique_ptr<model::ModelStore<>> store = std::make_unique<model::ModelStore<>>();
  std::unique_ptr<planner::PlannerStorage<kMaxProductStates>> work =
      std::make_unique<planner::PlannerStorage<kMaxProductStates>>();
  std::vector<std::uint8_t> groups;
  std::vector<std::uint64_t> providers{1u << kCollectors, 1u << kBelt, 1u << kOther,
                                       1u << kCollectors, 1u << kCollectors};
  std::unique_ptr<firmware::AgentCore> core = std::make_unique<firmware::AgentCore>();
  scenario::Scenario s = door_scenario();

  DoorAgent(std::uint16_t self, std::vector<std::uint8_t> team_groups)
      : groups(std::move(team_groups)) {
    // c1, b1 and m1 are the scenario's agents 0, 1 and 2 (their start regions).
    const std::map<std::string, std::uint32_t> index{{"c1", 0}, {"b1", 1}, {"m1", 2}};
    const std::uint8_t g = groups.at(self);
    const image::ModelData m = build_model(s, g, g == kCollectors ? door_nba() : always_true(),
                                           {"d", "o", "o2", "n", "p"}, index);
    image = image::write_image(m);
    const auto view = image::ImageView::from_bytes(image);
    REQUIRE(view.ok());
    REQUIRE(store->load(*view, g) == Status::kOk);
    firmware::TeamView team;
    team.self = self;
    team.agent_count = static_cast<std::uint16_t>(groups.size());
    team.agent_group = groups;
    team.prop_providers = providers;
    team.tick = s.run.tick;
    team.horizon = s.run.horizon;
    team.ultimate_time = s.run.ultimate_time;
    REQUIRE(core->boot(team, store->view(), m.starts[0].state, work->workspace()) == Status::kOk);
    core->trace_boot(0);
  }

  Status step(std::uint32_t tick, const std::vector<firmware::Incoming>& inbox) {
    return core->step(tick, inbox);
  }
  // The message of type M this agent sent to `to` in the last step, if any.
  template <class M>
  [[nodiscard]] const M* sent_to(std::uint16_t to) const {
    for (const firmware::Outgoing& o : core->outbox())
      if (const auto* m = std::get_if<M>(&o.message); m && o.to == to) return m;
    return nullptr;
  }
  // The last step's trace events of kind `ev`.
  [[nodiscard]] std::vector<wire::Trace> traced(wire::TraceEvent ev) const {
    std::vector<wire::Trace> out;
    for (const wire::Trace& t : core->traces())
      if (t.event == ev) out.push_back(t);
    return out;
  }
};

}  // namespace couplet::testing
