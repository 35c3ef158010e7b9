#include "shared/wire/handshake.h"

#include <sodium.h>

#include <array>
#include <cstring>

#include "shared/wire/bytes.h"

namespace couplet::wire {
namespace {

constexpr unsigned char kHelloPersonal[crypto_generichash_blake2b_PERSONALBYTES] = {
    'c', 'o', 'u', 'p', 'l', 'e', 't', '-', 'h', 'e', 'l', 'l', 'o', '-', 'v', '1'};
constexpr unsigned char kSessionPersonal[crypto_generichash_blake2b_PERSONALBYTES] = {
    'c', 'o', 'u', 'p', 'l', 'e', 't', '-', 's', 'e', 's', 's', 'n', '-', 'v', '1'};

// side || a || b || nonce_a || nonce_b
constexpr std::size_t kTranscriptSize = 1 + 2 + 2 + 2 * kNonceSize;

std::array<std::uint8_t, kTranscriptSize> transcript(std::uint8_t side, std::uint16_t a,
                                                     std::uint16_t b, const Nonce& na,
                                                     const Nonce& nb) {
  std::array<std::uint8_t, kTranscriptSize> t{};
  Writer w(t);
  w.num(side);
  w.num(a);
  w.num(b);
  w.raw(na);
  w.raw(nb);
  return t;
}

template <std::size_t N>
std::array<std::uint8_t, N> keyed_hash(const Key& key, const unsigned char* personal,
                                       std::span<const std::uint8_t> in) {
  std::array<std::uint8_t, N> out{};
  // Only fails for out-of-range sizes, which the static_asserts rule out.
  (void)crypto_generichash_blake2b_salt_personal(
      out.data(), N, in.data(), in.size(), key.bytes.data(), key.bytes.size(), nullptr, personal);
  return out;
}

static_assert(kProofSize >= crypto_generichash_blake2b_BYTES_MIN && kProofSize == 16);
static_assert(kKeySize <= crypto_generichash_blake2b_BYTES_MAX);

}  // namespace

Nonce random_nonce() {
  Nonce n;
  randombytes_buf(n.data(), n.size());
  return n;
}

Proof handshake_proof(const Key& key, HandshakeSide prover, std::uint16_t initiator,
                      std::uint16_t responder, const Nonce& nonce_a, const Nonce& nonce_b) {
  const std::uint8_t side = prover == HandshakeSide::kInitiator ? 'I' : 'R';
  const auto t = transcript(side, initiator, responder, nonce_a, nonce_b);
  return keyed_hash<kProofSize>(key, kHelloPersonal, t);
}

Key derive_session_key(const Key& key, std::uint16_t initiator, std::uint16_t responder,
                       const Nonce& nonce_a, const Nonce& nonce_b) {
  const auto t = transcript('S', initiator, responder, nonce_a, nonce_b);
  Key s;
  s.bytes = keyed_hash<kKeySize>(key, kSessionPersonal, t);
  return s;
}

Status Handshake::fail(Status s) {
  phase_ = Phase::kFailed;
  sodium_memzero(session_.bytes.data(), session_.bytes.size());
  return s;
}

std::optional<std::uint16_t> Handshake::peer() const {
  // While awaiting the ack this is the agent we dialled, not yet proven.
  if (phase_ == Phase::kAwaitAck || phase_ == Phase::kAwaitProof || phase_ == Phase::kDone)
    return peer_;
  return std::nullopt;
}

Hello Handshake::start_initiator(const Key& key, std::uint16_t self, std::uint16_t expected_peer,
                                 const Nonce& nonce_a, std::uint8_t flags) {
  *this = Handshake{};
  side_ = HandshakeSide::kInitiator;
  key_ = key;
  self_ = self;
  peer_ = expected_peer;
  nonce_a_ = nonce_a;
  phase_ = Phase::kAwaitAck;
  Hello h;
  h.agent = self;
  h.nonce = nonce_a;
  h.role = self == kHostSender ? Role::kHost : Role::kAgent;
  h.flags = flags;
  return h;
}

Result<HelloProof> Handshake::on_ack(std::uint16_t frame_sender, const HelloAck& ack) {
  if (phase_ != Phase::kAwaitAck) return fail(Status::kInvalidArgument);
  if (ack.agent != frame_sender) return fail(Status::kCorrupt);
  if (ack.agent != peer_ || ack.agent == self_) return fail(Status::kUnauthenticated);
  const Proof expected =
      handshake_proof(key_, HandshakeSide::kResponder, self_, peer_, nonce_a_, ack.nonce);
  if (crypto_verify_16(expected.data(), ack.proof.data()) != 0)
    return fail(Status::kUnauthenticated);
  nonce_b_ = ack.nonce;
  session_ = derive_session_key(key_, self_, peer_, nonce_a_, nonce_b_);
  phase_ = Phase::kDone;
  HelloProof p;
  p.agent = self_;
  p.proof = handshake_proof(key_, HandshakeSide::kInitiator, self_, peer_, nonce_a_, nonce_b_);
  return p;
}

void Handshake::start_responder(const Key& key, std::uint16_t self, const Nonce& nonce_b) {
  *this = Handshake{};
  side_ = HandshakeSide::kResponder;
  key_ = key;
  self_ = self;
  nonce_b_ = nonce_b;
  phase_ = Phase::kAwaitHello;
}

Result<HelloAck> Handshake::on_hello(std::uint16_t frame_sender, const Hello& hello) {
  if (phase_ != Phase::kAwaitHello) return fail(Status::kInvalidArgument);
  if (hello.agent != frame_sender) return fail(Status::kCorrupt);
  if (hello.agent == self_) return fail(Status::kUnauthenticated);
  peer_ = hello.agent;
  peer_flags_ = hello.flags;
  nonce_a_ = hello.nonce;
  phase_ = Phase::kAwaitProof;
  HelloAck a;
  a.agent = self_;
  a.nonce = nonce_b_;
  a.proof = handshake_proof(key_, HandshakeSide::kResponder, peer_, self_, nonce_a_, nonce_b_);
  return a;
}

Status Handshake::on_proof(std::uint16_t frame_sender, const HelloProof& proof) {
  if (phase_ != Phase::kAwaitProof) return fail(Status::kInvalidArgument);
  if (proof.agent != frame_sender) return fail(Status::kCorrupt);
  if (proof.agent != peer_) return fail(Status::kUnauthenticated);
  const Proof expected =
      handshake_proof(key_, HandshakeSide::kInitiator, peer_, self_, nonce_a_, nonce_b_);
  if (crypto_verify_16(expected.data(), proof.proof.data()) != 0)
    return fail(Status::kUnauthenticated);
  session_ = derive_session_key(key_, peer_, self_, nonce_a_, nonce_b_);
  phase_ = Phase::kDone;
  return Status::kOk;
}

}  // namespace couplet::wire
