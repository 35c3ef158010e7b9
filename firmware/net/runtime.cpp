#include "firmware/net/runtime.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <span>

#include "firmware/info/allocations.h"
#include "firmware/net/endpoint.h"
#include "firmware/net/handler_memory.h"

namespace couplet::firmware::net {
namespace {

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int32_t clamp32(std::uint64_t v) {
  return v > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())
             ? std::numeric_limits<std::int32_t>::max()
             : static_cast<std::int32_t>(v);
}

}  // namespace

Status Runtime::start(asio::io_context& io, Node& node, const NodeConfig& config, AgentCore& core,
                      const ModelView& model, std::uint32_t tick_ms, bool restarted) {
  if (tick_ms == 0) return Status::kInvalidArgument;
  io_ = &io;
  node_ = &node;
  core_ = &core;
  model_ = model;
  self_ = config.self;
  agent_count_ = config.agent_count;
  have_host_ = config.host.has_value();
  restarted_ = restarted;
  tick_ms_ = tick_ms;
  period_ms_ = tick_ms;
  started_ms_ = steady_ms();
  COUPLET_TRY(node.start(io, config, *this));
  char at[kAddressTextBytes];
  format_address(config.peers[config.self].address(), at, sizeof at);
  std::fprintf(stderr, "couplet-agent: listening on port %u at %s (unix ms %lld)\n",
               node.listen_port(), at, static_cast<long long>(unix_ms()));
  if (boot_timeout_ms_ <= 0)
    boot_timeout_ms_ = kBootTimeoutMs + kBootTimeoutPerAgentMs * std::int64_t{agent_count_};
  node.wake_at(started_ms_ + boot_timeout_ms_);  // on_wakeup ends a boot that never completes
  if (agent_count_ == 1 && !have_host_) become_ready();
  return Status::kOk;
}

// --- boot -------------------------------------------------------------------------------------

void Runtime::on_link_up(std::uint16_t peer) {
  if (phase_ == Phase::kBooting) {
    if (node_->mesh_complete()) become_ready();
    return;
  }
  if (phase_ == Phase::kStopping) return;
  if (peer == wire::kHostSender) {
    if (host_lost_ms_ >= 0)
      std::fprintf(stderr, "couplet-agent: the host link is back after %lld ms\n",
                   static_cast<long long>(steady_ms() - host_lost_ms_));
    host_lost_ms_ = -1;
    return;
  }
  if (link_events_.push_back({peer, true}) != Status::kOk) ++stats_.ignored;
  if (clock_ == wire::ClockMode::kLockstep && peer < kMaxAgents) {
    // A replaced link: what the old one carried both ways may be lost. Both ends send their
    // last two steps' frames again; each skips the copies of what it already has.
    skip_[peer] = received_[peer];
    resend_to(peer);
  }
}

void Runtime::on_link_down(std::uint16_t peer) {
  if (phase_ == Phase::kStopping) return;
  if (peer == wire::kHostSender) {
    if (phase_ == Phase::kBooting) return;  // the node dials again
    if (clock_ == wire::ClockMode::kRealtime && phase_ == Phase::kRunning) {
      on_host_link_lost();
      return;
    }
    std::fprintf(stderr, "couplet-agent: lost the host link at tick %u; stopping\n", last_tick_);
    exit_code_ = kExitHostLost;
    phase_ = Phase::kStopping;
    node_->shutdown();
    return;
  }
  if (phase_ == Phase::kBooting) return;
  if (link_events_.push_back({peer, false}) != Status::kOk) ++stats_.ignored;
  // Realtime: a lost link is a crash to suspect now. Lockstep keeps to the heartbeat bound, which
  // every agent applies at the same tick.
  if (clock_ == wire::ClockMode::kRealtime) core_->peer_link_lost(peer);
}

void Runtime::on_host_link_lost() {
  if (host_lost_ms_ >= 0) return;
  host_lost_ms_ = steady_ms();
  std::fprintf(stderr,
               "couplet-agent: lost the host link at step %u; redialling for %lld ms before "
               "stopping\n",
               next_step_, static_cast<long long>(kHostGraceMs));
}

void Runtime::become_ready() {
  phase_ = Phase::kReady;
  stats_.mesh_ms = steady_ms() - started_ms_;
  stats_.boot_allocations = allocations_so_far().value_or(0);
  reported_drops_ = drop_totals();  // strangers refused during boot are not the run's business
  std::fprintf(stderr, "couplet-agent: mesh complete (%zu peers) after %lld ms (unix ms %lld)\n",
               node_->open_peers(), static_cast<long long>(stats_.mesh_ms),
               static_cast<long long>(unix_ms()));
  if (!restarted_) {
    core_->trace_boot(0);
    for (const wire::Trace& t : core_->traces()) send_trace(0, t);
  }
  if (have_host_) (void)node_->send_host(0, wire::TickDone{});
}

// --- messages ---------------------------------------------------------------------------------

void Runtime::on_peer_message(std::uint16_t peer, const wire::Received& m) {
  if (phase_ == Phase::kStopping) return;
  const auto as_incoming = [&](auto&& msg) {
    using T = std::decay_t<decltype(msg)>;
    if constexpr (std::is_same_v<T, wire::Request> || std::is_same_v<T, wire::Bid> ||
                  std::is_same_v<T, wire::Reply> || std::is_same_v<T, wire::Confirm> ||
                  std::is_same_v<T, wire::Heartbeat> || std::is_same_v<T, wire::Warning> ||
                  std::is_same_v<T, wire::Inherit> || std::is_same_v<T, wire::Return>) {
      if (!admit(peer, m.header.tick, m.header.type)) return true;
      // Counted even when it does not fit, so the lockstep count still adds up.
      if (clock_ == wire::ClockMode::kLockstep) count_arrival(m.header.tick);
      if (inbox_.full()) {
        ++stats_.inbox_full;
        return true;
      }
      sequence_[inbox_.size()] = m.header.sequence;
      const std::uint32_t tick =
          clock_ == wire::ClockMode::kLockstep ? m.header.tick : m.header.tick / tick_ms_;
      (void)inbox_.push_back(Incoming{peer, tick, PeerMessage(msg)});
      return true;
    } else {
      return false;
    }
  };
  if (!std::visit(as_incoming, m.message)) {
    ++stats_.ignored;  // not a peer message (a control type from a peer)
    return;
  }
  if (clock_ == wire::ClockMode::kLockstep) try_step();
}

void Runtime::on_host_message(const wire::Received& m) {
  if (phase_ == Phase::kStopping) return;
  if (const auto* s = std::get_if<wire::Start>(&m.message)) {
    clock_ = s->clock;
    if (s->tick_ms != tick_ms_)
      std::fprintf(stderr, "couplet-agent: host tick %u ms differs from the deployment's %u ms\n",
                   s->tick_ms, tick_ms_);
    phase_ = Phase::kRunning;
    if (clock_ == wire::ClockMode::kRealtime) {
      period_ms_ = static_cast<double>(tick_ms_) * 1000.0 / s->scale_milli;
      origin_ms_ = steady_ms() + (static_cast<std::int64_t>(s->start_time_ms) - unix_ms());
      // A restarted agent joins a run in progress: it starts at the step now due, not at 1.
      next_step_ = 1;
      const std::int64_t late = steady_ms() - origin_ms_;
      if (restarted_ && late > 0)
        next_step_ = static_cast<std::uint32_t>(static_cast<double>(late) / period_ms_) + 1;
      node_->wake_at(origin_ms_ + static_cast<std::int64_t>(std::llround(period_ms_)));
    }
    return;
  }
  if (const auto* t = std::get_if<wire::Tick>(&m.message)) {
    if (clock_ != wire::ClockMode::kLockstep) return;
    phase_ = Phase::kRunning;
    pending_ = *t;
    tick_pending_ = true;
    try_step();
    return;
  }
  if (std::holds_alternative<wire::Stop>(m.message)) {
    finish();
    return;
  }
  // Failure injection: applied by the core at its next step (lockstep: the Tick that follows).
  if (const auto* b = std::get_if<wire::Break>(&m.message); b != nullptr && b->agent == self_) {
    core_->request_break();
    return;
  }
  if (const auto* r = std::get_if<wire::Repair>(&m.message); r != nullptr && r->agent == self_) {
    core_->request_repair();
    return;
  }
  ++stats_.ignored;
}

bool Runtime::admit(std::uint16_t peer, std::uint32_t stamp, std::uint8_t type) {
  if (clock_ == wire::ClockMode::kLockstep) {
    // An honest peer is at most one step ahead: the host's next Tick waits for this agent's
    // TickDone. (A restarted agent learns where the run is from its first Tick.)
    const bool bounded = phase_ == Phase::kRunning && !(restarted_ && stats_.steps == 0);
    if (bounded && stamp > last_tick_ + 1) {
      ++stats_.future_stamp;
      return false;
    }
    StampCount& skip = skip_[peer][stamp % 2];
    if (skip.stamp == stamp && skip.count > 0) {
      --skip.count;
      ++stats_.duplicates;
      ++duplicates_[type & 63u];
      return false;
    }
    StampCount& got = received_[peer][stamp % 2];
    if (got.stamp != stamp) got = StampCount{stamp, 0};
    ++got.count;
    return true;
  }
  if (phase_ != Phase::kRunning) return true;
  const double now_ms =
      static_cast<double>(steady_ms() - origin_ms_) / period_ms_ * static_cast<double>(tick_ms_);
  const bool too_far = static_cast<double>(stamp) > now_ms + kMaxAheadTicks * tick_ms_;
  const bool early = stamp / tick_ms_ > next_step_;
  if (too_far || (early && inbox_.size() >= kMaxEarlyInbox)) {
    ++stats_.future_stamp;
    return false;
  }
  return true;
}

void Runtime::retain(std::uint16_t to, std::uint32_t stamp, const wire::Message& m) {
  constexpr std::size_t kHead = 9;
  std::array<std::uint8_t, wire::kMaxFrameSize> payload;
  const Result<std::size_t> n = wire::encode(m, payload);
  if (!n.ok() || retained_size_ + kHead + *n > retained_.size()) {
    ++stats_.retain_full;
    return;
  }
  std::uint8_t* at = retained_.data() + retained_size_;
  at[0] = static_cast<std::uint8_t>(to & 0xFF);
  at[1] = static_cast<std::uint8_t>(to >> 8);
  for (int b = 0; b < 4; ++b) at[2 + b] = static_cast<std::uint8_t>(stamp >> (8 * b));
  at[6] = static_cast<std::uint8_t>(wire::type_of(m));
  at[7] = static_cast<std::uint8_t>(*n & 0xFF);
  at[8] = static_cast<std::uint8_t>(*n >> 8);
  std::copy(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(*n), at + kHead);
  retained_size_ += kHead + *n;
}

namespace {

// Calls f(to, stamp, type, payload, offset of the record) for every retained frame, in order.
template <class F>
void for_each_retained(std::span<const std::uint8_t> bytes, F f) {
  constexpr std::size_t kHead = 9;
  for (std::size_t at = 0; at + kHead <= bytes.size();) {
    const std::uint8_t* r = bytes.data() + at;
    const auto to = static_cast<std::uint16_t>(r[0] | (r[1] << 8));
    std::uint32_t stamp = 0;
    for (int b = 0; b < 4; ++b) stamp |= static_cast<std::uint32_t>(r[2 + b]) << (8 * b);
    const std::size_t len = static_cast<std::size_t>(r[7] | (r[8] << 8));
    f(to, stamp, r[6], bytes.subspan(at + kHead, len), at);
    at += kHead + len;
  }
}

}  // namespace

void Runtime::resend_to(std::uint16_t peer) {
  for_each_retained(std::span<const std::uint8_t>(retained_.data(), retained_size_),
                    [&](std::uint16_t to, std::uint32_t stamp, std::uint8_t type,
                        std::span<const std::uint8_t> payload, std::size_t) {
                      if (to != peer) return;
                      const Result<wire::Message> m = wire::decode(type, payload);
                      if (m.ok() && node_->send_peer(peer, stamp, *m) == Status::kOk)
                        ++stats_.resent;
                    });
}

std::uint32_t Runtime::arrived(std::uint32_t tick) const {
  const Arrivals& a = arrivals_[tick % arrivals_.size()];
  return a.tick == tick ? a.count : 0;
}

void Runtime::count_arrival(std::uint32_t tick) {
  Arrivals& a = arrivals_[tick % arrivals_.size()];
  if (a.tick != tick) a = Arrivals{tick, 0};
  ++a.count;
}

// --- stepping ---------------------------------------------------------------------------------

void Runtime::try_step() {
  if (!tick_pending_ || phase_ != Phase::kRunning) return;
  const std::uint32_t t = pending_.t;
  if (t > 0 && arrived(t - 1) < pending_.expected) return;  // more are on their way
  tick_pending_ = false;
  step(t, t);
  if (have_host_ && phase_ != Phase::kStopping) {
    wire::TickDone done;
    done.t = t;
    for (std::uint16_t p = 0; p < agent_count_; ++p)
      if (sent_to_[p] > 0) (void)done.sent.push_back({p, sent_to_[p]});
    (void)node_->send_host(t, done);
  }
}

std::size_t Runtime::collect_inbox(std::uint32_t before_tick) {
  const std::size_t m = inbox_.size();
  std::size_t n = 0;
  const auto now = [&](std::size_t i) { return inbox_[i].tick < before_tick; };
  for (std::size_t i = 0; i < m; ++i) {
    order_[i] = static_cast<std::uint16_t>(i);
    n += now(i) ? 1 : 0;
  }
  // This step's messages first, by (sender, sequence); the early ones after, as they came.
  std::sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(m),
            [&](std::uint16_t a, std::uint16_t b) {
              const bool na = now(a), nb = now(b);
              if (na != nb) return na;
              if (!na) return a < b;
              if (inbox_[a].sender != inbox_[b].sender) return inbox_[a].sender < inbox_[b].sender;
              return sequence_[a] < sequence_[b];
            });
  // Apply the permutation in place, cycle by cycle (order_[k] = where position k's entry is now).
  for (std::size_t i = 0; i < m; ++i) {
    if (order_[i] == i) continue;
    const Incoming held = inbox_[i];
    const std::uint32_t held_seq = sequence_[i];
    std::size_t j = i;
    for (;;) {
      const std::size_t k = order_[j];
      order_[j] = static_cast<std::uint16_t>(j);
      if (k == i) {
        inbox_[j] = held;
        sequence_[j] = held_seq;
        break;
      }
      inbox_[j] = inbox_[k];
      sequence_[j] = sequence_[k];
      j = k;
    }
  }
  return n;
}

void Runtime::drop_front(std::size_t n) {
  const std::size_t m = inbox_.size();
  for (std::size_t i = n; i < m; ++i) {
    inbox_[i - n] = inbox_[i];
    sequence_[i - n] = sequence_[i];
  }
  while (inbox_.size() > m - n) inbox_.pop_back();
}

void Runtime::step(std::uint32_t tick, std::uint32_t stamp) {
  const auto t0 = SteadyClock::now();
  const bool lockstep = clock_ == wire::ClockMode::kLockstep;
  // Lockstep: the messages stamped t-1. Realtime: those stamped up to now on the sender's clock;
  // one from a sender whose clock runs ahead waits, so no agent acts on a message before the
  // simulated time it was sent at, however late its own steps run.
  std::size_t n = collect_inbox(lockstep ? tick : tick + 1);
  if (lockstep && restarted_ && stats_.steps == 0) {
    // Sent again to this index on a new link, but meant for the process that crashed.
    stats_.stale += static_cast<std::uint32_t>(n);
    drop_front(n);
    n = 0;
  }
  last_tick_ = tick;
  report_network_events(stamp);
  const Status st = core_->step(tick, inbox_.span().first(n));
  drop_front(n);
  sent_to_.fill(0);
  if (lockstep) forget_retained(stamp);
  for (const Outgoing& o : core_->outbox()) {
    const wire::Message msg = std::visit([](const auto& x) { return wire::Message(x); }, o.message);
    ++asked_[static_cast<std::uint8_t>(wire::type_of(msg)) & 63u];
    if (node_->send_peer(o.to, stamp, msg) == Status::kOk && o.to < sent_to_.size()) {
      ++sent_to_[o.to];
      if (lockstep) retain(o.to, stamp, msg);
    }
  }
  for (const wire::Trace& t : core_->traces()) send_trace(stamp, t);
  report_losses(stamp);
  const auto ns = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now() - t0).count());
  ++stats_.steps;
  stats_.step_ns_total += ns;
  stats_.step_ns_max = std::max(stats_.step_ns_max, ns);
  // The step's messages and traces (its fault event among them) are out; nothing more is.
  if (st != Status::kOk) halt(st);
}

void Runtime::forget_retained(std::uint32_t stamp) {
  std::size_t kept = 0;
  for_each_retained(std::span<const std::uint8_t>(retained_.data(), retained_size_),
                    [&](std::uint16_t, std::uint32_t s, std::uint8_t,
                        std::span<const std::uint8_t> payload, std::size_t at) {
                      const std::size_t len = 9 + payload.size();
                      if (s + 1 < stamp) return;  // older than the step before this one
                      if (kept != at)
                        std::memmove(retained_.data() + kept, retained_.data() + at, len);
                      kept += len;
                    });
  retained_size_ = kept;
}

void Runtime::send_trace(std::uint32_t stamp, wire::Trace t) {
  // A depart names the next region in `other`, which the wire only takes below kMaxAgents; the
  // host reads it from the next product state anyway.
  if (t.other && *t.other >= kMaxAgents) t.other.reset();
  if (have_host_) (void)node_->send_host(stamp, t);
}

wire::Trace Runtime::event_trace(wire::TraceEvent ev, std::uint32_t stamp) const {
  wire::Trace t;
  t.time_ms = clock_ == wire::ClockMode::kLockstep ? stamp * tick_ms_ : stamp;
  t.agent = self_;
  t.event = ev;
  const planner::StateId s = core_->state();
  t.product_state = s;
  const ModelView& m = core_->model();  // the model it executes now (its own, or inherited)
  if (s < m.state_region.size()) t.region = m.region_global[m.state_region[s]];
  return t;
}

std::array<std::uint32_t, static_cast<std::size_t>(wire::DropReason::kCount)> Runtime::drop_totals()
    const {
  using R = wire::DropReason;
  std::array<std::uint32_t, static_cast<std::size_t>(R::kCount)> d{};
  const wire::DropCounters c = node_->all_drops();
  const NetStats& s = node_->stats();
  const auto at = [&](R r) -> std::uint32_t& { return d[static_cast<std::size_t>(r)]; };
  at(R::kTruncated) = c.truncated;
  at(R::kOversized) = c.oversized;
  at(R::kBadMagic) = c.bad_magic;
  at(R::kBadVersion) = c.bad_version;
  at(R::kUnauthenticated) = c.unauthenticated;
  at(R::kUnknownType) = c.unknown_type;
  at(R::kCorrupt) = c.corrupt;
  at(R::kReplay) = c.replay;
  at(R::kWrongSender) = c.wrong_sender;
  at(R::kUnexpected) = c.unexpected;
  at(R::kHandshake) = s.handshake_failures + s.evicted;
  at(R::kRefused) = s.refused;
  at(R::kClosedForDrops) = s.closed_for_drops;
  at(R::kTxOverflow) = s.tx_overflow;
  at(R::kNotConnected) = s.not_connected;
  at(R::kInboxFull) = stats_.inbox_full;
  at(R::kFutureStamp) = stats_.future_stamp;
  return d;
}

void Runtime::report_network_events(std::uint32_t stamp) {
  // Lockstep traces are the agents' logic, identical for identical runs. When a peer's process
  // dies, the tick at which the OS reports its link closed, and whether a frame to it was still
  // queued or refused, are not: in lockstep those go to the log, not to the trace.
  const bool lockstep = clock_ == wire::ClockMode::kLockstep;
  for (const PendingLink& l : link_events_) {
    if (lockstep) {
      std::fprintf(stderr, "couplet-agent: link to agent %u %s before tick %u\n", l.peer,
                   l.up ? "up" : "lost", stamp);
      continue;
    }
    wire::Trace t =
        event_trace(l.up ? wire::TraceEvent::kPeerUp : wire::TraceEvent::kPeerLost, stamp);
    t.other = l.peer;
    send_trace(stamp, t);
  }
  link_events_.clear();
  const auto now = drop_totals();
  for (std::size_t r = 0; r < now.size(); ++r) {
    if (now[r] == reported_drops_[r]) continue;
    if (lockstep && r == static_cast<std::size_t>(wire::DropReason::kNotConnected)) continue;
    wire::Trace t = event_trace(wire::TraceEvent::kFrameDropped, stamp);
    t.value = static_cast<std::int32_t>(r);
    t.request_id = now[r] - reported_drops_[r];
    send_trace(stamp, t);
  }
  reported_drops_ = now;
}

void Runtime::report_losses(std::uint32_t stamp) {
  const auto report = [&](wire::LossKind kind, std::uint32_t now, std::uint32_t& reported) {
    if (now == reported) return;
    wire::Trace t = event_trace(wire::TraceEvent::kLoss, stamp);
    t.other = static_cast<std::uint16_t>(kind);
    t.request_id = now - reported;
    send_trace(stamp, t);
    reported = now;
  };
  report(wire::LossKind::kOutbox, core_->lost_messages(), reported_lost_messages_);
  report(wire::LossKind::kTraces, core_->lost_traces(), reported_lost_traces_);
}

void Runtime::on_wakeup() {
  const std::int64_t now = steady_ms();
  if (phase_ == Phase::kBooting && now - started_ms_ >= boot_timeout_ms_) {
    std::fprintf(stderr,
                 "couplet-agent: no complete mesh and host link within %lld ms (%zu of %u peers, "
                 "host link %s); exiting\n",
                 static_cast<long long>(boot_timeout_ms_), node_->open_peers(), agent_count_ - 1u,
                 node_->host_open() ? "open" : "not open");
    stop(kExitBootTimeout);
    return;
  }
  if (phase_ != Phase::kRunning || clock_ != wire::ClockMode::kRealtime) return;
  if (host_lost_ms_ >= 0 && now - host_lost_ms_ >= kHostGraceMs) {
    std::fprintf(stderr,
                 "couplet-agent: the host link did not come back within %lld ms; stopping\n",
                 static_cast<long long>(kHostGraceMs));
    stop(kExitHostLost);
    return;
  }
  const auto due = [&](std::uint32_t k) {
    return origin_ms_ + static_cast<std::int64_t>(std::llround(period_ms_ * k));
  };
  for (std::uint32_t n = 0; n < kMaxCatchUpSteps && due(next_step_) <= now; ++n) {
    step(next_step_, next_step_ * tick_ms_);
    if (phase_ == Phase::kStopping) return;
    ++next_step_;
  }
  node_->wake_at(due(next_step_));
}

// --- the end ----------------------------------------------------------------------------------

void Runtime::finish() {
  if (phase_ == Phase::kStopping) return;
  stop(kExitStopped);
}

void Runtime::halt(Status st) {
  const std::optional<Fault>& f = core_->fault();
  std::fprintf(stderr, "couplet-agent: agent core failed at tick %u: %s (site %s); stopping\n",
               last_tick_, to_string(f ? f->status : st),
               to_string(f ? f->site : FaultSite::kNone));
  stop(kExitCoreFault);
}

void Runtime::stop(int exit_code) {
  // No count at all where no counter is installed (a sanitizer's allocator): the host then
  // reports none rather than a zero nobody measured.
  const std::optional<std::uint64_t> counted = allocations_so_far();
  const std::uint64_t allocations =
      phase_ == Phase::kBooting || !counted ? 0 : *counted - stats_.boot_allocations;
  phase_ = Phase::kStopping;
  const std::uint32_t stamp =
      clock_ == wire::ClockMode::kLockstep ? last_tick_ : last_tick_ * tick_ms_;
  send_stats(stamp);
  if (counted) {
    wire::Trace a = event_trace(wire::TraceEvent::kStats, stamp);
    a.request_id = static_cast<std::uint32_t>(wire::StatsKind::kAllocations);
    a.value = clamp32(allocations);
    send_trace(stamp, a);
  }
  char counted_text[24] = "not counted";
  if (counted)
    std::snprintf(counted_text, sizeof counted_text, "%llu",
                  static_cast<unsigned long long>(allocations));
  std::fprintf(
      stderr,
      "couplet-agent: stopped after tick %u: %u steps, %.1f us mean step, %s "
      "allocations after boot, %u handler memory fallbacks (largest op %u bytes)\n",
      last_tick_, stats_.steps,
      stats_.steps ? static_cast<double>(stats_.step_ns_total) / stats_.steps / 1000.0 : 0.0,
      counted_text, handler_memory_stats().fallbacks, handler_memory_stats().largest_request);
  exit_code_ = exit_code;
  node_->shutdown();
}

void Runtime::send_stats(std::uint32_t stamp) {
  const NetStats& s = node_->stats();
  const auto emit = [&](wire::StatsKind kind, std::optional<std::uint16_t> other,
                        std::uint64_t value) {
    wire::Trace t = event_trace(wire::TraceEvent::kStats, stamp);
    if (kind != wire::StatsKind::kSent) t.request_id = static_cast<std::uint32_t>(kind);
    t.other = other;
    t.value = clamp32(value);
    send_trace(stamp, t);
  };
  for (std::uint8_t type = static_cast<std::uint8_t>(wire::MessageType::kHeartbeat);
       type <= static_cast<std::uint8_t>(wire::MessageType::kReturn); ++type) {
    // Lockstep: what the core sent (a frame to a dead link counts, as it would on a real network).
    const std::uint32_t sent = clock_ == wire::ClockMode::kLockstep ? asked_[type] : s.sent[type];
    if (sent > 0) emit(wire::StatsKind::kSent, type, sent);
    // Lockstep: a copy sent again over a new link is not received twice.
    const std::uint32_t received =
        s.received[type] - (clock_ == wire::ClockMode::kLockstep ? duplicates_[type] : 0);
    if (received > 0) emit(wire::StatsKind::kReceived, type, received);
  }
  const auto drops = drop_totals();
  for (std::size_t r = 0; r < drops.size(); ++r) {
    // As in report_network_events: frames for a dead link are the OS's timing in lockstep.
    if (clock_ == wire::ClockMode::kLockstep &&
        r == static_cast<std::size_t>(wire::DropReason::kNotConnected))
      continue;
    if (drops[r] > 0) emit(wire::StatsKind::kDropped, static_cast<std::uint16_t>(r), drops[r]);
  }
  emit(wire::StatsKind::kResent, std::nullopt, core_->stats().resent_request);
  // Only when there were any: an honest run's trace stays as it was.
  if (core_->stats().forged > 0)
    emit(wire::StatsKind::kForged, std::nullopt, core_->stats().forged);
  emit(wire::StatsKind::kHandlerFallbacks, std::nullopt, handler_memory_stats().fallbacks);
  emit(wire::StatsKind::kHandlerBytes, std::nullopt, handler_memory_stats().largest_request);
  emit(wire::StatsKind::kStepMicros, std::nullopt, stats_.step_ns_total / 1000);
  emit(wire::StatsKind::kSteps, std::nullopt, stats_.steps);
  emit(wire::StatsKind::kStepMicrosMax, std::nullopt, stats_.step_ns_max / 1000);
  emit(wire::StatsKind::kErrors, std::nullopt, core_->status_errors());
  emit(wire::StatsKind::kConnectFailures, std::nullopt, s.connect_failures);
  emit(wire::StatsKind::kLinksLost, std::nullopt, s.links_lost);
}

}  // namespace couplet::firmware::net
