// The host's end of the agents' control links: the acceptor, each connection's handshake, and
// the bounds that keep strangers from holding the port (docs/protocol.md §8).
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <optional>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"

namespace couplet::run {

// Bounds of the control port. Unauthenticated connections hold at most kMaxControlPending
// slots (kMaxControlPendingPerSource from one address); a newcomer beyond that evicts the
// oldest stranger (no valid Hello yet), so the acceptor never stops and an agent, whose Hello
// arrives with its connection, is never kept waiting by silent sockets. Each gets
// kControlHandshakeTimeout in all. Receive buffers are allocated at accept and freed on close:
// the memory strangers can hold is kMaxControlPending x kControlRxBytes, whatever their number.
inline constexpr std::size_t kControlRxBytes = 16 * 1024;
inline constexpr std::size_t kMaxControlPending = 64;
inline constexpr std::size_t kMaxControlPendingPerSource = 48;
inline constexpr std::chrono::milliseconds kControlHandshakeTimeout{3000};
inline constexpr std::chrono::milliseconds kAcceptRetry{100};  // after an accept error (EMFILE)

namespace asio = boost::asio;

// One control connection on the host side.
struct ControlLink {
  explicit ControlLink(asio::ip::tcp::socket s) : socket(std::move(s)) {}
  asio::ip::tcp::socket socket;
  std::unique_ptr<wire::PeerSessionBuffer<kControlRxBytes>> rx;  // null once closed
  wire::Handshake handshake;
  wire::Key tx_key;
  std::optional<std::uint16_t> agent;  // once authenticated
  std::vector<std::uint8_t> pending;   // frames waiting for the socket
  std::vector<std::uint8_t> in_flight;
  std::chrono::steady_clock::time_point accepted;
  std::uint64_t source = 0;  // the peer's address
  bool vouched = false;      // sent a valid Hello
  bool reading = false;
  bool writing = false;
  bool closed = false;
  bool erase_posted = false;
  std::list<std::unique_ptr<ControlLink>>::iterator self;
};

struct ControlStats {
  std::uint64_t accepted = 0;
  std::uint64_t evicted = 0;    // strangers closed for a newer connection
  std::uint64_t timed_out = 0;  // handshakes not done within kControlHandshakeTimeout
  std::uint64_t refused = 0;    // a bad first frame or handshake
  std::uint64_t accept_errors = 0;
  std::uint64_t replaced = 0;  // authenticated links replaced by a later one for the same index
};

class ControlPort {
 public:
  struct Events {
    std::function<void(ControlLink*)> on_link;  // authenticated: link->agent is set
    std::function<void(ControlLink*, const wire::Received&)> on_message;
    std::function<void(ControlLink*)> on_closed;  // an authenticated link ended
  };

  // `identity` is the host's key pair; `agent_keys[i]` the public key agent i's handshake must
  // prove (from the peer table).
  ControlPort(asio::io_context& io, const wire::KeyPair& identity,
              std::vector<wire::PublicKey> agent_keys, Events events);
  ControlPort(const ControlPort&) = delete;
  ControlPort& operator=(const ControlPort&) = delete;

  // Raises the open-file limit, binds and starts accepting. Throws UserError.
  void listen(const asio::ip::tcp::endpoint& at);
  void stop_accepting();

  // Queues one frame (nothing for a null or closed link).
  void send(ControlLink* c, std::uint32_t tick, const wire::Message& m);
  void close(ControlLink* c);

  [[nodiscard]] const ControlStats& stats() const { return stats_; }
  // Connections not yet authenticated, and receive buffers currently allocated.
  [[nodiscard]] std::size_t pending() const;
  [[nodiscard]] std::size_t buffers() const;

 private:
  void start_accept();
  void on_accept(const boost::system::error_code& ec);
  void enforce_caps(ControlLink* newcomer);
  void start_read(ControlLink* c);
  void on_read(ControlLink* c, const boost::system::error_code& ec, std::size_t n);
  void on_frame(ControlLink* c, const wire::Received& m);
  void handshake_step(ControlLink* c, const wire::Received& m);
  void start_write(ControlLink* c);
  void release_if_done(ControlLink* c);
  void arm_sweep();
  void sweep();

  asio::io_context& io_;
  wire::KeyPair identity_;
  std::vector<wire::PublicKey> agent_keys_;
  std::size_t agents_;
  std::vector<ControlLink*> current_;  // the latest authenticated link of each agent
  Events events_;
  asio::ip::tcp::acceptor acceptor_;
  asio::ip::tcp::socket accepting_;
  asio::steady_timer retry_timer_;
  asio::steady_timer sweep_timer_;
  wire::FrameEncoder encoder_;
  std::list<std::unique_ptr<ControlLink>> links_;
  ControlStats stats_{};
  bool stopped_ = false;
};

// Raises the soft limit on open files to the hard limit (a run holds a socket per agent, and
// strangers' sockets until they are closed).
void raise_open_file_limit();

}  // namespace couplet::run
