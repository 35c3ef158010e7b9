// Test helper: runs a whole team of AgentCores in one process over a perfect lockstep message
// bus, from the models the host pipeline builds — the collaboration logic without sockets. It
// injects failures the way the host does: break/repair as control requests before a tick, a
// crash as an agent that stops stepping (messages to it are lost; those it sent before are
// still delivered), a repair by restart as boot_restart at the region it last arrived at.
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/core/agent.h"
#include "host/build/pipeline.h"
#include "host/build/product.h"
#include "host/run/trace_json.h"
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
    for (std::size_t g = 0; g < s.groups.size(); ++g) {
      firmware::GroupInfo gi;
      gi.importance = s.groups[g].importance;
      for (const auto& name : s.groups[g].inherits)
        for (std::size_t h = 0; h < s.groups.size(); ++h)
          if (s.groups[h].name == name) gi.inherits |= 1u << h;
      gi.image = m.groups[g].image;
      groups_.push_back(gi);
    }
    const std::size_t n = ids_.size();
    inbox_.resize(n);
    dead_.assign(n, false);
    model_group_ = group_of_;
    last_region_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      agents_.push_back(std::make_unique<firmware::AgentCore>());
      work_.push_back(std::make_unique<planner::PlannerStorage<kMaxProductStates>>());
      unions_.push_back(std::make_unique<model::UnionStore<>>());
      inherited_.push_back(std::make_unique<firmware::InheritedModelStore>());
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
      team.groups = groups_;
      teams_.push_back(team);
      REQUIRE(agents_[i]->boot(team, stores_[group_of_[i]]->view(), start_of_[i],
                               work_[i]->workspace(), failover(i)) == Status::kOk);
      agents_[i]->trace_boot(0);
      collect(i, 0);
    }
  }

  std::function<void(std::uint32_t)> after_tick;
  void run(std::uint32_t ticks) {
    const std::uint32_t end = tick_ + ticks;
    for (std::uint32_t t = tick_ + 1; t <= end; ++t) {
      std::vector<std::vector<firmware::Incoming>> next(agents_.size());
      if (before_tick) before_tick(t);
      for (std::size_t i = 0; i < agents_.size(); ++i) {
        if (dead_[i]) continue;
        std::stable_sort(inbox_[i].begin(), inbox_[i].end(),
                         [](const auto& a, const auto& b) { return a.sender < b.sender; });
        const long before = allocation_probe ? allocation_probe() : 0;
        const Status st = agents_[i]->step(t, inbox_[i]);
        if (allocation_probe) step_allocations_ += allocation_probe() - before;
        CHECK_MESSAGE(st == Status::kOk, "agent " << ids_[i] << " tick " << t);
        for (const auto& out : agents_[i]->outbox())
          if (!dead_.at(out.to))
            next.at(out.to).push_back({static_cast<std::uint16_t>(i), t, out.message});
        messages_ += agents_[i]->outbox().size();
        collect(i, t);
      }
      inbox_ = std::move(next);
      tick_ = t;
      if (after_tick) after_tick(t);
    }
  }

  [[nodiscard]] const std::vector<nlohmann::json>& events() const { return events_; }
  [[nodiscard]] const firmware::AgentCore& agent(std::size_t i) const { return *agents_[i]; }
  [[nodiscard]] std::size_t size() const { return agents_.size(); }
  [[nodiscard]] const std::string& id(std::size_t i) const { return ids_[i]; }
  [[nodiscard]] std::size_t messages() const { return messages_; }
  [[nodiscard]] std::size_t index(const std::string& id) const {
    const auto it = std::find(ids_.begin(), ids_.end(), id);
    REQUIRE(it != ids_.end());
    return static_cast<std::size_t>(it - ids_.begin());
  }
  [[nodiscard]] bool dead(std::size_t i) const { return dead_[i]; }
  [[nodiscard]] std::uint32_t tick() const { return tick_; }

  // When set, counts heap allocations inside the agents' steps (tests/support/counting_new.h).
  std::function<long()> allocation_probe;
  [[nodiscard]] long step_allocations() const { return step_allocations_; }
  // Called before each tick's steps (failure injection points).
  std::function<void(std::uint32_t)> before_tick;
  // Adds `in` to agent `to`'s inbox of the coming tick (from before_tick: of this tick), as a
  // peer holding in.sender's link would send it.
  void inject(std::size_t to, const firmware::Incoming& in) { inbox_.at(to).push_back(in); }
  // Failure injection, effective from the next tick.
  void break_agent(std::size_t i) { agents_[i]->request_break(); }
  void repair_agent(std::size_t i) { agents_[i]->request_repair(); }
  void crash(std::size_t i) {
    dead_[i] = true;
    inbox_[i].clear();
    const std::uint32_t t = tick_ + 1;
    const auto ms = static_cast<std::uint32_t>(t * s_.run.tick * 1000.0 + 0.5);
    events_.push_back(nlohmann::json::parse(
        converter().crash_event(t, static_cast<std::uint16_t>(i), last_region_[i], ms).dump()));
  }
  // Restarts a crashed agent where it stood (the host's --restart --at R --dead LIST).
  void restart(std::size_t i) {
    REQUIRE(dead_[i]);
    firmware::RestartInfo r;
    r.region = last_region_[i];
    for (std::size_t a = 0; a < dead_.size(); ++a)
      if (dead_[a] && a != i) r.down.set(a);
    agents_[i] = std::make_unique<firmware::AgentCore>();
    REQUIRE(agents_[i]->boot_restart(teams_[i], stores_[group_of_[i]]->view(), r,
                                     work_[i]->workspace(), failover(i)) == Status::kOk);
    model_group_[i] = agents_[i]->model_group();
    dead_[i] = false;
    inbox_[i].clear();
  }

 private:
  [[nodiscard]] firmware::FailoverStorage failover(std::size_t i) {
    return {unions_[i].get(), inherited_[i].get()};
  }
  [[nodiscard]] std::string agent_name(const std::optional<std::uint16_t>& a) const {
    return a && *a < ids_.size() ? ids_[*a] : std::string();
  }

  // The agents' trace events as trace.jsonl has them: the host's converter, the same context.
  void collect(std::size_t i, std::uint32_t t) {
    for (const wire::Trace& tr : agents_[i]->traces()) {
      if (tr.event == wire::TraceEvent::kBoot)
        model_group_[i] = tr.value == 2 ? static_cast<std::uint8_t>(tr.props) : group_of_[i];
      if (tr.event == wire::TraceEvent::kModel)
        model_group_[i] = static_cast<std::uint8_t>(tr.props);
      if (tr.event == wire::TraceEvent::kBoot || tr.event == wire::TraceEvent::kArrive)
        last_region_[i] = tr.region;
      if (auto j = converter().convert(t, tr)) events_.push_back(nlohmann::json::parse(j->dump()));
    }
  }
  run::TraceConverter& converter() {
    if (!converter_) {
      run::TraceContext ctx;
      ctx.scenario = &s_;
      for (std::size_t a = 0; a < ids_.size(); ++a)
        ctx.agents.push_back(
            {ids_[a], s_.groups[group_of_[a]].name, &m_.groups[group_of_[a]].data});
      for (std::size_t g = 0; g < s_.groups.size(); ++g)
        ctx.groups.push_back({s_.groups[g].name, &m_.groups[g].data});
      ctx.prop_names = m_.global_props;
      ctx.tick_seconds = s_.run.tick;
      ctx.tick_ms = static_cast<std::uint32_t>(s_.run.tick * 1000.0 + 0.5);
      converter_ = std::make_unique<run::TraceConverter>(std::move(ctx));
    }
    return *converter_;
  }

  const scenario::Scenario& s_;
  const build::BuildResult& m_;
  std::vector<std::unique_ptr<model::ModelStore<>>> stores_;
  std::vector<std::unique_ptr<firmware::AgentCore>> agents_;
  std::vector<std::unique_ptr<planner::PlannerStorage<kMaxProductStates>>> work_;
  std::vector<std::unique_ptr<model::UnionStore<>>> unions_;
  std::vector<std::unique_ptr<firmware::InheritedModelStore>> inherited_;
  std::vector<firmware::GroupInfo> groups_;
  std::vector<firmware::TeamView> teams_;
  std::vector<bool> dead_;
  std::vector<std::uint8_t> model_group_;  // whose model each agent executes now
  std::vector<std::uint32_t> last_region_;
  std::vector<std::uint8_t> group_of_;
  std::vector<std::uint32_t> start_of_;
  std::vector<std::string> ids_;
  std::vector<std::uint64_t> providers_;
  std::vector<std::vector<firmware::Incoming>> inbox_;
  std::vector<nlohmann::json> events_;
  std::uint32_t tick_ = 0;
  std::size_t messages_ = 0;
  long step_allocations_ = 0;
  std::unique_ptr<run::TraceConverter> converter_;
};

}  // namespace couplet::testing
