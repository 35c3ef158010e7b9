// An endpoint of the deployment record (a peer's or the control host's host field and port) as a
// TCP endpoint: a numeric IPv4 or IPv6 address as it is, a host name through the system resolver
// (getaddrinfo: /etc/hosts, DNS). Resolution allocates, so the agent does it once at boot, before
// the runtime starts and the no-heap-after-boot rule applies (docs/inventory.md); an address that
// changes later needs a restart of the agent.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/net/node.h"
#include "shared/core/status.h"

namespace couplet::firmware::net {

// `host` is NUL-padded within `host_bytes` (deploy::kHostBytes). kInvalidArgument for an empty or
// unterminated host or port 0, kNotFound when a name does not resolve (the resolver's reason in
// `error`, which always ends up NUL-terminated). A name with several addresses gives the first
// the resolver lists (its order follows RFC 6724 and /etc/gai.conf).
[[nodiscard]] Status resolve_endpoint(const char* host, std::size_t host_bytes, std::uint16_t port,
                                      Tcp::endpoint& out, char* error, std::size_t error_bytes);

// The longest address text format_address writes, NUL included: a bracketed IPv6 address.
inline constexpr std::size_t kAddressTextBytes = 48;

// "10.0.0.2", "[fd00::2]": the address alone, IPv6 in brackets, into `out`.
void format_address(const asio::ip::address& a, char* out, std::size_t out_bytes);

// "10.0.0.2:47100", "[fd00::2]:47100": the address of `e` with its port, into `out`.
void format_endpoint(const Tcp::endpoint& e, char* out, std::size_t out_bytes);

}  // namespace couplet::firmware::net
