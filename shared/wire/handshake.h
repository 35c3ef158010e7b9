// Connection handshake, after Noise KK: both ends know each other's static X25519 key from the
// peer table before they connect; each proves its own static key and both derive a fresh
// per-connection session key. No shared secret: handshake frames are tagged with a public key
// (handshake_frame_key(), a checksum only) and every claim is checked by the Diffie-Hellman
// results themselves.
//
//   initiator I (index a; s_a, S_a)                     responder R (index b; s_b, S_b)
//   Hello{a, E_a, role, flags}           ─────►         looks up S_a for the claimed a
//                                        ◄─────         HelloAck{b, E_b, tag_R}
//   checks tag_R (only the holder of s_b can compute k)
//   HelloProof{a, tag_I}                 ─────►         checks tag_I (only the holder of s_a can)
//
//   h     = BLAKE2b-256(personal "couplet-kk-v2", a | b | S_a | S_b | E_a | E_b | role | flags)
//   k     = BLAKE2b-256(key h, personal "couplet-kk-v2", DH(e_a,E_b) | DH(s_a,E_b) | DH(e_a,S_b))
//   tag_X = BLAKE2b-128(key k, personal "couplet-hello-v2", X), X = 'R' or 'I'
//   S     = BLAKE2b-256(key k, personal "couplet-sessn-v2", "S")
//   (| is concatenation; DH is crypto_scalarmult, which the responder computes from its side)
//
// Ephemeral keys are fresh per connection, so S is too, and a recorded handshake cannot be
// replayed (tag_I depends on E_b). A claimed index binds the link to that index's table key: a
// second link for an index must prove the same key. Key switch: I tags with S after sending
// HelloProof and expects S after receiving HelloAck; R expects and tags with S after accepting
// HelloProof. Any failure is final: close the socket.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "shared/core/status.h"
#include "shared/wire/frame.h"
#include "shared/wire/messages.h"

namespace couplet::wire {

inline constexpr std::size_t kPublicKeySize = 32;
inline constexpr std::size_t kSecretKeySize = 32;
inline constexpr std::size_t kFingerprintChars = 16;  // hex digits of a key's fingerprint

// An X25519 public key; all zero means "no key" (a revoked or unknown agent: never accepted).
struct PublicKey {
  std::array<std::uint8_t, kPublicKeySize> bytes{};
  bool operator==(const PublicKey&) const = default;
  [[nodiscard]] bool empty() const;
};
struct SecretKey {
  std::array<std::uint8_t, kSecretKeySize> bytes{};
};
struct KeyPair {
  PublicKey public_key;
  SecretKey secret_key;
};

// A fresh X25519 key pair from libsodium's system RNG. Requires init().
[[nodiscard]] KeyPair generate_keypair();
// The public key of `secret` (crypto_scalarmult_base). kInternal if libsodium refuses it.
[[nodiscard]] Result<PublicKey> public_key_of(const SecretKey& secret);
// The first kFingerprintChars hex digits of BLAKE2b-256(key), NUL-terminated: names a key
// without revealing anything secret.
[[nodiscard]] std::array<char, kFingerprintChars + 1> fingerprint(const PublicKey& key);
// The key handshake frames are tagged with. Public by design: it only guards the framing.
[[nodiscard]] const Key& handshake_frame_key();

// One end of one connection's handshake. No allocation; copyable state of a few hundred bytes.
// Secrets it no longer needs (ephemeral key, k) are wiped once it is done or has failed.
class Handshake {
 public:
  enum class Phase : std::uint8_t { kIdle, kAwaitAck, kAwaitHello, kAwaitProof, kDone, kFailed };

  // Initiator: the Hello to send. `expected_peer` is whom we dialled, `peer_key` its static key
  // from the peer table, `ephemeral` fresh for this connection (generate_keypair()).
  [[nodiscard]] Hello start_initiator(const KeyPair& self_key, std::uint16_t self,
                                      std::uint16_t expected_peer, const PublicKey& peer_key,
                                      const KeyPair& ephemeral, std::uint8_t flags = 0);
  // Initiator: checks the responder's tag; on success returns the HelloProof to send and the
  // handshake is done. kUnauthenticated (bad tag, wrong or own identity, degenerate key),
  // kCorrupt (the message's agent is not the frame's sender), kInvalidArgument (not awaiting an
  // ack).
  [[nodiscard]] Result<HelloProof> on_ack(std::uint16_t frame_sender, const HelloAck& ack);

  // Responder: waits for a Hello; `ephemeral` must be fresh for this connection.
  void start_responder(const KeyPair& self_key, std::uint16_t self, const KeyPair& ephemeral);
  // Responder: the HelloAck to send. `claimed_key` is the peer table's static key of
  // hello.agent (the caller looks it up and decides whether that index may dial at all).
  // kUnauthenticated (a Hello from ourselves, an empty claimed key, a degenerate ephemeral key),
  // kCorrupt, kInvalidArgument as above.
  [[nodiscard]] Result<HelloAck> on_hello(std::uint16_t frame_sender, const Hello& hello,
                                          const PublicKey& claimed_key);
  // Responder: checks the initiator's tag; kOk means the handshake is done.
  [[nodiscard]] Status on_proof(std::uint16_t frame_sender, const HelloProof& proof);

  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] bool done() const { return phase_ == Phase::kDone; }
  // The peer (proven once done()) and its Hello flags (responder side: from its Hello).
  [[nodiscard]] std::optional<std::uint16_t> peer() const;
  [[nodiscard]] std::uint8_t peer_flags() const { return peer_flags_; }
  // The peer's static key the link is bound to.
  [[nodiscard]] const PublicKey& peer_key() const { return peer_static_; }
  // S; only meaningful once done().
  [[nodiscard]] const Key& session_key() const { return session_; }

 private:
  Status fail(Status s);
  void wipe();
  // k from the transcript and the three Diffie-Hellman results, as this end computes them.
  // kUnauthenticated when one of them is degenerate (a low-order point).
  [[nodiscard]] Status derive(bool initiator);

  Phase phase_ = Phase::kIdle;
  std::uint16_t self_ = 0;
  std::uint16_t peer_ = 0;
  std::uint8_t peer_flags_ = 0;
  Role role_ = Role::kAgent;
  std::uint8_t flags_ = 0;
  KeyPair static_;
  KeyPair ephemeral_;
  PublicKey peer_static_;
  PublicKey peer_ephemeral_;
  Key k_;
  Key session_;
};

}  // namespace couplet::wire
