// Test helper: runs a whole team of AgentCores in one process over a perfect lockstep message
// bus, from the models the host pipeline builds — the collaboration logic without sockets.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/core/agent.h"
#include "host/build/pipeline.h"
#include "host/build/product.h"
#include "shared/image/reader.h"
#include "shared/model/model_store.h"
#include "shared/planner/storage.h"

namespace couplet::testing {

class Sim {
 public:
  Sim(const scenario::Scenario& s, const build::BuildResult& m) : s_(s), m_(m) {
    for (std::size_t g = 0; g < s.groups.size(); ++g) {
      auto store = std::make_unique<model::ModelStore<>>();
      auto view = image::ImageView::from_bytes(m.groups[g].image);
      REQUIRE(view.ok());
      REQUIRE(store->load(*view, static_cast<std::uint8_t>(g)) == Status::kOk);
      stores_.push_back(std::move(store));
    }
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
        group_of_.push_back(static_cast<std::uint8_t>(g));
        start_of_.push_back(m.groups[g].product.starts[a]);
        ids_.push_back(s.groups[g].agents[a].id);
      }
    for (const auto& p : m.global_props) providers_.push_back(build::provider_groups(s, p));
    const std::size_t n = ids_.size();
    inbox_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      agents_.push_back(std::make_unique<firmware::AgentCore>());
      work_.push_back(std::make_unique<planner::PlannerStorage<kMaxProductStates>>());
      firmware::TeamView team;
      team.self = static_cast<std::uint16_t>(i);
      team.agent_count = static_cast<std::uint16_t>(n);
      team.agent_group = group_of_;
      team.prop_providers = providers_;
      team.tick = s.run.tick;
      team.horizon = s.run.horizon;
      team.ultimate_time = s.run.ultimate_time;
      team.alpha = s.run.suffix_weight;
      team.beta = s.run.help_weight;
      REQUIRE(agents_[i]->boot(team, stores_[group_of_[i]]->view(), start_of_[i],
                               work_[i]->workspace()) == Status::kOk);
      agents_[i]->trace_boot(0);
      collect(i, 0);
    }
  }

  std::function<void(std::uint32_t)> after_tick;
  void run(std::uint32_t ticks) {
    for (std::uint32_t t = tick_ + 1; t <= tick_ + ticks; ++t) {
      std::vector<std::vector<firmware::Incoming>> next(agents_.size());
      for (std::size_t i = 0; i < agents_.size(); ++i) {
        std::stable_sort(inbox_[i].begin(), inbox_[i].end(),
                         [](const auto& a, const auto& b) { return a.sender < b.sender; });
        const Status st = agents_[i]->step(t, inbox_[i]);
        CHECK_MESSAGE(st == Status::kOk, "agent " << ids_[i] << " tick " << t);
        for (const auto& out : agents_[i]->outbox())
          next.at(out.to).push_back({static_cast<std::uint16_t>(i), t, out.message});
        messages_ += agents_[i]->outbox().size();
        collect(i, t);
      }
      inbox_ = std::move(next);
      if (after_tick) after_tick(t);
    }
    tick_ += ticks;
  }

  [[nodiscard]] const std::vector<nlohmann::json>& events() const { return events_; }
  [[nodiscard]] const firmware::AgentCore& agent(std::size_t i) const { return *agents_[i]; }
  [[nodiscard]] std::size_t size() const { return agents_.size(); }
  [[nodiscard]] const std::string& id(std::size_t i) const { return ids_[i]; }
  [[nodiscard]] std::size_t messages() const { return messages_; }

 private:
  void collect(std::size_t i, std::uint32_t t) {
    const std::size_t g = group_of_[i];
    for (const wire::Trace& tr : agents_[i]->traces()) {
      nlohmann::json e{{"tick", t},
                       {"t", t * s_.run.tick},
                       {"agent", ids_[i]},
                       {"region", s_.workspace.regions[tr.region].id},
                       {"state", tr.product_state}};
      const std::uint32_t q = m_.groups[g].product.states[tr.product_state].buchi;
      switch (tr.event) {
        case wire::TraceEvent::kBoot:
          e["event"] = "boot";
          e["q"] = q;
          break;
        case wire::TraceEvent::kArrive:
          e["event"] = "arrive";
          e["q"] = q;
          break;
        case wire::TraceEvent::kDepart:
          e["event"] = "depart";
          break;
        case wire::TraceEvent::kWaitBegin:
          e["event"] = "wait";
          e["reason"] = tr.value == 1 ? "locked" : tr.value == 2 ? "election" : "replies";
          break;
        case wire::TraceEvent::kMode: {
          static const char* names[] = {"normal", "requesting", "locked", "broken"};
          e["event"] = "mode";
          e["mode"] = names[std::clamp(tr.value, 0, 3)];
          break;
        }
        case wire::TraceEvent::kRequestSent:
        case wire::TraceEvent::kRequestResent:
          e["event"] = "request";
          e["request"] = tr.request_id.value_or(0);
          e["resend"] = tr.event == wire::TraceEvent::kRequestResent ? 1 : 0;
          e["props"] = names(tr.props);
          break;
        case wire::TraceEvent::kReplyReceived:
          e["event"] = "replied";
          e["request"] = tr.request_id.value_or(0);
          e["prop"] = names(tr.props).empty() ? "" : names(tr.props).front();
          break;
        default:
          e["event"] = wire::to_string(tr.event);
      }
      events_.push_back(e);
    }
  }
  [[nodiscard]] std::vector<std::string> names(PropSet set) const {
    std::vector<std::string> out;
    for (std::size_t b = 0; b < m_.global_props.size(); ++b)
      if ((set >> b) & 1u) out.push_back(m_.global_props[b]);
    return out;
  }

  const scenario::Scenario& s_;
  const build::BuildResult& m_;
  std::vector<std::unique_ptr<model::ModelStore<>>> stores_;
  std::vector<std::unique_ptr<firmware::AgentCore>> agents_;
  std::vector<std::unique_ptr<planner::PlannerStorage<kMaxProductStates>>> work_;
  std::vector<std::uint8_t> group_of_;
  std::vector<std::uint32_t> start_of_;
  std::vector<std::string> ids_;
  std::vector<std::uint64_t> providers_;
  std::vector<std::vector<firmware::Incoming>> inbox_;
  std::vector<nlohmann::json> events_;
  std::uint32_t tick_ = 0;
  std::size_t messages_ = 0;
};

}  // namespace couplet::testing
