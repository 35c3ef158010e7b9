#include "firmware/net/node.h"

#include "firmware/net/endpoint.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include <boost/asio/buffer.hpp>

namespace couplet::firmware::net {
namespace {

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kAcceptRetryMs = 50;

void bump(std::uint32_t& c, std::uint32_t by = 1) {
  c = std::numeric_limits<std::uint32_t>::max() - c < by ? std::numeric_limits<std::uint32_t>::max()
                                                         : c + by;
}

void add_drops(wire::DropCounters& to, const wire::DropCounters& from) {
  bump(to.truncated, from.truncated);
  bump(to.oversized, from.oversized);
  bump(to.bad_magic, from.bad_magic);
  bump(to.bad_version, from.bad_version);
  bump(to.unauthenticated, from.unauthenticated);
  bump(to.unknown_type, from.unknown_type);
  bump(to.corrupt, from.corrupt);
  bump(to.replay, from.replay);
  bump(to.wrong_sender, from.wrong_sender);
  bump(to.unexpected, from.unexpected);
  bump(to.skipped_bytes, from.skipped_bytes);
}

bool is_peer_type(std::uint8_t type) {
  return type >= static_cast<std::uint8_t>(wire::MessageType::kHeartbeat) &&
         type <= static_cast<std::uint8_t>(wire::MessageType::kReturn);
}

// IPv4 as it is; IPv6 folded (FNV-1a) into the same width. No allocation.
std::uint32_t source_of(const asio::ip::address& a) {
  if (a.is_v4()) return a.to_v4().to_uint();
  std::uint32_t h = 2166136261u;
  for (const std::uint8_t b : a.to_v6().to_bytes()) h = (h ^ b) * 16777619u;
  return h;
}

}  // namespace

std::int64_t steady_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             SteadyClock::now().time_since_epoch())
      .count();
}

Status Node::start(asio::io_context& io, const NodeConfig& config, NodeEvents& events) {
  if (started_ || config.agent_count == 0 || config.agent_count > kMaxAgents ||
      config.self >= config.agent_count)
    return Status::kInvalidArgument;
  io_ = &io;
  events_ = &events;
  config_ = config;
  encoder_ = wire::FrameEncoder(config.self);
  jitter_ = 0x9E3779B9u ^ config.self;
  peer_link_.fill(kNoLink);
  pool_.construct(std::size_t{config.agent_count} + 2 * kMaxPending);
  for (auto& l : pool_) l.socket.emplace(io.get_executor());
  host_.socket.emplace(io.get_executor());
  host_.host = true;
  timer_.emplace(io.get_executor());

  // Open (and close) as many sockets as the mesh can hold at once, so the reactor's per-socket
  // state pool is filled now and a reconnect or an accepted stranger later reuses it.
  boost::system::error_code ec;
  const std::size_t warm = pool_.size();
  for (std::size_t i = 0; i < warm; ++i) (void)pool_[i].socket->open(Tcp::v4(), ec);
  for (std::size_t i = 0; i < warm; ++i) (void)pool_[i].socket->close(ec);
  (void)host_.socket->open(Tcp::v4(), ec);
  (void)host_.socket->close(ec);

  const Tcp::endpoint& listen = config.peers[config.self];
  acceptor_.emplace(io.get_executor());
  if (acceptor_->open(listen.protocol(), ec) ||
      acceptor_->set_option(Tcp::acceptor::reuse_address(true), ec) ||
      acceptor_->bind(listen, ec) ||
      acceptor_->listen(asio::socket_base::max_listen_connections, ec)) {
    char at[kAddressTextBytes];
    format_address(listen.address(), at, sizeof at);
    std::snprintf(last_error_, sizeof last_error_,
                  "cannot listen on port %u at %.41s: %s (errno %d)",
                  static_cast<unsigned>(listen.port()), at, ec.category().name(), ec.value());
    return Status::kUnavailable;
  }
  listen_port_ = acceptor_->local_endpoint(ec).port();
  started_ = true;
  const std::int64_t now = steady_ms();
  for (auto& d : dial_) d = Dial{now, kBackoffFirstMs, kNoLink};
  host_dial_ = Dial{now, kBackoffFirstMs, kNoLink};
  start_accept();
  housekeeping();
  return Status::kOk;
}

std::uint16_t Node::free_link() const {
  for (std::size_t i = 0; i < pool_.size(); ++i)
    if (pool_[i].state == Link::State::kIdle && !pool_[i].reading && !pool_[i].writing)
      return static_cast<std::uint16_t>(i);
  return kNoLink;
}

bool Node::peer_open(std::uint16_t peer) const {
  return peer < config_.agent_count && peer_link_[peer] != kNoLink;
}

bool Node::host_open() const {
  return host_.state == Link::State::kOpen;
}

std::size_t Node::open_peers() const {
  std::size_t n = 0;
  for (std::uint16_t p = 0; p < config_.agent_count; ++p) n += peer_open(p) ? 1 : 0;
  return n;
}

bool Node::mesh_complete() const {
  if (!started_) return false;
  std::size_t absent = 0;
  for (std::uint16_t a = 0; a < config_.agent_count; ++a)
    if (a != config_.self && config_.absent.test(a) && !peer_open(a)) ++absent;
  if (open_peers() + 1 + absent != config_.agent_count) return false;
  return !config_.host || host_open();
}

wire::DropCounters Node::all_drops() const {
  wire::DropCounters d = stats_.drops;
  for (const auto& l : pool_)
    if (l.state != Link::State::kIdle) add_drops(d, l.rx.drops());
  if (host_.state != Link::State::kIdle) add_drops(d, host_.rx.drops());
  return d;
}

// --- connecting -------------------------------------------------------------------------------

void Node::dial(std::uint16_t li, std::uint16_t peer, const Tcp::endpoint& to) {
  Link& l = link(li);
  boost::system::error_code ec;
  l.state = Link::State::kConnecting;
  l.initiator = true;
  l.peer = peer;
  l.close_when_flushed = false;
  if (l.socket->open(to.protocol(), ec)) {
    bump(stats_.connect_failures);
    close_link(li);
    return;
  }
  l.writing = true;
  l.socket->async_connect(
      to, bind_memory(l.write_memory,
                      [this, li](const boost::system::error_code& e) { on_connect(li, e); }));
}

void Node::dial_due(std::int64_t now) {
  if (stopping_) return;
  for (std::uint16_t p = config_.self + 1; p < config_.agent_count; ++p) {
    Dial& d = dial_[p];
    if (peer_link_[p] != kNoLink || d.link != kNoLink || d.next_ms > now) continue;
    const std::uint16_t li = free_link();
    if (li == kNoLink) return;
    d.link = li;
    dial(li, p, config_.peers[p]);
  }
  if (config_.host && host_.state == Link::State::kIdle && !host_.reading && !host_.writing &&
      host_dial_.next_ms <= now) {
    host_dial_.link = kHostLink;
    dial(kHostLink, wire::kHostSender, *config_.host);
  }
}

void Node::on_connect(std::uint16_t li, const boost::system::error_code& ec) {
  Link& l = link(li);
  l.writing = false;
  if (l.state != Link::State::kConnecting) {
    release_if_done(li);
    return;
  }
  if (ec) {
    bump(stats_.connect_failures);
    close_link(li);
    return;
  }
  begin_link(li, true);
}

bool Node::is_stranger(std::size_t i) const {
  const Link& l = pool_[i];
  return !l.initiator && l.state == Link::State::kHandshake && !l.vouched;
}

void Node::enforce_pending_caps(std::uint16_t li) {
  const std::uint32_t source = pool_[li].source;
  std::size_t pending = 0, from_source = 0;
  std::uint16_t oldest = kNoLink, oldest_here = kNoLink;
  for (std::uint16_t i = 0; i < pool_.size(); ++i) {
    const Link& l = pool_[i];
    if (l.initiator || l.state != Link::State::kHandshake) continue;
    ++pending;
    if (l.source == source && !l.vouched) ++from_source;
    if (i == li || !is_stranger(i)) continue;
    if (oldest == kNoLink || l.accepted_ms < pool_[oldest].accepted_ms) oldest = i;
    if (l.source == source &&
        (oldest_here == kNoLink || l.accepted_ms < pool_[oldest_here].accepted_ms))
      oldest_here = i;
  }
  std::uint16_t evict = kNoLink;
  if (from_source > kMaxPendingPerSource) evict = oldest_here;
  if (evict == kNoLink && pending > kMaxPending) evict = oldest;
  // Every other slot holds a dialler that knows the key: the newcomer waits for a redial.
  if (evict == kNoLink && (pending > kMaxPending || from_source > kMaxPendingPerSource)) evict = li;
  if (evict == kNoLink) return;
  bump(stats_.evicted);
  close_link(evict);
}

void Node::start_accept() {
  if (stopping_ || accepting_ || !acceptor_) return;
  const std::uint16_t li = free_link();
  if (li == kNoLink) return;
  Link& l = pool_[li];
  l.state = Link::State::kConnecting;  // reserved while the accept is pending
  l.initiator = false;
  l.reading = true;
  accepting_ = true;
  accept_link_ = li;
  acceptor_->async_accept(
      *l.socket, bind_memory(l.read_memory,
                             [this, li](const boost::system::error_code& e) { on_accept(li, e); }));
}

void Node::on_accept(std::uint16_t li, const boost::system::error_code& ec) {
  Link& l = pool_[li];
  l.reading = false;
  accepting_ = false;
  accept_link_ = kNoLink;
  if (ec || stopping_) {
    l.state = Link::State::kClosing;
    boost::system::error_code ignored;
    (void)l.socket->close(ignored);
    release_if_done(li);
    if (!stopping_) arm_timer();  // accept again after a pause (e.g. out of descriptors)
    return;
  }
  bump(stats_.accepted);
  boost::system::error_code ignored;
  const Tcp::endpoint from = l.socket->remote_endpoint(ignored);
  l.source = source_of(from.address());
  l.accepted_ms = steady_ms();
  l.vouched = false;
  begin_link(li, false);
  if (l.state == Link::State::kHandshake) {
    l.deadline_ms = l.accepted_ms + kHelloTimeoutMs;  // a stranger's first word comes quickly
    enforce_pending_caps(li);
  }
  start_accept();
}

void Node::begin_link(std::uint16_t li, bool initiator) {
  Link& l = link(li);
  boost::system::error_code ec;
  (void)l.socket->set_option(Tcp::no_delay(true), ec);
  l.state = Link::State::kHandshake;
  l.initiator = initiator;
  l.rx.reset(wire::handshake_frame_key());
  l.rx.reset_drops();
  l.tx.clear();
  l.tx_key = wire::handshake_frame_key();
  l.deadline_ms = steady_ms() + (initiator ? kDialHandshakeTimeoutMs : kHandshakeTimeoutMs);
  if (initiator) {
    // The link is bound to the key the peer table gives whom we dial (the host's for the host).
    const wire::PublicKey& expected = l.host ? config_.host_key : config_.peer_keys[l.peer];
    const wire::Hello hello =
        l.handshake.start_initiator(config_.identity, config_.self, l.peer, expected,
                                    wire::generate_keypair(), config_.hello_flags);
    if (queue(li, 0, hello) != Status::kOk) {
      close_link(li);
      return;
    }
  } else {
    l.handshake.start_responder(config_.identity, config_.self, wire::generate_keypair());
  }
  start_read(li);
  arm_timer();
}

// --- receiving --------------------------------------------------------------------------------

void Node::start_read(std::uint16_t li) {
  Link& l = link(li);
  if (l.reading) return;
  const std::span<std::uint8_t> space = l.rx.writable();
  if (space.empty()) {  // cannot happen with a ring >= one frame; never spin on it
    close_link(li);
    return;
  }
  l.reading = true;
  l.socket->async_read_some(
      asio::buffer(space.data(), space.size()),
      bind_memory(l.read_memory, [this, li](const boost::system::error_code& e, std::size_t n) {
        on_read(li, e, n);
      }));
}

void Node::on_read(std::uint16_t li, const boost::system::error_code& ec, std::size_t n) {
  Link& l = link(li);
  l.reading = false;
  if (l.state != Link::State::kHandshake && l.state != Link::State::kOpen) {
    release_if_done(li);
    return;
  }
  if (ec) {
    l.rx.end_of_stream();
    close_link(li);
    return;
  }
  l.rx.commit(n);
  for (;;) {
    const std::uint64_t before = l.rx.drops().frames();
    const wire::StreamEvent ev = l.rx.poll(scratch_);
    const std::uint64_t dropped = l.rx.drops().frames() - before;
    if (dropped > 0 && l.state == Link::State::kHandshake) {
      // Whoever fails the handshake's first exchange has no key or no manners: hang up.
      bump(stats_.handshake_failures);
      close_link(li);
      return;
    }
    if (ev == wire::StreamEvent::kClose) {
      close_link(li);
      return;
    }
    if (ev == wire::StreamEvent::kNeedMore) break;
    if (!dispatch(li, scratch_)) return;
  }
  if (l.state == Link::State::kOpen && l.rx.drops().frames() >= kMaxDropsPerLink) {
    bump(stats_.closed_for_drops);
    close_link(li);
    return;
  }
  start_read(li);
}

bool Node::dispatch(std::uint16_t li, const wire::Received& m) {
  Link& l = link(li);
  if (l.state == Link::State::kHandshake) {
    const bool more = handshake_step(li, m);
    if (more && !l.initiator && !l.vouched && l.state == Link::State::kHandshake) {
      l.vouched = true;  // its first message was valid: the rest of the handshake's time is its
      l.deadline_ms = l.accepted_ms + kHandshakeTimeoutMs;
    }
    return more;
  }
  bump(stats_.received[m.header.type & 63u]);
  if (l.host) {
    events_->on_host_message(m);
  } else if (is_peer_type(m.header.type)) {
    events_->on_peer_message(l.peer, m);
  } else {
    bump(stats_.refused);  // control messages only come from the host
  }
  return l.state == Link::State::kOpen;
}

bool Node::handshake_step(std::uint16_t li, const wire::Received& m) {
  Link& l = link(li);
  const std::uint16_t sender = m.header.sender;
  if (l.initiator) {
    const auto* ack = std::get_if<wire::HelloAck>(&m.message);
    if (ack == nullptr) {
      bump(stats_.handshake_failures);
      close_link(li);
      return false;
    }
    const Result<wire::HelloProof> proof = l.handshake.on_ack(sender, *ack);
    if (!proof.ok() || queue(li, 0, *proof) != Status::kOk) {
      bump(stats_.handshake_failures);
      close_link(li);
      return false;
    }
    open(li);
    return l.state == Link::State::kOpen;
  }
  if (const auto* hello = std::get_if<wire::Hello>(&m.message)) {
    // Only lower agents dial us; the host never does. The claimed index must then prove the key
    // the peer table holds for it (none for a revoked agent: refused).
    const bool allowed = hello->role == wire::Role::kAgent && hello->agent < config_.self;
    if (!allowed) {
      bump(stats_.refused);
      close_link(li);
      return false;
    }
    const Result<wire::HelloAck> ack =
        l.handshake.on_hello(sender, *hello, config_.peer_keys[hello->agent]);
    if (!ack.ok() || queue(li, 0, *ack) != Status::kOk) {
      bump(stats_.handshake_failures);
      close_link(li);
      return false;
    }
    return true;
  }
  if (const auto* proof = std::get_if<wire::HelloProof>(&m.message)) {
    if (l.handshake.on_proof(sender, *proof) != Status::kOk) {
      bump(stats_.handshake_failures);
      close_link(li);
      return false;
    }
    open(li);
    return l.state == Link::State::kOpen;
  }
  bump(stats_.handshake_failures);
  close_link(li);
  return false;
}

void Node::open(std::uint16_t li) {
  Link& l = link(li);
  const std::optional<std::uint16_t> who = l.handshake.peer();
  if (!who) {
    bump(stats_.handshake_failures);
    close_link(li);
    return;
  }
  l.rx.set_session_key(l.handshake.session_key());
  l.tx_key = l.handshake.session_key();
  l.peer = *who;
  if (l.host) {
    l.state = Link::State::kOpen;
    host_dial_ = Dial{steady_ms(), kBackoffFirstMs, kNoLink};
    events_->on_link_up(wire::kHostSender);
    return;
  }
  if (l.peer >= config_.agent_count) {
    bump(stats_.refused);
    close_link(li);
    return;
  }
  // A peer that dials again (it restarted, or saw the old link die first) replaces its old link:
  // it has just proven the key of its index, so it is that peer; a dial without it never gets here.
  if (peer_link_[l.peer] != kNoLink) close_link(peer_link_[l.peer]);
  l.state = Link::State::kOpen;
  peer_link_[l.peer] = li;
  Dial& d = dial_[l.peer];
  d = Dial{steady_ms(), kBackoffFirstMs, kNoLink};
  events_->on_link_up(l.peer);
}

// --- sending ----------------------------------------------------------------------------------

Status Node::queue(std::uint16_t li, std::uint32_t tick, const wire::Message& m) {
  Link& l = link(li);
  std::array<std::uint8_t, wire::kMaxFrameSize> frame;
  const Result<std::size_t> n = encoder_.encode(l.tx_key, tick, m, frame);
  if (!n.ok()) {
    bump(stats_.encode_errors);
    return n.status();
  }
  if (l.tx.push(std::span<const std::uint8_t>(frame.data(), *n)) != Status::kOk) {
    bump(stats_.tx_overflow);
    return Status::kCapacityExceeded;
  }
  bump(stats_.sent[static_cast<std::uint8_t>(wire::type_of(m)) & 63u]);
  start_write(li);
  return Status::kOk;
}

Status Node::send_peer(std::uint16_t peer, std::uint32_t tick, const wire::Message& m) {
  if (!peer_open(peer)) {
    bump(stats_.not_connected);
    return Status::kUnavailable;
  }
  return queue(peer_link_[peer], tick, m);
}

Status Node::send_host(std::uint32_t tick, const wire::Message& m) {
  if (!host_open() || host_.close_when_flushed) {
    bump(stats_.not_connected);
    return Status::kUnavailable;
  }
  return queue(kHostLink, tick, m);
}

void Node::start_write(std::uint16_t li) {
  Link& l = link(li);
  if (l.writing || l.tx.empty()) return;
  if (l.state != Link::State::kHandshake && l.state != Link::State::kOpen) return;
  const std::span<const std::uint8_t> bytes = l.tx.front();
  l.writing = true;
  l.socket->async_write_some(
      asio::buffer(bytes.data(), bytes.size()),
      bind_memory(l.write_memory, [this, li](const boost::system::error_code& e, std::size_t n) {
        on_write(li, e, n);
      }));
}

void Node::on_write(std::uint16_t li, const boost::system::error_code& ec, std::size_t n) {
  Link& l = link(li);
  l.writing = false;
  if (l.state != Link::State::kHandshake && l.state != Link::State::kOpen) {
    release_if_done(li);
    return;
  }
  if (ec) {
    close_link(li);
    return;
  }
  l.tx.consume(n);
  if (l.close_when_flushed && l.tx.empty()) {
    boost::system::error_code ignored;
    (void)l.socket->shutdown(Tcp::socket::shutdown_send, ignored);
    close_link(li);
    return;
  }
  start_write(li);
}

// --- closing ----------------------------------------------------------------------------------

void Node::close_link(std::uint16_t li) {
  Link& l = link(li);
  if (l.state == Link::State::kIdle || l.state == Link::State::kClosing) return;
  const bool was_open = l.state == Link::State::kOpen;
  l.state = Link::State::kClosing;
  boost::system::error_code ec;
  (void)l.socket->close(ec);
  add_drops(stats_.drops, l.rx.drops());
  l.rx.reset_drops();
  l.tx.clear();
  const std::int64_t now = steady_ms();
  if (l.host) {
    host_dial_.link = kNoLink;
    host_dial_.next_ms = now + host_dial_.backoff_ms;
    host_dial_.backoff_ms = std::min(host_dial_.backoff_ms * 2, kBackoffMaxMs);
    if (was_open) {
      bump(stats_.links_lost);
      events_->on_link_down(wire::kHostSender);
    }
  } else {
    if (l.initiator && l.peer < config_.agent_count && dial_[l.peer].link == li)
      schedule_redial(l.peer, now);
    if (was_open && l.peer < config_.agent_count && peer_link_[l.peer] == li) {
      peer_link_[l.peer] = kNoLink;
      bump(stats_.links_lost);
      if (l.initiator) schedule_redial(l.peer, now);
      events_->on_link_down(l.peer);
    }
  }
  release_if_done(li);
  arm_timer();
}

void Node::schedule_redial(std::uint16_t peer, std::int64_t now) {
  Dial& d = dial_[peer];
  d.link = kNoLink;
  // Jitter (up to a quarter of the wait) keeps a team that boots together from dialling in waves.
  jitter_ = jitter_ * 1103515245u + 12345u;
  const auto spread = static_cast<std::int64_t>((jitter_ >> 16) % (d.backoff_ms / 4 + 1));
  d.next_ms = now + d.backoff_ms + spread;
  d.backoff_ms = std::min(d.backoff_ms * 2, kBackoffMaxMs);
}

void Node::release_if_done(std::uint16_t li) {
  Link& l = link(li);
  if (l.state == Link::State::kClosing && !l.reading && !l.writing) {
    l.state = Link::State::kIdle;
    l.close_when_flushed = false;
    if (!stopping_ && !accepting_) start_accept();
  }
}

void Node::shutdown() {
  if (stopping_) return;
  stopping_ = true;
  wake_ms_ = -1;
  boost::system::error_code ec;
  if (acceptor_) (void)acceptor_->close(ec);
  for (std::uint16_t i = 0; i < pool_.size(); ++i) close_link(i);
  for (auto& l : pool_)
    if (l.state == Link::State::kIdle && l.socket->is_open()) (void)l.socket->close(ec);
  if (host_.state == Link::State::kOpen && !host_.tx.empty()) {
    host_.close_when_flushed = true;
    stop_deadline_ms_ = steady_ms() + kFlushTimeoutMs;
  } else {
    if (host_.state == Link::State::kOpen)
      (void)host_.socket->shutdown(Tcp::socket::shutdown_send, ec);
    close_link(kHostLink);
  }
  arm_timer();
}

// --- time -------------------------------------------------------------------------------------

void Node::wake_at(std::int64_t at_ms) {
  wake_ms_ = at_ms;
  arm_timer();
}

void Node::arm_timer() {
  if (!started_) return;
  std::int64_t next = kNever;
  if (wake_ms_ >= 0) next = wake_ms_;
  for (const auto& l : pool_)
    if (l.state == Link::State::kHandshake) next = std::min(next, l.deadline_ms);
  if (host_.state == Link::State::kHandshake) next = std::min(next, host_.deadline_ms);
  if (stopping_) {
    if (host_.close_when_flushed && host_.state == Link::State::kOpen)
      next = std::min(next, stop_deadline_ms_);
    if (host_.state == Link::State::kIdle || host_.state == Link::State::kClosing) {
      // Nothing left to wait for but a wakeup the runtime asked for.
      next = wake_ms_ >= 0 ? wake_ms_ : kNever;
    }
  } else {
    for (std::uint16_t p = config_.self + 1; p < config_.agent_count; ++p)
      if (peer_link_[p] == kNoLink && dial_[p].link == kNoLink)
        next = std::min(next, dial_[p].next_ms);
    if (config_.host && host_.state == Link::State::kIdle)
      next = std::min(next, host_dial_.next_ms);
    if (!accepting_) next = std::min(next, steady_ms() + kAcceptRetryMs);
  }
  boost::system::error_code ignored;
  if (next == kNever) {
    // Nothing to wait for: a pending wait would keep the io_context (and a stopping agent) alive.
    if (timer_waiting_) timer_->cancel(ignored);
    return;
  }
  if (timer_waiting_) {
    if (next < timer_at_ms_) {
      boost::system::error_code ec;
      timer_->cancel(ec);  // the aborted wait re-arms with the earlier deadline
    }
    return;
  }
  timer_waiting_ = true;
  timer_at_ms_ = next;
  // The one call here without an error_code overload (outside Asio's deprecated API): the
  // reactor's timer service reports no errors, so it cannot throw.
  timer_->expires_at(SteadyClock::time_point(std::chrono::milliseconds(next)));
  timer_->async_wait(
      bind_memory(timer_memory_, [this](const boost::system::error_code& e) { on_timer(e); }));
}

void Node::on_timer(const boost::system::error_code&) {
  timer_waiting_ = false;
  housekeeping();
}

void Node::housekeeping() {
  const std::int64_t now = steady_ms();
  for (std::uint16_t i = 0; i < pool_.size(); ++i)
    if (pool_[i].state == Link::State::kHandshake && pool_[i].deadline_ms <= now) {
      bump(stats_.handshake_failures);
      close_link(i);
    }
  if (host_.state == Link::State::kHandshake && host_.deadline_ms <= now) {
    bump(stats_.handshake_failures);
    close_link(kHostLink);
  }
  if (stopping_ && host_.close_when_flushed && host_.state == Link::State::kOpen &&
      now >= stop_deadline_ms_)
    close_link(kHostLink);
  dial_due(now);
  if (!accepting_) start_accept();
  if (wake_ms_ >= 0 && wake_ms_ <= now) {
    wake_ms_ = -1;
    events_->on_wakeup();
  }
  arm_timer();
}

}  // namespace couplet::firmware::net
