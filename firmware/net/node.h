// The agent's network shell (docs/protocol.md; docs/style.md §4):
// one authenticated TCP connection per peer pair (the lower agent index dials the higher), the
// control link to the host (the agent dials), a fixed pool of links with fixed receive and
// transmit rings, handler memory for every asynchronous operation, reconnects with bounded
// backoff, and drop accounting for garbage, floods and failed handshakes. Single-threaded over
// one io_context; errors are values, nothing here throws or allocates after start().
#pragma once

#include <array>
#include <bitset>
#include <boost/asio/basic_socket_acceptor.hpp>
#include <boost/asio/basic_stream_socket.hpp>
#include <boost/asio/basic_waitable_timer.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <span>

#include "firmware/net/byte_ring.h"
#include "firmware/net/handler_memory.h"
#include "shared/core/capacity.h"
#include "shared/core/status.h"
#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"

namespace couplet::firmware::net {

namespace asio = boost::asio;
using Tcp = asio::ip::tcp;
using Executor = asio::io_context::executor_type;
using Socket = asio::basic_stream_socket<Tcp, Executor>;
using Acceptor = asio::basic_socket_acceptor<Tcp, Executor>;
using SteadyClock = std::chrono::steady_clock;
using Timer = asio::basic_waitable_timer<SteadyClock, asio::wait_traits<SteadyClock>, Executor>;

// Accepted sockets (docs/protocol.md §8). The listener never stops accepting: when kMaxPending
// handshakes are in progress, or kMaxPendingPerSource from one address, the oldest *stranger*
// (accepted, no valid first handshake message yet) is closed for the newcomer. A stranger gets
// kHelloTimeoutMs to send that message, then kHandshakeTimeoutMs in all. Bound: a dialler whose
// first message arrives with its connection (as every agent's does) is read in the reactor turn
// that accepts it, is no longer a stranger, and finishes its handshake one round trip later,
// however many silent or slow sockets arrive around it; an unlucky one is evicted at worst and
// redials within kBackoffMaxMs.
inline constexpr std::size_t kMaxPending = 8;
inline constexpr std::size_t kMaxPendingPerSource = 6;
inline constexpr std::int64_t kHelloTimeoutMs = 1000;
// Links: one per peer, the pending handshakes, and slack for links still closing.
inline constexpr std::size_t kPoolLinks = kMaxAgents + 2 * kMaxPending;
inline constexpr std::size_t kRxBytes = 2048;      // >= one largest frame (wire::kMaxFrameSize)
inline constexpr std::size_t kPeerTxBytes = 4096;  // a tick's frames to one peer, many times over
inline constexpr std::size_t kHostTxBytes = 64 * 1024;  // a tick's traces (kMaxTraces frames) x 4
inline constexpr std::uint32_t kMaxDropsPerLink = 64;   // refused frames before an open link closes
inline constexpr std::int64_t kHandshakeTimeoutMs =
    3000;  // a whole handshake on an accepted socket
// A peer we dialled may sit in a busy responder's accept backlog for a while (200 agents booting
// on two cores); giving up early only costs a redial and another wait.
inline constexpr std::int64_t kDialHandshakeTimeoutMs = 10000;
inline constexpr std::int64_t kBackoffFirstMs = 200;
inline constexpr std::int64_t kBackoffMaxMs = 2000;
inline constexpr std::int64_t kFlushTimeoutMs = 2000;  // host link drain at shutdown
inline constexpr std::uint16_t kNoLink = 0xFFFF;

static_assert(kRxBytes >= wire::kMaxFrameSize && kPeerTxBytes >= wire::kMaxFrameSize);

[[nodiscard]] std::int64_t steady_ms();

struct NodeConfig {
  std::uint16_t self = 0;
  std::uint16_t agent_count = 0;
  wire::KeyPair identity;                             // this agent's static key pair
  std::array<wire::PublicKey, kMaxAgents> peer_keys;  // every agent's (empty: revoked, refused)
  wire::PublicKey host_key;                           // the control host's static key
  std::array<Tcp::endpoint, kMaxAgents> peers;        // listening endpoint of every agent (own too)
  std::optional<Tcp::endpoint> host;  // control link; none for a host-less test mesh
  std::uint8_t hello_flags = 0;       // wire::kHelloRestarted after a repair
  std::bitset<kMaxAgents> absent;     // peers known to be down: the mesh is complete
                                      // without them (a restart during a run)
};

// Why frames or connections were refused, beyond the per-link wire::DropCounters.
struct NetStats {
  wire::DropCounters drops;              // every link's refused frames, summed when it closes
  std::uint32_t handshake_failures = 0;  // a bad Hello, ack or proof, or the timeout ran out
  std::uint32_t evicted = 0;             // strangers closed to make room for a newer connection
  std::uint32_t accepted = 0;            // connections accepted on the listener
  std::uint32_t refused = 0;             // authenticated, but not a peer this end accepts
  std::uint32_t closed_for_drops = 0;    // an open link closed after kMaxDropsPerLink
  std::uint32_t connect_failures = 0;
  std::uint32_t links_lost = 0;     // open links that ended
  std::uint32_t tx_overflow = 0;    // a frame did not fit its link's ring (not sent)
  std::uint32_t not_connected = 0;  // a frame for a peer with no open link (not sent)
  std::uint32_t encode_errors = 0;
  std::array<std::uint32_t, 64> sent{};      // frames queued, by wire::MessageType
  std::array<std::uint32_t, 64> received{};  // frames accepted, by wire::MessageType
};

// What the shell reports to the runtime above it. Called from inside the io_context's handlers.
class NodeEvents {
 public:
  // An authenticated, fresh, well-formed frame from an agent or from the host.
  virtual void on_peer_message(std::uint16_t peer, const wire::Received& m) = 0;
  virtual void on_host_message(const wire::Received& m) = 0;
  // `peer` is wire::kHostSender for the control link.
  virtual void on_link_up(std::uint16_t peer) = 0;
  virtual void on_link_down(std::uint16_t peer) = 0;
  // The deadline given to Node::wake_at() has passed.
  virtual void on_wakeup() = 0;

 protected:
  ~NodeEvents() = default;
};

// One TCP connection: socket, receive session (reassembly, authentication, replay window),
// transmit ring and handshake state.
class Link {
 public:
  enum class State : std::uint8_t { kIdle, kConnecting, kHandshake, kOpen, kClosing };

  explicit Link(std::span<std::uint8_t> tx_storage) : tx(tx_storage) {}
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  std::optional<Socket> socket;
  wire::PeerSessionBuffer<kRxBytes> rx;
  ByteRing tx;
  wire::Handshake handshake;
  wire::Key tx_key;            // the public handshake frame key until the handshake is done, then S
  HandlerMemory read_memory;   // read, or accept for a link being accepted into
  HandlerMemory write_memory;  // write, or connect
  State state = State::kIdle;
  bool reading = false;
  bool writing = false;
  bool initiator = false;
  bool host = false;
  bool close_when_flushed = false;
  std::uint16_t peer = 0;  // whom we dialled, then who authenticated
  std::int64_t deadline_ms = 0;
  // Accepted links: when, from which address (IPv4, or a hash of IPv6), and whether its first
  // handshake message was valid (then it is no stranger and is not evicted).
  std::int64_t accepted_ms = 0;
  std::uint32_t source = 0;
  bool vouched = false;
};

template <std::size_t kTx>
class LinkBuffer : private ByteRingStorage<kTx>, public Link {
 public:
  LinkBuffer() : Link(std::span<std::uint8_t>(this->byte_ring_storage_)) {}
};

// The peer links, constructed at start() for the deployment's size only: a global Node then
// costs no start-up time and no resident memory for links a small team never uses.
class LinkPool {
 public:
  using Item = LinkBuffer<kPeerTxBytes>;

  LinkPool() = default;
  LinkPool(const LinkPool&) = delete;
  LinkPool& operator=(const LinkPool&) = delete;
  ~LinkPool() {
    for (std::size_t i = 0; i < size_; ++i) (*this)[i].~Item();
  }

  // Constructs links up to `n` (at most kPoolLinks).
  void construct(std::size_t n) {
    for (; size_ < n && size_ < kPoolLinks; ++size_) new (storage_ + size_ * sizeof(Item)) Item();
  }
  [[nodiscard]] Item& operator[](std::size_t i) { return begin()[i]; }
  [[nodiscard]] const Item& operator[](std::size_t i) const { return begin()[i]; }
  [[nodiscard]] Item* begin() { return std::launder(reinterpret_cast<Item*>(storage_)); }
  [[nodiscard]] Item* end() { return begin() + size_; }
  [[nodiscard]] const Item* begin() const {
    return std::launder(reinterpret_cast<const Item*>(storage_));
  }
  [[nodiscard]] const Item* end() const { return begin() + size_; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] static constexpr std::size_t bytes() { return kPoolLinks * sizeof(Item); }

 private:
  alignas(Item) unsigned char storage_[kPoolLinks * sizeof(Item)];
  std::size_t size_ = 0;
};

class Node {
 public:
  Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // Binds the listener on config.peers[self], starts accepting, dials every higher peer and the
  // host. kInvalidArgument (bad config), kUnavailable (cannot listen: the message in last_error).
  [[nodiscard]] Status start(asio::io_context& io, const NodeConfig& config, NodeEvents& events);

  // Queues one frame stamped `tick`. kUnavailable when the link is not open, kCapacityExceeded
  // when its ring is full; either way nothing is sent and the frame is counted in stats().
  [[nodiscard]] Status send_peer(std::uint16_t peer, std::uint32_t tick, const wire::Message& m);
  [[nodiscard]] Status send_host(std::uint32_t tick, const wire::Message& m);

  // Every peer link and the host link (when configured) are open.
  [[nodiscard]] bool mesh_complete() const;
  [[nodiscard]] bool peer_open(std::uint16_t peer) const;
  [[nodiscard]] bool host_open() const;
  [[nodiscard]] std::size_t open_peers() const;

  // Calls NodeEvents::on_wakeup once `steady_ms() >= at_ms` (replaces an earlier request).
  void wake_at(std::int64_t at_ms);

  // Stops accepting and dialling, closes every peer link, drains the host link and closes it.
  // The io_context runs out of work once everything is closed (so run() returns).
  void shutdown();
  [[nodiscard]] bool stopping() const { return stopping_; }

  [[nodiscard]] const NetStats& stats() const { return stats_; }
  // stats().drops plus what the open links have refused so far.
  [[nodiscard]] wire::DropCounters all_drops() const;
  [[nodiscard]] std::uint16_t self() const { return config_.self; }
  [[nodiscard]] const char* last_error() const { return last_error_; }
  [[nodiscard]] std::uint16_t listen_port() const { return listen_port_; }

  // Bytes of static storage this shell holds (for --info).
  [[nodiscard]] static constexpr std::size_t pool_bytes() { return LinkPool::bytes(); }
  [[nodiscard]] static constexpr std::size_t host_link_bytes() {
    return sizeof(LinkBuffer<kHostTxBytes>);
  }

 private:
  struct Dial {
    std::int64_t next_ms = 0;
    std::int64_t backoff_ms = kBackoffFirstMs;
    std::uint16_t link = kNoLink;  // a link connecting or handshaking towards this peer
  };

  [[nodiscard]] Link& link(std::uint16_t li) {
    return li == kHostLink ? static_cast<Link&>(host_) : static_cast<Link&>(pool_[li]);
  }
  [[nodiscard]] const Link& link(std::uint16_t li) const {
    return li == kHostLink ? static_cast<const Link&>(host_) : static_cast<const Link&>(pool_[li]);
  }
  [[nodiscard]] std::uint16_t free_link() const;
  // Keeps the accepted handshakes within kMaxPending and kMaxPendingPerSource after `li` joined.
  void enforce_pending_caps(std::uint16_t li);
  [[nodiscard]] bool is_stranger(std::size_t i) const;

  void dial(std::uint16_t li, std::uint16_t peer, const Tcp::endpoint& to);
  void dial_due(std::int64_t now);
  void on_connect(std::uint16_t li, const boost::system::error_code& ec);
  void start_accept();
  void on_accept(std::uint16_t li, const boost::system::error_code& ec);
  void begin_link(std::uint16_t li, bool initiator);
  void start_read(std::uint16_t li);
  void on_read(std::uint16_t li, const boost::system::error_code& ec, std::size_t n);
  // false when the link was closed while handling the frame
  [[nodiscard]] bool dispatch(std::uint16_t li, const wire::Received& m);
  [[nodiscard]] bool handshake_step(std::uint16_t li, const wire::Received& m);
  void open(std::uint16_t li);
  [[nodiscard]] Status queue(std::uint16_t li, std::uint32_t tick, const wire::Message& m);
  void start_write(std::uint16_t li);
  void on_write(std::uint16_t li, const boost::system::error_code& ec, std::size_t n);
  void close_link(std::uint16_t li);
  void release_if_done(std::uint16_t li);
  void schedule_redial(std::uint16_t peer, std::int64_t now);

  void arm_timer();
  void on_timer(const boost::system::error_code& ec);
  void housekeeping();

  static constexpr std::uint16_t kHostLink = 0xFFFE;

  asio::io_context* io_ = nullptr;
  NodeEvents* events_ = nullptr;
  NodeConfig config_{};
  std::optional<Acceptor> acceptor_;
  HandlerMemory timer_memory_;
  std::optional<Timer> timer_;
  bool timer_waiting_ = false;
  std::int64_t timer_at_ms_ = 0;
  std::int64_t wake_ms_ = -1;
  std::int64_t stop_deadline_ms_ = 0;
  bool accepting_ = false;
  std::uint16_t accept_link_ = kNoLink;
  bool started_ = false;
  bool stopping_ = false;
  std::uint16_t listen_port_ = 0;
  std::uint32_t jitter_ = 0;

  LinkPool pool_;
  LinkBuffer<kHostTxBytes> host_;
  std::array<std::uint16_t, kMaxAgents> peer_link_{};  // open link of each peer, or kNoLink
  std::array<Dial, kMaxAgents> dial_{};
  Dial host_dial_{};
  wire::FrameEncoder encoder_{0};
  NetStats stats_{};
  wire::Received scratch_{};  // the frame being dispatched (too large for a handler's stack)
  char last_error_[96] = {};
};

}  // namespace couplet::firmware::net
