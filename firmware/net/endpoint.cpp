#include "firmware/net/endpoint.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdio>
#include <cstring>

namespace couplet::firmware::net {

Status resolve_endpoint(const char* host, std::size_t host_bytes, std::uint16_t port,
                        Tcp::endpoint& out, char* error, std::size_t error_bytes) {
  if (error_bytes > 0) error[0] = '\0';
  const std::size_t len = strnlen(host, host_bytes);
  if (len == 0 || len == host_bytes || port == 0) {
    std::snprintf(error, error_bytes, "empty or unterminated host, or port 0");
    return Status::kInvalidArgument;
  }
  char name[256];
  std::memcpy(name, host, len);
  name[len] = '\0';
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(static_cast<const char*>(name), ec);
  if (!ec) {
    out = Tcp::endpoint(address, port);
    return Status::kOk;
  }
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(name, nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    std::snprintf(error, error_bytes, "cannot resolve '%s': %s", name,
                  rc != 0 ? ::gai_strerror(rc) : "no address");
    if (found != nullptr) ::freeaddrinfo(found);
    return Status::kNotFound;
  }
  Status st = Status::kNotFound;
  for (const addrinfo* a = found; a != nullptr; a = a->ai_next) {
    if (a->ai_family == AF_INET && a->ai_addrlen >= sizeof(sockaddr_in)) {
      sockaddr_in v4{};
      std::memcpy(&v4, a->ai_addr, sizeof v4);
      out = Tcp::endpoint(asio::ip::address_v4(ntohl(v4.sin_addr.s_addr)), port);
    } else if (a->ai_family == AF_INET6 && a->ai_addrlen >= sizeof(sockaddr_in6)) {
      sockaddr_in6 v6{};
      std::memcpy(&v6, a->ai_addr, sizeof v6);
      asio::ip::address_v6::bytes_type bytes{};
      std::memcpy(bytes.data(), &v6.sin6_addr, bytes.size());
      out = Tcp::endpoint(asio::ip::address_v6(bytes, v6.sin6_scope_id), port);
    } else {
      continue;
    }
    st = Status::kOk;
    break;
  }
  ::freeaddrinfo(found);
  if (st != Status::kOk)
    std::snprintf(error, error_bytes, "cannot resolve '%s': no IPv4 or IPv6 address", name);
  return st;
}

void format_address(const asio::ip::address& a, char* out, std::size_t out_bytes) {
  if (a.is_v4()) {
    const auto b = a.to_v4().to_bytes();
    std::snprintf(out, out_bytes, "%u.%u.%u.%u", b[0], b[1], b[2], b[3]);
    return;
  }
  char text[INET6_ADDRSTRLEN] = {};
  const auto b = a.to_v6().to_bytes();
  if (::inet_ntop(AF_INET6, b.data(), text, sizeof text) == nullptr) text[0] = '\0';
  std::snprintf(out, out_bytes, "[%s]", text);
}

void format_endpoint(const Tcp::endpoint& e, char* out, std::size_t out_bytes) {
  char address[kAddressTextBytes];
  format_address(e.address(), address, sizeof address);
  std::snprintf(out, out_bytes, "%s:%u", address, static_cast<unsigned>(e.port()));
}

}  // namespace couplet::firmware::net
