// Connection handshake: both ends prove knowledge of the deployment key K over fresh nonces and
// derive a per-connection session key, so a frame recorded on one connection is worthless on
// another and a peer without K never gets past the first exchange.
//
//   initiator I (id a)                                responder R (id b)
//   Hello{a, nonce_a}                  ── K ──►        checks the tag, draws nonce_b
//                                      ◄── K ──        HelloAck{b, nonce_b, proof_R}
//   checks proof_R (R knows K, saw nonce_a)
//   HelloProof{a, proof_I}             ── K ──►        checks proof_I (I knows K, saw nonce_b)
//   from here both ends tag every frame with S
//
//   proof_X = BLAKE2b-128(K, personal "couplet-hello-v1", X || a || b || nonce_a || nonce_b),
//             X = 'I' or 'R' (so one end's proof can never be reflected back as the other's)
//   S       = BLAKE2b-256(K, personal "couplet-sessn-v1", a || b || nonce_a || nonce_b)
//
// Key switch: I tags with S after sending HelloProof and expects S after receiving HelloAck;
// R expects and tags with S after accepting HelloProof. Any failure is final: close the socket.
#pragma once

#include <cstdint>
#include <optional>

#include "shared/core/status.h"
#include "shared/wire/frame.h"
#include "shared/wire/messages.h"

namespace couplet::wire {

// A fresh random nonce (libsodium's system RNG). Requires init().
[[nodiscard]] Nonce random_nonce();

enum class HandshakeSide : std::uint8_t { kInitiator, kResponder };

[[nodiscard]] Proof handshake_proof(const Key& key, HandshakeSide prover, std::uint16_t initiator,
                                    std::uint16_t responder, const Nonce& nonce_a,
                                    const Nonce& nonce_b);
[[nodiscard]] Key derive_session_key(const Key& key, std::uint16_t initiator,
                                     std::uint16_t responder, const Nonce& nonce_a,
                                     const Nonce& nonce_b);

// One end of one connection's handshake. No allocation; copyable state of a few dozen bytes.
class Handshake {
 public:
  enum class Phase : std::uint8_t { kIdle, kAwaitAck, kAwaitHello, kAwaitProof, kDone, kFailed };

  // Initiator: the Hello to send. `expected_peer` is whom we dialled (from the peer table).
  [[nodiscard]] Hello start_initiator(const Key& key, std::uint16_t self,
                                      std::uint16_t expected_peer, const Nonce& nonce_a,
                                      std::uint8_t flags = 0);
  // Initiator: checks the responder's proof; on success returns the HelloProof to send and the
  // handshake is done. kUnauthenticated (bad proof, wrong or own identity), kCorrupt (the
  // message's agent is not the frame's sender), kInvalidArgument (not awaiting an ack).
  [[nodiscard]] Result<HelloProof> on_ack(std::uint16_t frame_sender, const HelloAck& ack);

  // Responder: waits for a Hello; `nonce_b` must be fresh for this connection.
  void start_responder(const Key& key, std::uint16_t self, const Nonce& nonce_b);
  // Responder: the HelloAck to send. kUnauthenticated (a Hello from ourselves), kCorrupt,
  // kInvalidArgument as above.
  [[nodiscard]] Result<HelloAck> on_hello(std::uint16_t frame_sender, const Hello& hello);
  // Responder: checks the initiator's proof; kOk means the handshake is done.
  [[nodiscard]] Status on_proof(std::uint16_t frame_sender, const HelloProof& proof);

  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] bool done() const { return phase_ == Phase::kDone; }
  // The authenticated peer and its Hello flags/role (responder side: from its Hello).
  [[nodiscard]] std::optional<std::uint16_t> peer() const;
  [[nodiscard]] std::uint8_t peer_flags() const { return peer_flags_; }
  // S; only meaningful once done().
  [[nodiscard]] const Key& session_key() const { return session_; }

 private:
  Status fail(Status s);

  Phase phase_ = Phase::kIdle;
  HandshakeSide side_ = HandshakeSide::kInitiator;
  Key key_;
  Key session_;
  std::uint16_t self_ = 0;
  std::uint16_t peer_ = 0;
  std::uint8_t peer_flags_ = 0;
  Nonce nonce_a_{};
  Nonce nonce_b_{};
};

}  // namespace couplet::wire
