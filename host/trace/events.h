// The events of RUNDIR/trace.jsonl as types (docs/trace-format.md): one struct per JSON `event`
// name, each listing its fields in the order they are written. Every line also has a `tick`, a
// time `t` and an `agent` (Event). Readers parse once (parse.h) and std::visit the Body.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <variant>
#include <vector>

#include "host/trace/schema.h"

namespace couplet::trace {

// `boot`: an agent booted (its first boot, or a restart after a crash).
struct Boot {
  static constexpr std::string_view kName = "boot";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::uint32_t> q;
  Mode mode = Mode::kNormal;
  std::string model;
  bool restart = false;
  static constexpr auto fields() {
    return std::tuple{required("region", &Boot::region), required("state", &Boot::state),
                      optional("q", &Boot::q),           required("mode", &Boot::mode),
                      required("model", &Boot::model),   required("restart", &Boot::restart)};
  }
  bool operator==(const Boot&) const = default;
};

// `plan`: the agent planned its lasso.
struct Plan {
  static constexpr std::string_view kName = "plan";
  std::optional<std::uint32_t> gamma;
  std::int32_t length = 0;
  static constexpr auto fields() {
    return std::tuple{nullable("gamma", &Plan::gamma), required("length", &Plan::length)};
  }
  bool operator==(const Plan&) const = default;
};

// `arrive`: the agent arrived at a region.
struct Arrive {
  static constexpr std::string_view kName = "arrive";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::uint32_t> q;
  bool accepting = false;
  static constexpr auto fields() {
    return std::tuple{required("region", &Arrive::region), required("state", &Arrive::state),
                      optional("q", &Arrive::q), required("accepting", &Arrive::accepting)};
  }
  bool operator==(const Arrive&) const = default;
};

// `depart`: the agent left a region.
struct Depart {
  static constexpr std::string_view kName = "depart";
  std::string region;
  std::optional<std::string> to;
  std::uint32_t state = 0;
  std::optional<std::uint32_t> next;
  static constexpr auto fields() {
    return std::tuple{required("region", &Depart::region), optional("to", &Depart::to),
                      required("state", &Depart::state), nullable("next", &Depart::next)};
  }
  bool operator==(const Depart&) const = default;
};

// `accept`: the agent visited an accepting product state (e.g. a delivery).
struct Accept {
  static constexpr std::string_view kName = "accept";
  std::string region;
  std::uint32_t state = 0;
  static constexpr auto fields() {
    return std::tuple{required("region", &Accept::region), required("state", &Accept::state)};
  }
  bool operator==(const Accept&) const = default;
};

// `request`: the agent sent (or re-sent) a Request for help before a couple-edge.
struct Request {
  static constexpr std::string_view kName = "request";
  std::uint32_t state = 0;
  std::optional<std::uint32_t> request;
  std::vector<std::string> props;
  double te = 0.0;
  std::int32_t resend = 0;
  static constexpr auto fields() {
    return std::tuple{required("state", &Request::state), nullable("request", &Request::request),
                      required("props", &Request::props), required("te", &Request::te),
                      required("resend", &Request::resend)};
  }
  bool operator==(const Request&) const = default;
};

// `bid`: the agent bid to serve a request.
struct Bid {
  static constexpr std::string_view kName = "bid";
  std::optional<std::string> requester;
  std::optional<std::uint32_t> request;
  std::string prop;
  std::optional<double> cost;
  static constexpr auto fields() {
    return std::tuple{nullable("requester", &Bid::requester), nullable("request", &Bid::request),
                      required("prop", &Bid::prop), nullable("cost", &Bid::cost)};
  }
  bool operator==(const Bid&) const = default;
};

// `elected`: the agent won the election for a request's proposition and is locked.
struct Elected {
  static constexpr std::string_view kName = "elected";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> requester;
  std::optional<std::uint32_t> request;
  std::string prop;
  std::optional<double> cost;
  static constexpr auto fields() {
    return std::tuple{
        required("region", &Elected::region),       required("state", &Elected::state),
        nullable("requester", &Elected::requester), nullable("request", &Elected::request),
        required("prop", &Elected::prop),           nullable("cost", &Elected::cost)};
  }
  bool operator==(const Elected&) const = default;
};

// `reply`: a helper at the providing region sent its Reply.
struct Reply {
  static constexpr std::string_view kName = "reply";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> requester;
  std::optional<std::uint32_t> request;
  std::string prop;
  static constexpr auto fields() {
    return std::tuple{required("region", &Reply::region), required("state", &Reply::state),
                      nullable("requester", &Reply::requester),
                      nullable("request", &Reply::request), required("prop", &Reply::prop)};
  }
  bool operator==(const Reply&) const = default;
};

// `replied`: a requester received a Reply.
struct Replied {
  static constexpr std::string_view kName = "replied";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> helper;
  std::optional<std::uint32_t> request;
  std::string prop;
  static constexpr auto fields() {
    return std::tuple{required("region", &Replied::region), required("state", &Replied::state),
                      nullable("helper", &Replied::helper), nullable("request", &Replied::request),
                      required("prop", &Replied::prop)};
  }
  bool operator==(const Replied&) const = default;
};

// `wait`: the agent stands still.
struct Wait {
  static constexpr std::string_view kName = "wait";
  std::string region;
  std::uint32_t state = 0;
  wire::WaitReason reason{};
  static constexpr auto fields() {
    return std::tuple{required("region", &Wait::region), required("state", &Wait::state),
                      required("reason", &Wait::reason)};
  }
  bool operator==(const Wait&) const = default;
};

// `wait_end`: the agent stopped waiting.
struct WaitEnd {
  static constexpr std::string_view kName = "wait_end";
  std::string region;
  std::uint32_t state = 0;
  static constexpr auto fields() {
    return std::tuple{required("region", &WaitEnd::region), required("state", &WaitEnd::state)};
  }
  bool operator==(const WaitEnd&) const = default;
};

// `confirm`: a requester sent its Confirm (it crossed the couple-edge).
struct Confirm {
  static constexpr std::string_view kName = "confirm";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::uint32_t> request;
  std::vector<std::string> props;
  static constexpr auto fields() {
    return std::tuple{required("region", &Confirm::region), required("state", &Confirm::state),
                      nullable("request", &Confirm::request), required("props", &Confirm::props)};
  }
  bool operator==(const Confirm&) const = default;
};

// `confirmed`: a helper received the Confirm.
struct Confirmed {
  static constexpr std::string_view kName = "confirmed";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> requester;
  std::optional<std::uint32_t> request;
  static constexpr auto fields() {
    return std::tuple{required("region", &Confirmed::region), required("state", &Confirmed::state),
                      nullable("requester", &Confirmed::requester),
                      nullable("request", &Confirmed::request)};
  }
  bool operator==(const Confirmed&) const = default;
};

// `unlock`: a locked helper let go.
struct Unlock {
  static constexpr std::string_view kName = "unlock";
  std::string region;
  std::uint32_t state = 0;
  wire::UnlockReason reason{};
  std::optional<std::string> requester;
  static constexpr auto fields() {
    return std::tuple{required("region", &Unlock::region), required("state", &Unlock::state),
                      required("reason", &Unlock::reason),
                      optional("requester", &Unlock::requester)};
  }
  bool operator==(const Unlock&) const = default;
};

// `mode`: the agent's mode changed.
struct ModeChange {
  static constexpr std::string_view kName = "mode";
  std::string region;
  std::uint32_t state = 0;
  Mode mode = Mode::kNormal;
  Mode previous = Mode::kNormal;
  static constexpr auto fields() {
    return std::tuple{required("region", &ModeChange::region),
                      required("state", &ModeChange::state), required("mode", &ModeChange::mode),
                      required("previous", &ModeChange::previous)};
  }
  bool operator==(const ModeChange&) const = default;
};

// `break`: the agent broke down (it stays where it is until repaired).
struct Break {
  static constexpr std::string_view kName = "break";
  std::string region;
  std::uint32_t state = 0;
  wire::FailureKind kind{};
  std::optional<std::uint32_t> failure;
  static constexpr auto fields() {
    return std::tuple{required("region", &Break::region), required("state", &Break::state),
                      required("kind", &Break::kind), nullable("failure", &Break::failure)};
  }
  bool operator==(const Break&) const = default;
};

// `repair`: the agent was repaired.
struct Repair {
  static constexpr std::string_view kName = "repair";
  std::string region;
  std::uint32_t state = 0;
  wire::FailureKind kind{};
  std::optional<std::uint32_t> failure;
  static constexpr auto fields() {
    return std::tuple{required("region", &Repair::region), required("state", &Repair::state),
                      required("kind", &Repair::kind), nullable("failure", &Repair::failure)};
  }
  bool operator==(const Repair&) const = default;
};

// `warning`: a Warning about a failed agent was sent or received.
struct Warning {
  static constexpr std::string_view kName = "warning";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> failed;
  std::optional<std::uint32_t> failure;
  wire::FailureKind kind{};
  bool sent = false;
  static constexpr auto fields() {
    return std::tuple{required("region", &Warning::region), required("state", &Warning::state),
                      nullable("failed", &Warning::failed), nullable("failure", &Warning::failure),
                      required("kind", &Warning::kind),     required("sent", &Warning::sent)};
  }
  bool operator==(const Warning&) const = default;
};

// `inherit_bid`: the agent bid to inherit a failed agent's task.
struct InheritBid {
  static constexpr std::string_view kName = "inherit_bid";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> failed;
  std::optional<std::uint32_t> failure;
  std::optional<double> cost;
  static constexpr auto fields() {
    return std::tuple{
        required("region", &InheritBid::region), required("state", &InheritBid::state),
        nullable("failed", &InheritBid::failed), nullable("failure", &InheritBid::failure),
        nullable("cost", &InheritBid::cost)};
  }
  bool operator==(const InheritBid&) const = default;
};

// `inherit`: the agent won and takes over a failed agent's task.
struct Inherit {
  static constexpr std::string_view kName = "inherit";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> failed;
  std::optional<std::string> task;
  std::optional<std::uint32_t> failure;
  std::optional<double> cost;
  std::string model;
  static constexpr auto fields() {
    return std::tuple{required("region", &Inherit::region),   required("state", &Inherit::state),
                      nullable("failed", &Inherit::failed),   nullable("task", &Inherit::task),
                      nullable("failure", &Inherit::failure), nullable("cost", &Inherit::cost),
                      required("model", &Inherit::model)};
  }
  bool operator==(const Inherit&) const = default;
};

// `model`: from here on the agent's states are states of another group's product.
struct ModelSwitch {
  static constexpr std::string_view kName = "model";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::uint32_t> q;
  std::string model;
  std::optional<std::string> task;
  static constexpr auto fields() {
    return std::tuple{required("region", &ModelSwitch::region),
                      required("state", &ModelSwitch::state), optional("q", &ModelSwitch::q),
                      required("model", &ModelSwitch::model), nullable("task", &ModelSwitch::task)};
  }
  bool operator==(const ModelSwitch&) const = default;
};

// `return`: an inheritance ends: the repaired agent takes its task back.
struct Return {
  static constexpr std::string_view kName = "return";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::uint32_t> failure;
  wire::ReturnRole role{};
  std::optional<std::string> repaired;
  std::string model;
  static constexpr auto fields() {
    return std::tuple{required("region", &Return::region),     required("state", &Return::state),
                      nullable("failure", &Return::failure),   required("role", &Return::role),
                      nullable("repaired", &Return::repaired), required("model", &Return::model)};
  }
  bool operator==(const Return&) const = default;
};

// `fault`: the agent core met its first error; the agent stops after this step.
struct Fault {
  static constexpr std::string_view kName = "fault";
  std::string region;
  std::uint32_t state = 0;
  wire::FaultSite site{};
  Status status{};
  static constexpr auto fields() {
    return std::tuple{required("region", &Fault::region), required("state", &Fault::state),
                      required("site", &Fault::site), required("status", &Fault::status)};
  }
  bool operator==(const Fault&) const = default;
};

// `peer_up`: a link to a peer came up.
struct PeerUp {
  static constexpr std::string_view kName = "peer_up";
  std::optional<std::string> peer;
  PeerReason reason{};
  static constexpr auto fields() {
    return std::tuple{nullable("peer", &PeerUp::peer), required("reason", &PeerUp::reason)};
  }
  bool operator==(const PeerUp&) const = default;
};

// `peer_lost`: a link to a peer was lost.
struct PeerLost {
  static constexpr std::string_view kName = "peer_lost";
  std::optional<std::string> peer;
  PeerReason reason{};
  static constexpr auto fields() {
    return std::tuple{nullable("peer", &PeerLost::peer), required("reason", &PeerLost::reason)};
  }
  bool operator==(const PeerLost&) const = default;
};

// `dropped`: frames from a peer were refused.
struct Dropped {
  static constexpr std::string_view kName = "dropped";
  std::optional<std::string> peer;
  wire::DropReason reason{};
  std::uint32_t count = 0;
  static constexpr auto fields() {
    return std::tuple{nullable("peer", &Dropped::peer), required("reason", &Dropped::reason),
                      required("count", &Dropped::count)};
  }
  bool operator==(const Dropped&) const = default;
};

// `crash`: the host crashed the agent (an injected failure).
struct Crash {
  static constexpr std::string_view kName = "crash";
  wire::FailureKind kind{};
  std::optional<std::uint32_t> failure;
  std::string region;
  static constexpr auto fields() {
    return std::tuple{required("kind", &Crash::kind), nullable("failure", &Crash::failure),
                      required("region", &Crash::region)};
  }
  bool operator==(const Crash&) const = default;
};

// `stats`: the agent's end-of-run counters.
struct Stats {
  static constexpr std::string_view kName = "stats";
  Counts sent;
  Counts received;
  Counts dropped;
  std::uint64_t resent = 0;
  static constexpr auto fields() {
    return std::tuple{required("sent", &Stats::sent), required("received", &Stats::received),
                      required("dropped", &Stats::dropped), required("resent", &Stats::resent)};
  }
  bool operator==(const Stats&) const = default;
};

// `forged`: the agent refused a peer message naming another agent than its sender, or claiming
// what the protocol never lets its sender claim (docs/failures.md, "Refused messages").
struct Forged {
  static constexpr std::string_view kName = "forged";
  std::string region;
  std::uint32_t state = 0;
  std::optional<std::string> from;
  std::optional<std::string> claimed;
  std::string message;
  wire::ForgedReason reason{};
  static constexpr auto fields() {
    return std::tuple{required("region", &Forged::region),   required("state", &Forged::state),
                      nullable("from", &Forged::from),       nullable("claimed", &Forged::claimed),
                      required("message", &Forged::message), required("reason", &Forged::reason)};
  }
  bool operator==(const Forged&) const = default;
};

// `run`: the first line of every trace, the host's (its `agent` is empty): the run it records.
struct Run {
  static constexpr std::string_view kName = "run";
  std::string scenario;
  std::optional<std::string> digest;
  std::string clock;
  std::uint32_t ticks = 0;
  std::uint32_t agents = 0;
  static constexpr auto fields() {
    return std::tuple{required("scenario", &Run::scenario), nullable("digest", &Run::digest),
                      required("clock", &Run::clock), required("ticks", &Run::ticks),
                      required("agents", &Run::agents)};
  }
  bool operator==(const Run&) const = default;
};

// `loss`: trace events or messages of the agent were lost (not sent, not recorded).
struct Loss {
  static constexpr std::string_view kName = "loss";
  wire::LossKind what{};
  std::uint32_t count = 0;
  static constexpr auto fields() {
    return std::tuple{required("what", &Loss::what), required("count", &Loss::count)};
  }
  bool operator==(const Loss&) const = default;
};

// `end`: the last line of a trace whose run ended (a killed run has none), the host's.
struct End {
  static constexpr std::string_view kName = "end";
  std::uint32_t ticks = 0;
  bool booted = false;
  bool ok = false;
  Counts lost;
  static constexpr auto fields() {
    return std::tuple{required("ticks", &End::ticks), required("booted", &End::booted),
                      required("ok", &End::ok), required("lost", &End::lost)};
  }
  bool operator==(const End&) const = default;
};

using Body = std::variant<Boot, Plan, Arrive, Depart, Accept, Request, Bid, Elected, Reply, Replied,
                          Wait, WaitEnd, Confirm, Confirmed, Unlock, ModeChange, Break, Repair,
                          Warning, InheritBid, Inherit, ModelSwitch, Return, Fault, PeerUp,
                          PeerLost, Dropped, Crash, Stats, Forged, Run, Loss, End>;

// One line of trace.jsonl.
struct Event {
  std::uint32_t tick = 0;  // lockstep tick (in realtime: time_ms / tick_ms)
  double t = 0.0;          // seconds since the start of the run
  std::string agent;       // the agent's id
  Body body;
  bool operator==(const Event&) const = default;
};

// The JSON `event` name of a body.
[[nodiscard]] std::string_view event_name(const Body& body);

// Overloaded lambdas for std::visit.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace couplet::trace
