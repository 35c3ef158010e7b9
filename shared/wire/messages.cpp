#include "shared/wire/messages.h"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <type_traits>

#include "shared/wire/bytes.h"
#include "shared/wire/frame.h"

namespace couplet::wire {
namespace {

// One field list per message drives both the encoder (Writer, const message) and the decoder
// (Reader, mutable message), so the two cannot disagree about the layout.
template <class M, class T>
concept Is = std::same_as<std::remove_const_t<M>, T>;

template <class IO, class M>
requires Is<M, Hello> Status fields(IO& io, M& m) {
  io.num(m.agent);
  io.raw(m.ephemeral);
  io.num(m.role);
  io.num(m.flags);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, HelloAck> Status fields(IO& io, M& m) {
  io.num(m.agent);
  io.raw(m.ephemeral);
  io.raw(m.proof);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, HelloProof> Status fields(IO& io, M& m) {
  io.num(m.agent);
  io.raw(m.proof);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Heartbeat> Status fields(IO& io, M& m) {
  io.num(m.product_state);
  io.num(m.region);
  io.num(m.mode);
  io.num(m.group);
  io.num(m.task);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Request> Status fields(IO& io, M& m) {
  io.num(m.request_id);
  io.num(m.requester);
  io.num(m.chi);
  io.num(m.region);
  io.num(m.buchi_state);
  io.num(m.product_state);
  io.num(m.t_e_ms);
  io.num(m.resend_count);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Bid> Status fields(IO& io, M& m) {
  io.num(m.request_id);
  io.num(m.requester);
  io.num(m.proposition);
  io.num(m.cost);
  io.num(m.bidder);
  io.num(m.flags);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Reply> Status fields(IO& io, M& m) {
  io.num(m.helper);
  io.num(m.requester);
  io.num(m.request_id);
  io.num(m.proposition);
  return Status::kOk;
}

// A bounded list: a count of type Count, then the elements.
template <class Count, class E, std::size_t N, class Elem>
Status list(Writer& w, const FixedVector<E, N>& v, Elem elem) {
  static_assert(N <= std::numeric_limits<Count>::max());
  w.num(static_cast<Count>(v.size()));
  for (const E& e : v) elem(w, e);
  return Status::kOk;
}
template <class Count, class E, std::size_t N, class Elem>
Status list(Reader& r, FixedVector<E, N>& v, Elem elem) {
  Count n = 0;
  r.num(n);
  if (r.truncated()) return Status::kTruncated;
  if (n > N) return Status::kOversized;
  v.clear();
  for (Count i = 0; i < n; ++i) {
    E e{};
    elem(r, e);
    if (r.truncated()) return Status::kTruncated;
    COUPLET_TRY(v.push_back(e));
  }
  return Status::kOk;
}

template <class IO, class M>
requires Is<M, Confirm> Status fields(IO& io, M& m) {
  io.num(m.requester);
  io.num(m.request_id);
  io.num(m.propositions);
  return list<std::uint8_t>(io, m.helpers, [](auto& f, auto& h) { f.num(h); });
}
template <class IO, class M>
requires Is<M, Warning> Status fields(IO& io, M& m) {
  io.num(m.failure_id);
  io.num(m.failed_agent);
  io.num(m.reporter);
  io.num(m.kind);
  io.num(m.group);
  io.num(m.product_state);
  io.num(m.region);
  io.num(m.capacity_mask);
  io.num(m.task);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Inherit> Status fields(IO& io, M& m) {
  io.num(m.failure_id);
  io.num(m.inheritor);
  io.num(m.cost);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Return> Status fields(IO& io, M& m) {
  io.num(m.failure_id);
  io.num(m.agent);
  io.num(m.product_state);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Start> Status fields(IO& io, M& m) {
  io.num(m.start_time_ms);
  io.num(m.clock);
  io.num(m.seed);
  io.num(m.scale_milli);
  io.num(m.tick_ms);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Tick> Status fields(IO& io, M& m) {
  io.num(m.t);
  io.num(m.expected);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, TickDone> Status fields(IO& io, M& m) {
  io.num(m.t);
  return list<std::uint16_t>(io, m.sent, [](auto& f, auto& pc) {
    f.num(pc.peer);
    f.num(pc.count);
  });
}
template <class IO, class M>
requires(Is<M, Break> || Is<M, Repair>) Status fields(IO& io, M& m) {
  io.num(m.agent);
  return Status::kOk;
}
template <class IO, class M>
requires Is<M, Stop> Status fields(IO&, M&) {
  return Status::kOk;
}

constexpr std::uint8_t kTraceHasOther = 0x01;
constexpr std::uint8_t kTraceHasRequest = 0x02;

Status fields(Writer& w, const Trace& m) {
  const auto present = static_cast<std::uint8_t>((m.other ? kTraceHasOther : 0) |
                                                 (m.request_id ? kTraceHasRequest : 0));
  w.num(m.time_ms);
  w.num(m.agent);
  w.num(m.event);
  w.num(present);
  w.num(m.region);
  w.num(m.product_state);
  w.num(m.other.value_or(0));
  w.num(m.request_id.value_or(0));
  w.num(m.props);
  w.num(m.value);
  return Status::kOk;
}
Status fields(Reader& r, Trace& m) {
  std::uint8_t present = 0;
  std::uint16_t other = 0;
  std::uint32_t request_id = 0;
  r.num(m.time_ms);
  r.num(m.agent);
  r.num(m.event);
  r.num(present);
  r.num(m.region);
  r.num(m.product_state);
  r.num(other);
  r.num(request_id);
  r.num(m.props);
  r.num(m.value);
  if (r.truncated()) return Status::kTruncated;
  // An absent field must be zero: otherwise two byte strings would decode to the same event.
  if ((present & ~(kTraceHasOther | kTraceHasRequest)) != 0) return Status::kCorrupt;
  if ((present & kTraceHasOther) != 0) {
    m.other = other;
  } else if (other != 0) {
    return Status::kCorrupt;
  }
  if ((present & kTraceHasRequest) != 0) {
    m.request_id = request_id;
  } else if (request_id != 0) {
    return Status::kCorrupt;
  }
  return Status::kOk;
}

// Domains of the fields. Each returns kOk or kCorrupt.
bool agent_ok(std::uint16_t a) {
  return a < kMaxAgents;
}
bool agent_or_host_ok(std::uint16_t a) {
  return a < kMaxAgents || a == kHostSender;
}
bool product_ok(std::uint32_t s) {
  return s < kMaxProductStates;
}
bool prop_ok(std::uint8_t p) {
  return p < kMaxPropositions;
}
bool region_ok(RegionId r) {
  return r < kMaxWorkspaceRegions;
}
bool group_ok(std::uint8_t g) {
  return g < kMaxGroups;
}
bool groups_ok(std::uint32_t mask) {
  static_assert(kMaxGroups < 32);
  return (mask >> kMaxGroups) == 0;
}
Status ok_if(bool b) {
  return b ? Status::kOk : Status::kCorrupt;
}

Status check(const Hello& m) {
  const bool role_ok = (m.role == Role::kAgent && agent_ok(m.agent)) ||
                       (m.role == Role::kHost && m.agent == kHostSender);
  return ok_if(role_ok && (m.flags & ~kHelloRestarted) == 0);
}
Status check(const HelloAck& m) {
  return ok_if(agent_or_host_ok(m.agent));
}
Status check(const HelloProof& m) {
  return ok_if(agent_or_host_ok(m.agent));
}
Status check(const Heartbeat& m) {
  return ok_if(product_ok(m.product_state) && region_ok(m.region) && m.mode <= Mode::kInheriting &&
               group_ok(m.group) && agent_ok(m.task));
}
Status check(const Request& m) {
  return ok_if(agent_ok(m.requester) && m.chi != 0 && region_ok(m.region) &&
               m.buchi_state < kMaxBuchiStates && product_ok(m.product_state));
}
Status check(const Bid& m) {
  return ok_if(agent_ok(m.requester) && agent_ok(m.bidder) && prop_ok(m.proposition) &&
               (m.flags & ~kBidAlreadyServing) == 0);
}
Status check(const Reply& m) {
  return ok_if(agent_ok(m.helper) && agent_ok(m.requester) && prop_ok(m.proposition));
}
Status check(const Confirm& m) {
  if (!agent_ok(m.requester) || m.propositions == 0) return Status::kCorrupt;
  for (std::uint16_t h : m.helpers)
    if (!agent_ok(h)) return Status::kCorrupt;
  return Status::kOk;
}
Status check(const Warning& m) {
  const bool kind_ok = (m.kind == FailureKind::kBreak && m.reporter == m.failed_agent) ||
                       (m.kind == FailureKind::kCrash && m.reporter != m.failed_agent);
  return ok_if(agent_ok(m.failed_agent) && agent_ok(m.reporter) && kind_ok && group_ok(m.group) &&
               product_ok(m.product_state) && region_ok(m.region) && groups_ok(m.capacity_mask) &&
               agent_ok(m.task));
}
Status check(const Inherit& m) {
  return ok_if(agent_ok(m.inheritor));
}
Status check(const Return& m) {
  return ok_if(agent_ok(m.agent) && product_ok(m.product_state));
}
Status check(const Start& m) {
  return ok_if(m.clock <= ClockMode::kRealtime && m.scale_milli > 0 && m.tick_ms > 0);
}
Status check(const Tick&) {
  return Status::kOk;
}
Status check(const TickDone& m) {
  for (std::size_t i = 0; i < m.sent.size(); ++i) {
    if (!agent_ok(m.sent[i].peer)) return Status::kCorrupt;
    if (i > 0 && m.sent[i - 1].peer >= m.sent[i].peer) return Status::kCorrupt;
  }
  return Status::kOk;
}
Status check(const Break& m) {
  return ok_if(agent_ok(m.agent));
}
Status check(const Repair& m) {
  return ok_if(agent_ok(m.agent));
}
Status check(const Stop&) {
  return Status::kOk;
}
Status check(const Trace& m) {
  return ok_if(agent_ok(m.agent) && m.event < TraceEvent::kCount && region_ok(m.region) &&
               product_ok(m.product_state) && (!m.other || agent_ok(*m.other)));
}

template <class T>
Result<Message> decode_as(std::span<const std::uint8_t> payload) {
  T m{};
  Reader r(payload);
  COUPLET_TRY(fields(r, m));
  COUPLET_TRY(r.finish());
  COUPLET_TRY(check(m));
  return Message{std::in_place_type<T>, m};
}

// The largest payload of every type fits a frame.
constexpr std::size_t kLargestPayload = 6 + 4 * kMaxTickDonePeers;
static_assert(kLargestPayload <= kMaxPayload);
static_assert(15 + 2 * kMaxConfirmHelpers <= kMaxPayload);

}  // namespace

bool Confirm::operator==(const Confirm& o) const {
  return requester == o.requester && request_id == o.request_id && propositions == o.propositions &&
         std::ranges::equal(helpers.span(), o.helpers.span());
}

bool TickDone::operator==(const TickDone& o) const {
  return t == o.t && std::ranges::equal(sent.span(), o.sent.span());
}

std::int32_t to_fixed_cost(double cost) {
  constexpr double kMax = std::numeric_limits<std::int32_t>::max();
  constexpr double kMin = std::numeric_limits<std::int32_t>::min();
  if (std::isnan(cost)) return std::numeric_limits<std::int32_t>::max();
  const double scaled = std::round(cost * kCostScale);
  if (scaled >= kMax) return std::numeric_limits<std::int32_t>::max();
  if (scaled <= kMin) return std::numeric_limits<std::int32_t>::min();
  return static_cast<std::int32_t>(scaled);
}

bool is_known_type(std::uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello:
    case MessageType::kHelloAck:
    case MessageType::kHelloProof:
    case MessageType::kHeartbeat:
    case MessageType::kRequest:
    case MessageType::kBid:
    case MessageType::kReply:
    case MessageType::kConfirm:
    case MessageType::kWarning:
    case MessageType::kInherit:
    case MessageType::kReturn:
    case MessageType::kStart:
    case MessageType::kTick:
    case MessageType::kTickDone:
    case MessageType::kBreak:
    case MessageType::kRepair:
    case MessageType::kStop:
    case MessageType::kTrace:
      return true;
  }
  return false;
}

const char* to_string(MessageType type) {
  switch (type) {
    case MessageType::kHello:
      return "hello";
    case MessageType::kHelloAck:
      return "hello_ack";
    case MessageType::kHelloProof:
      return "hello_proof";
    case MessageType::kHeartbeat:
      return "heartbeat";
    case MessageType::kRequest:
      return "request";
    case MessageType::kBid:
      return "bid";
    case MessageType::kReply:
      return "reply";
    case MessageType::kConfirm:
      return "confirm";
    case MessageType::kWarning:
      return "warning";
    case MessageType::kInherit:
      return "inherit";
    case MessageType::kReturn:
      return "return";
    case MessageType::kStart:
      return "start";
    case MessageType::kTick:
      return "tick";
    case MessageType::kTickDone:
      return "tick_done";
    case MessageType::kBreak:
      return "break";
    case MessageType::kRepair:
      return "repair";
    case MessageType::kStop:
      return "stop";
    case MessageType::kTrace:
      return "trace";
  }
  return "unknown";
}

const char* to_string(TraceEvent event) {
  switch (event) {
    case TraceEvent::kBoot:
      return "boot";
    case TraceEvent::kPlan:
      return "plan";
    case TraceEvent::kArrive:
      return "arrive";
    case TraceEvent::kDepart:
      return "depart";
    case TraceEvent::kAccept:
      return "accept";
    case TraceEvent::kRequestSent:
      return "request_sent";
    case TraceEvent::kRequestResent:
      return "request_resent";
    case TraceEvent::kRequestReceived:
      return "request_received";
    case TraceEvent::kBidSent:
      return "bid_sent";
    case TraceEvent::kElected:
      return "elected";
    case TraceEvent::kReplySent:
      return "reply_sent";
    case TraceEvent::kReplyReceived:
      return "reply_received";
    case TraceEvent::kWaitBegin:
      return "wait_begin";
    case TraceEvent::kWaitEnd:
      return "wait_end";
    case TraceEvent::kCross:
      return "cross";
    case TraceEvent::kConfirmSent:
      return "confirm_sent";
    case TraceEvent::kConfirmReceived:
      return "confirm_received";
    case TraceEvent::kUnlock:
      return "unlock";
    case TraceEvent::kUnlockTimeout:
      return "unlock_timeout";
    case TraceEvent::kWarningSent:
      return "warning_sent";
    case TraceEvent::kWarningReceived:
      return "warning_received";
    case TraceEvent::kInherit:
      return "inherit";
    case TraceEvent::kReturn:
      return "return";
    case TraceEvent::kBreak:
      return "break";
    case TraceEvent::kRepair:
      return "repair";
    case TraceEvent::kPeerUp:
      return "peer_up";
    case TraceEvent::kPeerLost:
      return "peer_lost";
    case TraceEvent::kFrameDropped:
      return "frame_dropped";
    case TraceEvent::kStop:
      return "stop";
    case TraceEvent::kMode:
      return "mode";
    case TraceEvent::kStats:
      return "stats";
    case TraceEvent::kInheritBid:
      return "inherit_bid";
    case TraceEvent::kModel:
      return "model";
    case TraceEvent::kFault:
      return "fault";
    case TraceEvent::kForged:
      return "forged";
    case TraceEvent::kLoss:
      return "loss";
    case TraceEvent::kCount:
      break;
  }
  return "unknown";
}

MessageType type_of(const Message& message) {
  return std::visit([](const auto& m) { return std::remove_cvref_t<decltype(m)>::kType; }, message);
}

Status validate(const Message& message) {
  return std::visit([](const auto& m) { return check(m); }, message);
}

Result<std::size_t> encode(const Message& message, std::span<std::uint8_t> out) {
  if (validate(message) != Status::kOk) return Status::kInvalidArgument;
  Writer w(out);
  COUPLET_TRY(std::visit([&w](const auto& m) { return fields(w, m); }, message));
  if (w.overflow()) return Status::kCapacityExceeded;
  return w.size();
}

Result<Message> decode(std::uint8_t type, std::span<const std::uint8_t> payload) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello:
      return decode_as<Hello>(payload);
    case MessageType::kHelloAck:
      return decode_as<HelloAck>(payload);
    case MessageType::kHelloProof:
      return decode_as<HelloProof>(payload);
    case MessageType::kHeartbeat:
      return decode_as<Heartbeat>(payload);
    case MessageType::kRequest:
      return decode_as<Request>(payload);
    case MessageType::kBid:
      return decode_as<Bid>(payload);
    case MessageType::kReply:
      return decode_as<Reply>(payload);
    case MessageType::kConfirm:
      return decode_as<Confirm>(payload);
    case MessageType::kWarning:
      return decode_as<Warning>(payload);
    case MessageType::kInherit:
      return decode_as<Inherit>(payload);
    case MessageType::kReturn:
      return decode_as<Return>(payload);
    case MessageType::kStart:
      return decode_as<Start>(payload);
    case MessageType::kTick:
      return decode_as<Tick>(payload);
    case MessageType::kTickDone:
      return decode_as<TickDone>(payload);
    case MessageType::kBreak:
      return decode_as<Break>(payload);
    case MessageType::kRepair:
      return decode_as<Repair>(payload);
    case MessageType::kStop:
      return decode_as<Stop>(payload);
    case MessageType::kTrace:
      return decode_as<Trace>(payload);
  }
  return Status::kUnknownType;
}

}  // namespace couplet::wire
