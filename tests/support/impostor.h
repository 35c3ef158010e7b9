// Test helper: an impostor that plays one agent towards another agent's port with the shared wire
// code over a blocking socket. It runs the initiator's half of the handshake with whatever key
// pair it holds (a stolen one read out of a deployed binary, or its own) and, once in, sends
// forged peer messages on that link: frames whose fields, or whose header, name another agent.
#pragma once

#include <chrono>
#include <climits>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/deploy/record_writer.h"
#include "shared/deploy/deployment.h"
#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"
#include "tests/support/hostile.h"

namespace couplet::testing {

// What an attacker reads out of one deployed agent binary: its index, its secret key and the peer
// table's public keys (the record is in the file; the mode bits are all that protect it).
struct StolenIdentity {
  std::uint16_t index = 0;
  wire::KeyPair key;
  std::vector<wire::PublicKey> peer_keys;
  wire::PublicKey host_key;
};

inline StolenIdentity steal_identity(const std::string& binary_path) {
  std::ifstream in(binary_path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const std::vector<std::uint8_t> record = deploy::extract_record(bytes);
  std::vector<std::uint64_t> aligned((record.size() + 7) / 8);
  std::memcpy(aligned.data(), record.data(), record.size());
  const auto view = deploy::DeploymentView::from_bytes(
      {reinterpret_cast<const std::uint8_t*>(aligned.data()), record.size()});
  StolenIdentity s;
  if (!view.ok()) return s;
  s.index = view->self();
  std::memcpy(s.key.secret_key.bytes.data(), view->secret_key().data(), deploy::kKeyBytes);
  for (std::size_t a = 0; a < view->agent_count(); ++a) {
    wire::PublicKey k;
    std::memcpy(k.bytes.data(), view->public_key(a).data(), deploy::kKeyBytes);
    s.peer_keys.push_back(k);
  }
  s.key.public_key = s.peer_keys.at(s.index);
  std::memcpy(s.host_key.bytes.data(), view->host_public_key().data(), deploy::kKeyBytes);
  return s;
}

// The initiator's half of a handshake over a raw socket, as agent `claimed` holding `key`.
// A bad proof is still sent, so the responder must refuse it (see hung_up()).
class Impostor {
 public:
  Impostor(std::uint16_t port, std::uint16_t claimed, const wire::KeyPair& key,
           std::uint16_t responder, const wire::PublicKey& responder_key)
      : socket_(port), claimed_(claimed) {
    rx_.reset(wire::handshake_frame_key());
    const wire::Hello hello =
        hs_.start_initiator(key, claimed, responder, responder_key, wire::generate_keypair());
    if (!socket_.send(seal(wire::handshake_frame_key(), claimed, hello))) return;
    const std::optional<wire::Received> ack = receive(2000);
    if (!ack || !std::holds_alternative<wire::HelloAck>(ack->message)) return;
    const auto proof = hs_.on_ack(ack->header.sender, std::get<wire::HelloAck>(ack->message));
    acked_ = true;
    proven_ = proof.ok();
    // Without the claimed key there is no valid proof to send; send one anyway, as a bold
    // impostor would, so the responder has to refuse it rather than just time out.
    const wire::HelloProof p = proven_ ? *proof : wire::HelloProof{claimed, {}};
    if (!socket_.send(seal(wire::handshake_frame_key(), claimed, p))) return;
    if (proven_) session_ = hs_.session_key();
  }

  [[nodiscard]] bool acked() const { return acked_; }    // the responder answered our Hello
  [[nodiscard]] bool proven() const { return proven_; }  // its tag verified: we hold the key
  // The responder hung up within `ms` (it does so at once on a bad proof; a good one leaves the
  // link open until the real holder of the key dials again and replaces it).
  [[nodiscard]] bool hung_up(int ms) { return socket_.closed_within(ms); }
  [[nodiscard]] RawClient& socket() { return socket_; }

  // Sends `m` on the authenticated link with the header naming `sender` (normally the claimed
  // index). false once the other end has hung up.
  bool send(const wire::Message& m, std::uint32_t tick, std::uint16_t sender) {
    std::vector<std::uint8_t> out(wire::kMaxFrameSize);
    const auto n = wire::encode_frame(session_, sender, next_seq_++, tick, m, out);
    if (!n.ok()) return false;
    out.resize(*n);
    return socket_.send(out);
  }
  bool send(const wire::Message& m, std::uint32_t tick = 0) { return send(m, tick, claimed_); }

 private:
  std::vector<std::uint8_t> seal(const wire::Key& k, std::uint16_t sender, const wire::Message& m) {
    std::vector<std::uint8_t> out(wire::kMaxFrameSize);
    const auto n = wire::encode_frame(k, sender, next_seq_++, 0, m, out);
    out.resize(n.ok() ? *n : 0);
    return out;
  }

  std::optional<wire::Received> receive(int ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < until) {
      const std::vector<std::uint8_t> bytes = socket_.read_for(20);
      if (!bytes.empty() && rx_.push(bytes) != bytes.size()) return std::nullopt;
      wire::Received r;
      if (rx_.poll(r) == wire::StreamEvent::kFrame) return r;
    }
    return std::nullopt;
  }

  RawClient socket_;
  std::uint16_t claimed_;
  wire::Handshake hs_;
  wire::PeerSessionBuffer<> rx_;
  wire::Key session_;
  std::uint32_t next_seq_ = 1;
  bool acked_ = false;
  bool proven_ = false;
};

// Peer messages whose agent fields name `victim` instead of the sender: what an impostor holding
// another agent's key would send to steer the door (Reply, Bid, Warning, Confirm of Sec. V-VI).
inline std::vector<wire::Message> forged_for(std::uint16_t victim, std::uint16_t requester,
                                             std::uint32_t request_id) {
  std::vector<wire::Message> out;
  for (std::uint8_t prop = 0; prop < 5; ++prop)
    out.push_back(wire::Reply{victim, requester, request_id, prop});
  wire::Bid bid;
  bid.request_id = request_id;
  bid.requester = requester;
  bid.proposition = 1;
  bid.cost = INT32_MIN;
  bid.bidder = victim;
  out.push_back(bid);
  wire::Warning w;
  w.failure_id = 1;
  w.failed_agent = victim;
  w.reporter = victim;
  w.kind = wire::FailureKind::kBreak;
  out.push_back(w);
  wire::Confirm c;
  c.requester = victim;
  c.request_id = request_id;
  c.propositions = 0x1;
  out.push_back(c);
  return out;
}

}  // namespace couplet::testing
