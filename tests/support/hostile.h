// Test helpers that play a hostile peer against an agent's or the host's port: blocking sockets
// that connect, send bytes and report whether the other end hung up.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <random>
#include <vector>

#include "shared/wire/codec.h"

namespace couplet::testing {

class RawClient {
 public:
  explicit RawClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = fd_ >= 0 && ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  [[nodiscard]] bool connected() const { return connected_; }

  // Sends everything; false once the other end has closed (EPIPE / ECONNRESET).
  bool send(const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }

  // Waits up to `ms` for the other end to close the connection, discarding what it sends.
  bool closed_within(int ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    std::uint8_t buf[4096];
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{fd_, POLLIN, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            until - std::chrono::steady_clock::now())
                            .count();
      if (::poll(&p, 1, static_cast<int>(left > 0 ? left : 0)) <= 0) continue;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return true;
    }
    return false;
  }

  // Reads whatever arrives within `ms` (e.g. a HelloAck).
  std::vector<std::uint8_t> read_for(int ms) {
    std::vector<std::uint8_t> out;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    std::uint8_t buf[4096];
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 10) <= 0) continue;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.insert(out.end(), buf, buf + n);
    }
    return out;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

inline std::vector<std::uint8_t> garbage(std::size_t n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> out(n);
  for (auto& b : out) b = static_cast<std::uint8_t>(rng());
  return out;
}

inline std::vector<std::uint8_t> frame(const wire::Key& key, std::uint16_t sender,
                                       std::uint32_t sequence, const wire::Message& m) {
  std::vector<std::uint8_t> out(wire::kMaxFrameSize);
  const auto n = wire::encode_frame(key, sender, sequence, 0, m, out);
  out.resize(n.ok() ? *n : 0);
  return out;
}

// A key nobody deployed.
inline wire::Key wrong_key() {
  wire::Key k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i) k.bytes[i] = static_cast<std::uint8_t>(0xA5 ^ i);
  return k;
}

// `count` Heartbeats sealed with a key the agent does not know.
inline std::vector<std::uint8_t> flood(std::size_t count, std::uint16_t sender) {
  std::vector<std::uint8_t> out;
  const wire::Key k = wrong_key();
  for (std::size_t i = 0; i < count; ++i) {
    const auto f = frame(k, sender, static_cast<std::uint32_t>(i + 1), wire::Heartbeat{});
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

}  // namespace couplet::testing
