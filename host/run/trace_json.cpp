#include "host/run/trace_json.h"

#include <limits>

#include "host/trace/write.h"
#include "host/util/text.h"
#include "shared/core/status.h"
#include "shared/wire/run_stats.h"
#include "shared/wire/trace_kinds.h"

namespace couplet::run {

std::vector<std::string> global_prop_names(const std::vector<image::ModelData>& models) {
  std::vector<std::string> names;
  for (const auto& m : models)
    for (std::size_t i = 0; i < m.props.size() && i < m.prop_global.size(); ++i) {
      const std::size_t g = m.prop_global[i];
      if (names.size() <= g) names.resize(g + 1);
      if (names[g].empty()) names[g] = m.props[i];
    }
  for (std::size_t g = 0; g < names.size(); ++g)
    if (names[g].empty()) names[g] = numbered("p", g);
  return names;
}

TraceConverter::TraceConverter(TraceContext context) : ctx_(std::move(context)) {
  modes_.assign(ctx_.agents.size(), trace::Mode::kNormal);
  counters_.resize(ctx_.agents.size());
  for (const auto& a : ctx_.agents) {
    models_.push_back(a.model);
    model_names_.push_back(a.group);
  }
}

std::string TraceConverter::group_name(std::uint64_t index) const {
  if (index < ctx_.groups.size()) return ctx_.groups[index].name;
  return numbered("group", index);
}

std::uint32_t TraceConverter::tick_of(std::uint32_t stamp) const {
  return ctx_.realtime ? stamp / (ctx_.tick_ms == 0 ? 1 : ctx_.tick_ms) : stamp;
}

std::string TraceConverter::region_of(std::uint16_t agent, std::uint32_t state,
                                      RegionId fallback) const {
  const auto& regions = ctx_.scenario->workspace.regions;
  const image::ModelData* m = agent < models_.size() ? models_[agent] : nullptr;
  if (m != nullptr && state < m->states.size()) {
    const std::uint32_t local = m->states[state].region;
    if (local < m->regions.size() && m->regions[local].global_id < regions.size())
      return regions[m->regions[local].global_id].id;
  }
  return fallback < regions.size() ? regions[fallback].id : numbered("r", fallback);
}

std::optional<std::uint32_t> TraceConverter::q_of(std::uint16_t agent, std::uint32_t state) const {
  const image::ModelData* m = agent < models_.size() ? models_[agent] : nullptr;
  if (m == nullptr || state >= m->states.size()) return std::nullopt;
  return m->states[state].buchi;
}

std::vector<std::string> TraceConverter::props(PropSet set) const {
  std::vector<std::string> out;
  for (std::size_t b = 0; b < 64; ++b)
    if ((set >> b) & 1u)
      out.push_back(b < ctx_.prop_names.size() ? ctx_.prop_names[b] : numbered("p", b));
  return out;
}

std::string TraceConverter::prop(PropSet set) const {
  for (std::size_t b = 0; b < 64; ++b)
    if ((set >> b) & 1u) return b < ctx_.prop_names.size() ? ctx_.prop_names[b] : numbered("p", b);
  return "";
}

std::string TraceConverter::agent_name(std::uint16_t a) const {
  return a < ctx_.agents.size() ? ctx_.agents[a].id : numbered("agent", a);
}

std::optional<std::string> TraceConverter::agent_id(const std::optional<std::uint16_t>& a) const {
  if (!a) return std::nullopt;
  return agent_name(*a);
}

trace::Event TraceConverter::stamped(std::uint32_t stamp, std::uint32_t time_ms,
                                     std::uint16_t agent, trace::Body body) const {
  const std::uint32_t tick = tick_of(stamp);
  return {tick, ctx_.realtime ? time_ms / 1000.0 : tick * ctx_.tick_seconds, agent_name(agent),
          std::move(body)};
}

namespace {

using E = wire::TraceEvent;

// A cost in fixed point; the largest value means none (infinite).
std::optional<double> cost_of(const wire::Trace& t) {
  if (t.value == std::numeric_limits<std::int32_t>::max()) return std::nullopt;
  return t.value / 1000.0;
}

// A failure id; 0 is none (a restarted agent does not know its failure's id; no id is 0,
// (tick << 8) | agent).
std::optional<std::uint32_t> failure_of(const wire::Trace& t) {
  if (t.request_id && *t.request_id != 0) return t.request_id;
  return std::nullopt;
}

wire::FailureKind failure_kind(const wire::Trace& t) {
  return t.value == 1 ? wire::FailureKind::kCrash : wire::FailureKind::kBreak;
}

std::optional<trace::Mode> mode_of(std::int32_t v) {
  if (v < 0 || v >= static_cast<std::int32_t>(wire::AgentMode::kCount)) return std::nullopt;
  return static_cast<trace::Mode>(v);
}

wire::WaitReason wait_reason(std::int32_t v) {
  if (v == static_cast<std::int32_t>(wire::WaitReason::kLocked)) return wire::WaitReason::kLocked;
  if (v == static_cast<std::int32_t>(wire::WaitReason::kElection))
    return wire::WaitReason::kElection;
  return wire::WaitReason::kReplies;
}

std::optional<wire::FaultSite> fault_site(const std::optional<std::uint16_t>& v) {
  if (!v || *v >= static_cast<std::uint16_t>(wire::FaultSite::kCount)) return std::nullopt;
  return static_cast<wire::FaultSite>(*v);
}

std::optional<Status> status_of(std::int32_t v) {
  if (v < 0 || v > static_cast<std::int32_t>(Status::kInternal)) return std::nullopt;
  return static_cast<Status>(v);
}

}  // namespace

template <class B>
B TraceConverter::placed(const wire::Trace& t) const {
  B b;
  b.region = region_of(t.agent, t.product_state, t.region);
  b.state = t.product_state;
  return b;
}

std::optional<trace::Body> TraceConverter::motion(const wire::Trace& t) {
  const std::uint16_t a = t.agent;
  switch (t.event) {
    case E::kBoot: {
      // Whatever it ran before a crash, a booted agent runs its own task in its own model —
      // unless it restarted in another group's workspace, where it stands in that group's
      // product (props = the group) until it has walked back.
      const auto kind = static_cast<wire::BootKind>(t.value);
      models_[a] = ctx_.agents[a].model;
      model_names_[a] = ctx_.agents[a].group;
      if (kind == wire::BootKind::kRestartForeign && t.props < ctx_.groups.size()) {
        models_[a] = ctx_.groups[t.props].model;
        model_names_[a] = group_name(t.props);
      }
      auto b = placed<trace::Boot>(t);
      b.q = q_of(a, t.product_state);
      b.model = model_names_[a];
      b.restart = kind == wire::BootKind::kRestart || kind == wire::BootKind::kRestartForeign;
      modes_[a] = trace::Mode::kNormal;
      return b;
    }
    case E::kPlan:
      return trace::Plan{t.request_id, t.value};
    case E::kArrive: {
      auto b = placed<trace::Arrive>(t);
      b.q = q_of(a, t.product_state);
      b.accepting = t.value == static_cast<std::int32_t>(wire::Arrival::kAccepting);
      return b;
    }
    case E::kDepart: {
      auto b = placed<trace::Depart>(t);
      // `other` is the global region, right even when `next` is a state of the model this
      // agent is about to switch to (a bridge, docs/failures.md).
      if (t.other)
        b.to = region_of(a, std::numeric_limits<std::uint32_t>::max(), *t.other);
      else if (t.request_id)
        b.to = region_of(a, *t.request_id, t.region);
      b.next = t.request_id;
      return b;
    }
    case E::kAccept:
      return placed<trace::Accept>(t);
    case E::kMode: {
      const auto mode = mode_of(t.value);
      if (!mode) return std::nullopt;  // not a mode: nothing a reader could take
      auto b = placed<trace::ModeChange>(t);
      b.mode = *mode;
      b.previous = modes_[a];
      modes_[a] = *mode;
      return b;
    }
    case E::kModel: {
      // From here on this agent's states are states of that group's product.
      const std::uint64_t g = t.props;
      models_[a] = g < ctx_.groups.size() ? ctx_.groups[g].model : nullptr;
      model_names_[a] = group_name(g);
      auto b = placed<trace::ModelSwitch>(t);
      b.q = q_of(a, t.product_state);
      b.model = model_names_[a];
      b.task = agent_id(t.other);
      return b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<trace::Body> TraceConverter::requesting(const wire::Trace& t) const {
  switch (t.event) {
    case E::kRequestSent:
    case E::kRequestResent:
      // docs/trace-format.md's `region` of a request is the coupled region, which the event does
      // not carry; the requester's own state is still useful.
      return trace::Request{t.product_state, t.request_id, props(t.props), t.value / 1000.0,
                            t.event == E::kRequestResent ? 1 : 0};
    case E::kReplyReceived: {
      auto b = placed<trace::Replied>(t);
      b.helper = agent_id(t.other);
      b.request = t.request_id;
      b.prop = prop(t.props);
      return b;
    }
    case E::kWaitBegin: {
      auto b = placed<trace::Wait>(t);
      b.reason = wait_reason(t.value);
      return b;
    }
    case E::kWaitEnd:
      return placed<trace::WaitEnd>(t);
    case E::kConfirmSent: {
      auto b = placed<trace::Confirm>(t);
      b.request = t.request_id;
      b.props = props(t.props);
      return b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<trace::Body> TraceConverter::helping(const wire::Trace& t) const {
  switch (t.event) {
    case E::kBidSent:
      return trace::Bid{agent_id(t.other), t.request_id, prop(t.props), cost_of(t)};
    case E::kElected: {
      auto b = placed<trace::Elected>(t);
      b.requester = agent_id(t.other);
      b.request = t.request_id;
      b.prop = prop(t.props);
      b.cost = cost_of(t);
      return b;
    }
    case E::kReplySent: {
      auto b = placed<trace::Reply>(t);
      b.requester = agent_id(t.other);
      b.request = t.request_id;
      b.prop = prop(t.props);
      return b;
    }
    case E::kConfirmReceived: {
      auto b = placed<trace::Confirmed>(t);
      b.requester = agent_id(t.other);
      b.request = t.request_id;
      return b;
    }
    case E::kUnlock:
    case E::kUnlockTimeout: {
      auto b = placed<trace::Unlock>(t);
      b.reason = wire::UnlockReason::kConfirmed;
      if (t.event == E::kUnlockTimeout) {
        b.reason = wire::UnlockReason::kTimeout;
      } else if (t.value == static_cast<std::int32_t>(wire::UnlockReason::kRequesterFailed)) {
        b.reason = wire::UnlockReason::kRequesterFailed;
        b.requester = agent_id(t.other);
      }
      return b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<trace::Body> TraceConverter::failing(const wire::Trace& t) const {
  switch (t.event) {
    case E::kBreak: {
      auto b = placed<trace::Break>(t);
      b.kind = wire::FailureKind::kBreak;
      b.failure = t.request_id;
      return b;
    }
    case E::kRepair: {
      auto b = placed<trace::Repair>(t);
      b.kind = failure_kind(t);
      b.failure = failure_of(t);
      return b;
    }
    case E::kWarningSent:
    case E::kWarningReceived: {
      auto b = placed<trace::Warning>(t);
      b.failed = agent_id(t.other);
      b.failure = t.request_id;
      b.kind = failure_kind(t);
      b.sent = t.event == E::kWarningSent;
      return b;
    }
    case E::kFault: {
      const auto site = fault_site(t.other);
      const auto status = status_of(t.value);
      if (!site || !status) return std::nullopt;  // not a code: nothing a reader could take
      auto b = placed<trace::Fault>(t);
      b.site = *site;
      b.status = *status;
      return b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<trace::Body> TraceConverter::inheriting(const wire::Trace& t) const {
  const std::uint16_t a = t.agent;
  switch (t.event) {
    case E::kInheritBid: {
      auto b = placed<trace::InheritBid>(t);
      b.failed = agent_id(t.other);
      b.failure = t.request_id;
      b.cost = cost_of(t);
      return b;
    }
    case E::kInherit: {
      auto b = placed<trace::Inherit>(t);
      b.failed = agent_id(t.other);
      b.task = agent_id(t.other);
      b.failure = t.request_id;
      b.cost = cost_of(t);
      b.model = group_name(t.props);
      return b;
    }
    case E::kReturn: {
      auto b = placed<trace::Return>(t);
      const bool inheritor = t.value == static_cast<std::int32_t>(wire::ReturnRole::kInheritor);
      b.failure = failure_of(t);
      b.role = inheritor ? wire::ReturnRole::kInheritor : wire::ReturnRole::kRepaired;
      b.repaired = inheritor ? agent_id(t.other) : agent_id(t.other.value_or(a));
      b.model = ctx_.agents[a].group;
      return b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<trace::Body> TraceConverter::linking(const wire::Trace& t) const {
  switch (t.event) {
    case E::kPeerUp:
      return trace::PeerUp{agent_id(t.other), trace::PeerReason::kConnected};
    case E::kPeerLost:
      return trace::PeerLost{agent_id(t.other), trace::PeerReason::kClosed};
    case E::kFrameDropped:
      if (t.value < 0 || t.value >= static_cast<std::int32_t>(wire::DropReason::kCount))
        return std::nullopt;  // not a reason: nothing a reader could take
      return trace::Dropped{agent_id(t.other), static_cast<wire::DropReason>(t.value),
                            t.request_id.value_or(1)};
    case E::kForged:
      return forged(t);
    case E::kLoss:
      if (!t.other || *t.other >= static_cast<std::uint16_t>(wire::LossKind::kCount))
        return std::nullopt;  // not a kind of loss: nothing a reader could take
      return trace::Loss{static_cast<wire::LossKind>(*t.other), t.request_id.value_or(1)};
    default:
      return std::nullopt;
  }
}

// other = the agent the message names, request_id = its sender, value = its type, props = why.
std::optional<trace::Body> TraceConverter::forged(const wire::Trace& t) const {
  if (t.value < 0 || t.value > 0xFF || !wire::is_known_type(static_cast<std::uint8_t>(t.value)) ||
      t.props >= static_cast<PropSet>(wire::ForgedReason::kCount))
    return std::nullopt;  // not a type or a reason: nothing a reader could take
  auto b = placed<trace::Forged>(t);
  if (t.request_id && *t.request_id <= 0xFFFF)
    b.from = agent_name(static_cast<std::uint16_t>(*t.request_id));
  b.claimed = agent_id(t.other);
  b.message = wire::to_string(static_cast<wire::MessageType>(t.value));
  b.reason = static_cast<wire::ForgedReason>(t.props);
  return b;
}

std::optional<trace::Event> TraceConverter::convert_event(std::uint32_t stamp,
                                                          const wire::Trace& t) {
  if (t.agent >= ctx_.agents.size()) return std::nullopt;
  if (t.event == E::kStats) {
    absorb_stats(stamp, t);
    return std::nullopt;
  }
  std::optional<trace::Body> body = motion(t);
  if (!body) body = requesting(t);
  if (!body) body = helping(t);
  if (!body) body = failing(t);
  if (!body) body = inheriting(t);
  if (!body) body = linking(t);
  if (!body) return std::nullopt;
  return stamped(stamp, t.time_ms, t.agent, std::move(*body));
}

std::optional<OrderedJson> TraceConverter::convert(std::uint32_t stamp, const wire::Trace& t) {
  auto e = convert_event(stamp, t);
  if (!e) return std::nullopt;
  return trace::to_json(*e);
}

trace::Event TraceConverter::crash(std::uint32_t stamp, std::uint16_t agent, RegionId region,
                                   std::uint32_t time_ms) {
  const auto& regions = ctx_.scenario->workspace.regions;
  trace::Crash b;
  b.kind = wire::FailureKind::kCrash;
  b.region = region < regions.size() ? regions[region].id : numbered("r", region);
  if (agent < modes_.size()) modes_[agent] = trace::Mode::kCrashed;
  return stamped(stamp, time_ms, agent, std::move(b));
}

OrderedJson TraceConverter::crash_event(std::uint32_t stamp, std::uint16_t agent, RegionId region,
                                        std::uint32_t time_ms) {
  return trace::to_json(crash(stamp, agent, region, time_ms));
}

void TraceConverter::absorb_stats(std::uint32_t stamp, const wire::Trace& t) {
  using K = wire::StatsKind;
  AgentCounters& c = counters_[t.agent];
  c.seen = true;
  c.stamp = stamp;
  const auto kind = static_cast<K>(t.request_id.value_or(0));
  const auto v = static_cast<std::uint64_t>(t.value < 0 ? 0 : t.value);
  const auto type_name = [&]() -> std::string {
    return t.other ? wire::to_string(static_cast<wire::MessageType>(*t.other)) : "unknown";
  };
  switch (kind) {
    case K::kSent:
      c.sent[type_name()] += v;
      break;
    case K::kReceived:
      c.received[type_name()] += v;
      break;
    case K::kDropped:
      c.dropped[t.other && *t.other < static_cast<std::uint16_t>(wire::DropReason::kCount)
                    ? wire::to_string(static_cast<wire::DropReason>(*t.other))
                    : "unknown"] += v;
      break;
    case K::kResent:
      c.resent = v;
      break;
    case K::kAllocations:
      c.allocations_after_boot = v;
      break;
    case K::kHandlerFallbacks:
      c.handler_fallbacks = v;
      break;
    case K::kHandlerBytes:
      c.handler_bytes = v;
      break;
    case K::kStepMicros:
      c.step_micros = v;
      break;
    case K::kSteps:
      c.steps = v;
      break;
    case K::kStepMicrosMax:
      c.step_micros_max = v;
      break;
    case K::kErrors:
      c.errors = v;
      break;
    case K::kConnectFailures:
      c.connect_failures = v;
      break;
    case K::kLinksLost:
      c.links_lost = v;
      break;
    case K::kForged:
      c.dropped["forged"] = v;  // refused by the agent core, a `forged` event each
      break;
    case K::kCount:
      break;
  }
}

trace::Event TraceConverter::stats(std::uint16_t agent) const {
  const AgentCounters& c = counters_.at(agent);
  const auto time_ms = ctx_.realtime ? c.stamp : static_cast<std::uint32_t>(c.stamp * ctx_.tick_ms);
  // Only counters that repeat exactly between identical lockstep runs: timings, connection
  // attempts and allocation counts go to summary.json.
  return stamped(c.stamp, time_ms, agent, trace::Stats{c.sent, c.received, c.dropped, c.resent});
}

OrderedJson TraceConverter::stats_event(std::uint16_t agent) const {
  return trace::to_json(stats(agent));
}

}  // namespace couplet::run
