// Turns the agents' wire::Trace events into the typed events of RUNDIR/trace.jsonl (host/trace,
// docs/trace-format.md; docs/protocol.md, "Trace conversion"): product states become region ids
// and Büchi states through each group's ModelData, proposition bits become names, agent indices
// become ids; the end-of-run kStats counters fold into one `stats` event per agent. An agent's
// states are read in the model it executes: its own group's, until a `model` event switches it
// to another group's (an inherited task, docs/failures.md) and a `boot` switches it back.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/image/model_data.h"
#include "host/scenario/scenario.h"
#include "host/trace/events.h"
#include "shared/wire/messages.h"

namespace couplet::run {

using OrderedJson = nlohmann::ordered_json;

struct TraceAgent {
  std::string id;
  std::string group;                        // group name
  const image::ModelData* model = nullptr;  // the group's model
};

struct TraceGroup {
  std::string name;
  const image::ModelData* model = nullptr;
};

struct TraceContext {
  const scenario::Scenario* scenario = nullptr;
  std::vector<TraceAgent> agents;       // by deployment index
  std::vector<TraceGroup> groups;       // by the deployment record's group index
  std::vector<std::string> prop_names;  // global proposition bit → name
  double tick_seconds = 0.5;
  bool realtime = false;
  std::uint32_t tick_ms = 500;
};

// The global proposition names of a deployment, from the groups' models (prop_global).
[[nodiscard]] std::vector<std::string> global_prop_names(
    const std::vector<image::ModelData>& models);

// End-of-run counters of one agent (its kStats events).
struct AgentCounters {
  bool seen = false;
  std::map<std::string, std::uint64_t> sent;
  std::map<std::string, std::uint64_t> received;
  std::map<std::string, std::uint64_t> dropped;
  std::uint64_t resent = 0;
  std::optional<std::uint64_t> allocations_after_boot;
  std::uint64_t handler_fallbacks = 0;
  std::uint64_t handler_bytes = 0;
  std::uint64_t step_micros = 0;
  std::uint64_t steps = 0;
  std::uint64_t step_micros_max = 0;
  std::uint64_t errors = 0;
  std::uint64_t connect_failures = 0;
  std::uint64_t links_lost = 0;
  std::uint32_t stamp = 0;  // the tick (lockstep) or ms (realtime) the counters were sent at
};

class TraceConverter {
 public:
  explicit TraceConverter(TraceContext context);

  // One event stamped `stamp` (the frame's tick: a lockstep tick, or ms in realtime). kStats
  // events are absorbed into counters() and give nothing here; so do the kinds trace.jsonl has
  // no event for (kRequestReceived, kCross, kStop: no agent traces them) and a kMode or
  // kFrameDropped or kLoss whose value is not a mode, a drop reason or a kind of loss.
  [[nodiscard]] std::optional<trace::Event> convert_event(std::uint32_t stamp,
                                                          const wire::Trace& t);
  // The same as its trace.jsonl line.
  [[nodiscard]] std::optional<OrderedJson> convert(std::uint32_t stamp, const wire::Trace& t);
  // The host's `crash` event for an injected crash of `agent` standing at global region `region`
  // (stamped like the agents' traces; `time_ms` is its time in realtime), and its line.
  [[nodiscard]] trace::Event crash(std::uint32_t stamp, std::uint16_t agent, RegionId region,
                                   std::uint32_t time_ms);
  [[nodiscard]] OrderedJson crash_event(std::uint32_t stamp, std::uint16_t agent, RegionId region,
                                        std::uint32_t time_ms);
  // The `stats` event of an agent whose counters arrived, and its line.
  [[nodiscard]] trace::Event stats(std::uint16_t agent) const;
  [[nodiscard]] OrderedJson stats_event(std::uint16_t agent) const;
  [[nodiscard]] const AgentCounters& counters(std::uint16_t agent) const {
    return counters_.at(agent);
  }
  // The tick an event stamped `stamp` belongs to.
  [[nodiscard]] std::uint32_t tick_of(std::uint32_t stamp) const;

 private:
  // The event's body, by the part of the protocol it belongs to; nullopt: not one of theirs.
  // motion() also follows the model each agent executes and its mode.
  [[nodiscard]] std::optional<trace::Body> motion(const wire::Trace& t);
  [[nodiscard]] std::optional<trace::Body> requesting(const wire::Trace& t) const;
  [[nodiscard]] std::optional<trace::Body> helping(const wire::Trace& t) const;
  [[nodiscard]] std::optional<trace::Body> failing(const wire::Trace& t) const;
  [[nodiscard]] std::optional<trace::Body> inheriting(const wire::Trace& t) const;
  [[nodiscard]] std::optional<trace::Body> linking(const wire::Trace& t) const;
  [[nodiscard]] std::optional<trace::Body> forged(const wire::Trace& t) const;
  // A body of type B with the region and product state the agent stands at.
  template <class B>
  [[nodiscard]] B placed(const wire::Trace& t) const;
  [[nodiscard]] trace::Event stamped(std::uint32_t stamp, std::uint32_t time_ms,
                                     std::uint16_t agent, trace::Body body) const;
  [[nodiscard]] std::string group_name(std::uint64_t index) const;
  [[nodiscard]] std::string region_of(std::uint16_t agent, std::uint32_t state,
                                      RegionId fallback) const;
  [[nodiscard]] std::optional<std::uint32_t> q_of(std::uint16_t agent, std::uint32_t state) const;
  [[nodiscard]] std::vector<std::string> props(PropSet set) const;
  [[nodiscard]] std::string prop(PropSet set) const;
  [[nodiscard]] std::string agent_name(std::uint16_t a) const;
  [[nodiscard]] std::optional<std::string> agent_id(const std::optional<std::uint16_t>& a) const;
  void absorb_stats(std::uint32_t stamp, const wire::Trace& t);

  TraceContext ctx_;
  std::vector<trace::Mode> modes_;               // current mode per agent, for `previous`
  std::vector<const image::ModelData*> models_;  // the model each agent executes now
  std::vector<std::string> model_names_;         // its group's name
  std::vector<AgentCounters> counters_;
};

}  // namespace couplet::run
