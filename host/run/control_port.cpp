#include "host/run/control_port.h"

#include <sys/resource.h>

#include <boost/asio/buffer.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>
#include <stdexcept>
#include <string>

#include "host/util/error.h"

namespace couplet::run {
namespace {

using Tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr std::chrono::milliseconds kSweepPeriod{100};

std::uint64_t source_of(const asio::ip::address& a) {
  if (a.is_v4()) return a.to_v4().to_uint();
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the 16 bytes
  for (const std::uint8_t b : a.to_v6().to_bytes()) h = (h ^ b) * 1099511628211ull;
  return h;
}

}  // namespace

void raise_open_file_limit() {
  rlimit lim{};
  if (::getrlimit(RLIMIT_NOFILE, &lim) != 0 || lim.rlim_cur >= lim.rlim_max) return;
  lim.rlim_cur = lim.rlim_max;
  (void)::setrlimit(RLIMIT_NOFILE, &lim);
}

ControlPort::ControlPort(asio::io_context& io, const wire::KeyPair& identity,
                         std::vector<wire::PublicKey> agent_keys, Events events)
    : io_(io),
      identity_(identity),
      agent_keys_(std::move(agent_keys)),
      agents_(agent_keys_.size()),
      current_(agents_, nullptr),
      events_(std::move(events)),
      acceptor_(io),
      accepting_(io),
      retry_timer_(io),
      sweep_timer_(io),
      encoder_(wire::kHostSender) {}

void ControlPort::listen(const Tcp::endpoint& at) {
  raise_open_file_limit();
  boost::system::error_code ec;
  acceptor_.open(at.protocol(), ec);
  if (!ec) acceptor_.set_option(Tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(at, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw UserError("cannot listen for the agents on " + at.address().to_string() + ":" +
                    std::to_string(at.port()) + ": " + ec.message());
  start_accept();
  arm_sweep();
}

void ControlPort::stop_accepting() {
  stopped_ = true;
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  retry_timer_.cancel();
  sweep_timer_.cancel();
}

std::size_t ControlPort::pending() const {
  std::size_t n = 0;
  for (const auto& l : links_) n += !l->closed && !l->agent ? 1 : 0;
  return n;
}

std::size_t ControlPort::buffers() const {
  std::size_t n = 0;
  for (const auto& l : links_) n += l->rx ? 1 : 0;
  return n;
}

// --- accepting --------------------------------------------------------------------------------

void ControlPort::start_accept() {
  if (stopped_) return;
  acceptor_.async_accept(accepting_,
                         [this](const boost::system::error_code& ec) { on_accept(ec); });
}

void ControlPort::on_accept(const boost::system::error_code& ec) {
  if (stopped_) return;
  if (ec) {
    // Out of descriptors, or a connection reset before it was taken: pause, then go on.
    ++stats_.accept_errors;
    boost::system::error_code ignored;
    accepting_.close(ignored);
    retry_timer_.expires_after(kAcceptRetry);
    retry_timer_.async_wait([this](const boost::system::error_code& e) {
      if (!e) start_accept();
    });
    return;
  }
  ++stats_.accepted;
  links_.push_back(std::make_unique<ControlLink>(std::move(accepting_)));
  accepting_ = Tcp::socket(io_);
  ControlLink* c = links_.back().get();
  c->self = std::prev(links_.end());
  c->accepted = Clock::now();
  boost::system::error_code e2;
  c->source = source_of(c->socket.remote_endpoint(e2).address());
  c->socket.set_option(Tcp::no_delay(true), e2);
  c->rx = std::make_unique<wire::PeerSessionBuffer<kControlRxBytes>>();
  c->rx->reset(wire::handshake_frame_key());
  c->tx_key = wire::handshake_frame_key();
  c->handshake.start_responder(identity_, wire::kHostSender, wire::generate_keypair());
  start_read(c);
  if (!c->closed) enforce_caps(c);
  start_accept();
}

void ControlPort::enforce_caps(ControlLink* newcomer) {
  std::size_t pending = 0, from_source = 0;
  ControlLink* oldest = nullptr;
  ControlLink* oldest_here = nullptr;
  for (const auto& p : links_) {
    ControlLink* l = p.get();
    if (l->closed || l->agent) continue;
    ++pending;
    if (l->vouched) continue;
    const bool here = l->source == newcomer->source;
    if (here) ++from_source;
    if (l == newcomer) continue;
    if (oldest == nullptr || l->accepted < oldest->accepted) oldest = l;
    if (here && (oldest_here == nullptr || l->accepted < oldest_here->accepted)) oldest_here = l;
  }
  const bool over_source = from_source > kMaxControlPendingPerSource;
  const bool over_all = pending > kMaxControlPending;
  ControlLink* evict = over_source ? oldest_here : nullptr;
  if (evict == nullptr && over_all) evict = oldest;
  if (evict == nullptr && (over_source || over_all)) evict = newcomer;  // all others said Hello
  if (evict == nullptr) return;
  ++stats_.evicted;
  close(evict);
}

// --- receiving --------------------------------------------------------------------------------

void ControlPort::start_read(ControlLink* c) {
  if (c->closed || c->reading) return;
  const auto space = c->rx->writable();
  if (space.empty()) {
    close(c);
    return;
  }
  c->reading = true;
  c->socket.async_read_some(
      asio::buffer(space.data(), space.size()),
      [this, c](const boost::system::error_code& ec, std::size_t n) { on_read(c, ec, n); });
}

void ControlPort::on_read(ControlLink* c, const boost::system::error_code& ec, std::size_t n) {
  c->reading = false;
  if (c->closed) {
    release_if_done(c);
    return;
  }
  if (ec) {
    c->rx->end_of_stream();
    close(c);
    return;
  }
  c->rx->commit(n);
  wire::Received m;
  for (;;) {
    const std::uint64_t before = c->rx->drops().frames();
    const wire::StreamEvent ev = c->rx->poll(m);
    if (ev == wire::StreamEvent::kClose || (!c->agent && c->rx->drops().frames() != before)) {
      if (!c->agent) ++stats_.refused;
      close(c);  // a stranger or a broken stream on the control port
      return;
    }
    if (ev == wire::StreamEvent::kNeedMore) break;
    on_frame(c, m);
    if (c->closed) return;
  }
  start_read(c);
}

void ControlPort::on_frame(ControlLink* c, const wire::Received& m) {
  if (c->agent) {
    events_.on_message(c, m);
    return;
  }
  handshake_step(c, m);
}

void ControlPort::handshake_step(ControlLink* c, const wire::Received& m) {
  const std::uint16_t sender = m.header.sender;
  if (const auto* hello = std::get_if<wire::Hello>(&m.message)) {
    // The agent must prove the key its index has in the peer table; the host proves its own.
    if (hello->agent >= agents_) {
      ++stats_.refused;
      close(c);
      return;
    }
    const auto ack = c->handshake.on_hello(sender, *hello, agent_keys_[hello->agent]);
    if (!ack.ok()) {
      ++stats_.refused;
      close(c);
      return;
    }
    c->vouched = true;
    send(c, 0, *ack);
    return;
  }
  if (const auto* proof = std::get_if<wire::HelloProof>(&m.message)) {
    if (c->handshake.on_proof(sender, *proof) != Status::kOk) {
      ++stats_.refused;
      close(c);
      return;
    }
    const std::uint16_t agent = *c->handshake.peer();
    c->agent = agent;
    c->rx->set_session_key(c->handshake.session_key());
    c->tx_key = c->handshake.session_key();
    // The latest link that proves the index's key is the agent's (it dialled again): it
    // replaces an earlier one, which never wins just by having come first.
    ControlLink* old = current_[agent];
    current_[agent] = c;
    events_.on_link(c);
    if (old != nullptr && !old->closed) {
      ++stats_.replaced;
      close(old);
    }
    return;
  }
  ++stats_.refused;
  close(c);
}

// --- sending ----------------------------------------------------------------------------------

void ControlPort::send(ControlLink* c, std::uint32_t tick, const wire::Message& m) {
  if (c == nullptr || c->closed) return;
  std::array<std::uint8_t, wire::kMaxFrameSize> frame;
  const auto n = encoder_.encode(c->tx_key, tick, m, frame);
  if (!n.ok())
    throw std::logic_error(std::string("cannot encode a control frame: ") + to_string(n.status()));
  c->pending.insert(c->pending.end(), frame.begin(), frame.begin() + static_cast<long>(*n));
  start_write(c);
}

void ControlPort::start_write(ControlLink* c) {
  if (c->writing || c->pending.empty() || c->closed) return;
  c->in_flight.swap(c->pending);
  c->pending.clear();
  c->writing = true;
  asio::async_write(c->socket, asio::buffer(c->in_flight),
                    [this, c](const boost::system::error_code& ec, std::size_t) {
                      c->writing = false;
                      c->in_flight.clear();
                      if (c->closed) {
                        release_if_done(c);
                        return;
                      }
                      if (ec) {
                        close(c);
                        return;
                      }
                      start_write(c);
                    });
}

// --- closing ----------------------------------------------------------------------------------

void ControlPort::close(ControlLink* c) {
  if (c == nullptr || c->closed) return;
  c->closed = true;
  boost::system::error_code ignored;
  c->socket.close(ignored);
  c->rx.reset();
  std::vector<std::uint8_t>().swap(c->pending);
  if (c->agent && events_.on_closed) events_.on_closed(c);
  release_if_done(c);
}

void ControlPort::release_if_done(ControlLink* c) {
  // An authenticated link stays (without its buffers) while the run may still name it. The
  // others go after the handler at hand, which may still look at `c`.
  if (!c->closed || c->reading || c->writing || c->agent || c->erase_posted) return;
  c->erase_posted = true;
  asio::post(io_, [this, c] { links_.erase(c->self); });
}

// --- time -------------------------------------------------------------------------------------

void ControlPort::arm_sweep() {
  if (stopped_) return;
  sweep_timer_.expires_after(kSweepPeriod);
  sweep_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    sweep();
    arm_sweep();
  });
}

void ControlPort::sweep() {
  const auto now = Clock::now();
  std::vector<ControlLink*> late;
  for (const auto& l : links_)
    if (!l->closed && !l->agent && now - l->accepted >= kControlHandshakeTimeout)
      late.push_back(l.get());
  for (ControlLink* l : late) {
    ++stats_.timed_out;
    close(l);
  }
}

}  // namespace couplet::run
