// One or more valid messages of every wire type, with fields away from their defaults, for the
// protocol tests and the allocation test.
#pragma once

#include <cstdint>
#include <vector>

#include "shared/wire/frame.h"
#include "shared/wire/messages.h"

namespace couplet::wire::testing {

// libsodium is started before any test runs; frame_test checks that it worked.
inline const bool kWireReady = init() == Status::kOk;

inline Key key_of(std::uint8_t seed) {
  Key k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i)
    k.bytes[i] = static_cast<std::uint8_t>(seed * 31 + i * 7 + 1);
  return k;
}

inline Ephemeral ephemeral_of(std::uint8_t seed) {
  Ephemeral e;
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = static_cast<std::uint8_t>(seed ^ (i * 13));
  return e;
}

inline Proof proof_of(std::uint8_t seed) {
  Proof p;
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(seed ^ (i * 29));
  return p;
}

inline std::vector<Message> sample_messages() {
  std::vector<Message> out;
  out.push_back(Hello{3, ephemeral_of(1), Role::kAgent, kHelloRestarted});
  out.push_back(Hello{kHostSender, ephemeral_of(2), Role::kHost, 0});
  out.push_back(HelloAck{7, ephemeral_of(3), proof_of(4)});
  out.push_back(HelloProof{kHostSender, proof_of(5)});
  out.push_back(Heartbeat{8191, 0xFBEEF, Mode::kLocked, 3, 17});  // a region above 16 bits
  out.push_back(Request{0xDEADBEEF, 12, 0x8000000000000003ull, 513, 63, 4096, 123456, 2});
  out.push_back(Request{1, 0, 1, kMaxWorkspaceRegions - 1, 0, 0, 0, 0});
  out.push_back(Bid{77, 12, 63, -123456, 255, kBidAlreadyServing});
  out.push_back(Bid{78, 12, 0, 0x7FFFFFFF, 0, 0});
  out.push_back(Reply{5, 12, 77, 17});
  Confirm c{12, 77, 0x30000, {}};
  for (int h : {5, 6, 200}) (void)c.helpers.push_back(static_cast<std::uint16_t>(h));
  out.push_back(c);
  out.push_back(Confirm{1, 2, 1, {}});
  out.push_back(Warning{9, 4, 4, FailureKind::kBreak, 2, 100, 7, 0xF0F0, 4});
  out.push_back(Warning{10, 4, 2, FailureKind::kCrash, 15, 0, 65536, 1, 9});
  out.push_back(Inherit{9, 11, 4200});
  out.push_back(Return{9, 4, 321});
  out.push_back(Start{1700000000123ull, ClockMode::kRealtime, 0x0123456789ABCDEFull, 10000, 50});
  out.push_back(Start{0, ClockMode::kLockstep, 42, 1000, 100});
  out.push_back(Tick{0xFFFFFFFE, 513});
  TickDone small{41, {}};
  for (int p : {0, 3, 9})
    (void)small.sent.push_back({static_cast<std::uint16_t>(p), static_cast<std::uint16_t>(p + 1)});
  out.push_back(small);
  TickDone full{42, {}};  // the largest payload of all
  for (std::uint16_t p = 0; p < kMaxTickDonePeers; ++p)
    (void)full.sent.push_back({p, static_cast<std::uint16_t>(p * 257)});
  out.push_back(full);
  out.push_back(TickDone{43, {}});
  out.push_back(Break{255});
  out.push_back(Repair{0});
  out.push_back(Stop{});
  out.push_back(Trace{123456, 3, TraceEvent::kElected, 40, 8000, 12, 77, 0x10, -5});
  out.push_back(Trace{0, 0, TraceEvent::kArrive, 1, 2, std::nullopt, std::nullopt, 0, 0});
  out.push_back(Trace{9, 5, TraceEvent::kArrive, 69631, 2, std::nullopt, std::nullopt, 0, 0});
  out.push_back(Trace{1, 1, TraceEvent::kStop, 1, 2, std::nullopt, 0xFFFFFFFF, 0, 1});
  return out;
}

}  // namespace couplet::wire::testing
