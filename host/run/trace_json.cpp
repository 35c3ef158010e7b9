#include "host/run/trace_json.h"

#include <limits>

#include "firmware/core/agent.h"
#include "shared/wire/run_stats.h"

namespace couplet::run {
namespace {

const char* const kModeNames[] = {"normal", "requesting", "locked", "broken", "inheriting"};

// "p" + std::to_string(n) trips a GCC 12 -Wrestrict false positive; appending does not.
std::string numbered(const char* prefix, std::size_t n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

const char* mode_name(std::int32_t v) {
  return v >= 0 && v < 5 ? kModeNames[v] : "unknown";
}

}  // namespace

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
  modes_.assign(ctx_.agents.size(), "normal");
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
                                      std::uint16_t fallback) const {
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

OrderedJson TraceConverter::props(PropSet set) const {
  OrderedJson out = OrderedJson::array();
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

OrderedJson TraceConverter::agent_id(const std::optional<std::uint16_t>& a) const {
  if (!a) return nullptr;
  if (*a < ctx_.agents.size()) return ctx_.agents[*a].id;
  return numbered("agent", *a);
}

OrderedJson TraceConverter::common(std::uint32_t stamp, const wire::Trace& t,
                                   const char* event) const {
  OrderedJson j;
  const std::uint32_t tick = tick_of(stamp);
  j["tick"] = tick;
  j["t"] = ctx_.realtime ? t.time_ms / 1000.0 : tick * ctx_.tick_seconds;
  j["agent"] = t.agent < ctx_.agents.size() ? ctx_.agents[t.agent].id : numbered("agent", t.agent);
  j["event"] = event;
  return j;
}

std::optional<OrderedJson> TraceConverter::convert(std::uint32_t stamp, const wire::Trace& t) {
  using E = wire::TraceEvent;
  if (t.agent >= ctx_.agents.size()) return std::nullopt;
  if (t.event == E::kStats) {
    absorb_stats(stamp, t);
    return std::nullopt;
  }
  const std::uint16_t a = t.agent;
  const auto where = [&](OrderedJson& j) {
    j["region"] = region_of(a, t.product_state, t.region);
    j["state"] = t.product_state;
  };
  const auto with_q = [&](OrderedJson& j) {
    if (auto q = q_of(a, t.product_state)) j["q"] = *q;
  };
  const auto request = [&]() -> OrderedJson {
    return t.request_id ? OrderedJson(*t.request_id) : OrderedJson(nullptr);
  };
  const auto cost = [&]() -> OrderedJson {
    if (t.value == std::numeric_limits<std::int32_t>::max()) return nullptr;
    return t.value / 1000.0;
  };
  OrderedJson j;
  switch (t.event) {
    case E::kBoot:
      // Whatever it ran before a crash, a booted agent runs its own task in its own model —
      // unless it restarted in another group's workspace (value 2, props = that group), where it
      // stands in that group's product until it has walked back.
      models_[a] = ctx_.agents[a].model;
      model_names_[a] = ctx_.agents[a].group;
      if (t.value == 2 && t.props < ctx_.groups.size()) {
        models_[a] = ctx_.groups[t.props].model;
        model_names_[a] = group_name(t.props);
      }
      j = common(stamp, t, "boot");
      where(j);
      with_q(j);
      j["mode"] = "normal";
      j["model"] = model_names_[a];
      j["restart"] = t.value == 1 || t.value == 2;
      modes_[a] = "normal";
      break;
    case E::kPlan:
      j = common(stamp, t, "plan");
      j["gamma"] = request();
      j["length"] = t.value;
      break;
    case E::kArrive:
      j = common(stamp, t, "arrive");
      where(j);
      with_q(j);
      j["accepting"] = t.value == 1;
      break;
    case E::kDepart: {
      j = common(stamp, t, "depart");
      j["region"] = region_of(a, t.product_state, t.region);
      // `other` is the global region, right even when `next` is a state of the model this
      // agent is about to switch to (a bridge, docs/failures.md).
      if (t.other)
        j["to"] = region_of(a, std::numeric_limits<std::uint32_t>::max(), *t.other);
      else if (t.request_id)
        j["to"] = region_of(a, *t.request_id, t.region);
      j["state"] = t.product_state;
      j["next"] = request();
      break;
    }
    case E::kAccept:
      j = common(stamp, t, "accept");
      where(j);
      break;
    case E::kRequestSent:
    case E::kRequestResent:
      j = common(stamp, t, "request");
      // docs/trace-format.md's `region` of a request is the coupled region, which the event does
      // not carry; the requester's own state is still useful.
      j["state"] = t.product_state;
      j["request"] = request();
      j["props"] = props(t.props);
      j["te"] = t.value / 1000.0;
      j["resend"] = t.event == E::kRequestResent ? 1 : 0;
      break;
    case E::kBidSent:
      j = common(stamp, t, "bid");
      j["requester"] = agent_id(t.other);
      j["request"] = request();
      j["prop"] = prop(t.props);
      j["cost"] = cost();
      break;
    case E::kElected:
      j = common(stamp, t, "elected");
      where(j);
      j["requester"] = agent_id(t.other);
      j["request"] = request();
      j["prop"] = prop(t.props);
      j["cost"] = cost();
      break;
    case E::kReplySent:
      j = common(stamp, t, "reply");
      where(j);
      j["requester"] = agent_id(t.other);
      j["request"] = request();
      j["prop"] = prop(t.props);
      break;
    case E::kReplyReceived:
      j = common(stamp, t, "replied");
      where(j);
      j["helper"] = agent_id(t.other);
      j["request"] = request();
      j["prop"] = prop(t.props);
      break;
    case E::kWaitBegin:
      j = common(stamp, t, "wait");
      where(j);
      j["reason"] = t.value == firmware::kWaitLocked     ? "locked"
                    : t.value == firmware::kWaitElection ? "election"
                                                         : "replies";
      break;
    case E::kWaitEnd:
      j = common(stamp, t, "wait_end");
      where(j);
      break;
    case E::kConfirmSent:
      j = common(stamp, t, "confirm");
      where(j);
      j["request"] = request();
      j["props"] = props(t.props);
      break;
    case E::kConfirmReceived:
      j = common(stamp, t, "confirmed");
      where(j);
      j["requester"] = agent_id(t.other);
      j["request"] = request();
      break;
    case E::kUnlock:
      j = common(stamp, t, "unlock");
      where(j);
      if (t.value == 1) {
        j["reason"] = "requester_failed";
        j["requester"] = agent_id(t.other);
      } else {
        j["reason"] = "confirmed";
      }
      break;
    case E::kUnlockTimeout:
      j = common(stamp, t, "unlock");
      where(j);
      j["reason"] = "timeout";
      break;
    case E::kMode:
      j = common(stamp, t, "mode");
      where(j);
      j["mode"] = mode_name(t.value);
      j["previous"] = modes_[a];
      modes_[a] = mode_name(t.value);
      break;
    case E::kBreak:
      j = common(stamp, t, "break");
      where(j);
      j["kind"] = "break";
      j["failure"] = request();
      break;
    case E::kRepair:
      j = common(stamp, t, "repair");
      where(j);
      j["kind"] = t.value == 1 ? "crash" : "break";
      // A restarted agent does not know its failure's id (0): no id is 0, (tick << 8) | agent.
      j["failure"] =
          t.request_id && *t.request_id != 0 ? OrderedJson(*t.request_id) : OrderedJson(nullptr);
      break;
    case E::kWarningSent:
    case E::kWarningReceived:
      j = common(stamp, t, "warning");
      where(j);
      j["failed"] = agent_id(t.other);
      j["failure"] = request();
      j["kind"] = t.value == 1 ? "crash" : "break";
      j["sent"] = t.event == E::kWarningSent;
      break;
    case E::kInheritBid:
      j = common(stamp, t, "inherit_bid");
      where(j);
      j["failed"] = agent_id(t.other);
      j["failure"] = request();
      j["cost"] = cost();
      break;
    case E::kInherit:
      j = common(stamp, t, "inherit");
      where(j);
      j["failed"] = agent_id(t.other);
      j["task"] = agent_id(t.other);
      j["failure"] = request();
      j["cost"] = cost();
      j["model"] = group_name(t.props);
      break;
    case E::kModel: {
      // From here on this agent's states are states of that group's product.
      const std::uint64_t g = t.props;
      models_[a] = g < ctx_.groups.size() ? ctx_.groups[g].model : nullptr;
      model_names_[a] = group_name(g);
      j = common(stamp, t, "model");
      where(j);
      with_q(j);
      j["model"] = model_names_[a];
      j["task"] = agent_id(t.other);
      break;
    }
    case E::kReturn:
      j = common(stamp, t, "return");
      where(j);
      j["failure"] =
          t.request_id && *t.request_id != 0 ? OrderedJson(*t.request_id) : OrderedJson(nullptr);
      j["role"] = t.value == 1 ? "inheritor" : "repaired";
      j["repaired"] = t.value == 1 ? agent_id(t.other) : agent_id(t.other.value_or(a));
      j["model"] = ctx_.agents[a].group;
      break;
    case E::kPeerUp:
    case E::kPeerLost:
      j = common(stamp, t, t.event == E::kPeerUp ? "peer_up" : "peer_lost");
      j["peer"] = agent_id(t.other);
      j["reason"] = t.event == E::kPeerUp ? "connected" : "closed";
      break;
    case E::kFrameDropped:
      j = common(stamp, t, "dropped");
      j["peer"] = agent_id(t.other);
      j["reason"] = t.value >= 0 && t.value < static_cast<std::int32_t>(wire::DropReason::kCount)
                        ? wire::to_string(static_cast<wire::DropReason>(t.value))
                        : "unknown";
      j["count"] = t.request_id.value_or(1);
      break;
    default:
      j = common(stamp, t, wire::to_string(t.event));
      where(j);
      if (t.other) j["other"] = *t.other;
      if (t.request_id) j["request"] = *t.request_id;
      if (t.props != 0) j["props"] = props(t.props);
      j["value"] = t.value;
      break;
  }
  return j;
}

OrderedJson TraceConverter::crash_event(std::uint32_t stamp, std::uint16_t agent,
                                        std::uint16_t region, std::uint32_t time_ms) {
  wire::Trace t;
  t.agent = agent;
  t.time_ms = time_ms;
  OrderedJson j = common(stamp, t, "crash");
  j["kind"] = "crash";
  j["failure"] = nullptr;
  const auto& regions = ctx_.scenario->workspace.regions;
  j["region"] = region < regions.size() ? regions[region].id : numbered("r", region);
  if (agent < modes_.size()) modes_[agent] = "crashed";
  return j;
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
    case K::kCount:
      break;
  }
}

OrderedJson TraceConverter::stats_event(std::uint16_t agent) const {
  const AgentCounters& c = counters_.at(agent);
  wire::Trace t;
  t.agent = agent;
  t.time_ms = ctx_.realtime ? c.stamp : static_cast<std::uint32_t>(c.stamp * ctx_.tick_ms);
  OrderedJson j = common(c.stamp, t, "stats");
  // Only counters that repeat exactly between identical lockstep runs: timings, connection
  // attempts and allocation counts go to summary.json.
  j["sent"] = c.sent;
  j["received"] = c.received;
  j["dropped"] = c.dropped;
  j["resent"] = c.resent;
  return j;
}

}  // namespace couplet::run
