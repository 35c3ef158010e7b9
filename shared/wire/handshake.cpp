#include "shared/wire/handshake.h"

#include <sodium.h>

#include <array>
#include <cstring>

#include "shared/wire/bytes.h"

namespace couplet::wire {
namespace {

using Personal = unsigned char[crypto_generichash_blake2b_PERSONALBYTES];
constexpr Personal kTranscriptPersonal = {'c', 'o', 'u', 'p', 'l', 'e', 't', '-',
                                          'k', 'k', '-', 'v', '2', 0,   0,   0};
constexpr Personal kHelloPersonal = {'c', 'o', 'u', 'p', 'l', 'e', 't', '-',
                                     'h', 'e', 'l', 'l', 'o', '-', 'v', '2'};
constexpr Personal kSessionPersonal = {'c', 'o', 'u', 'p', 'l', 'e', 't', '-',
                                       's', 'e', 's', 's', 'n', '-', 'v', '2'};
constexpr Personal kFramePersonal = {'c', 'o', 'u', 'p', 'l', 'e', 't', '-',
                                     'h', 's', '-', 'f', 'r', 'a', 'm', 'e'};
constexpr Personal kFingerprintPersonal = {'c', 'o', 'u', 'p', 'l', 'e', 't', '-',
                                           'k', 'e', 'y', '-', 'i', 'd', 0,   0};

// a || b || S_a || S_b || E_a || E_b || role || flags
constexpr std::size_t kTranscriptSize = 2 + 2 + 4 * kPublicKeySize + 1 + 1;
constexpr std::size_t kDhSize = crypto_scalarmult_BYTES;

static_assert(kPublicKeySize == crypto_scalarmult_BYTES);
static_assert(kSecretKeySize == crypto_scalarmult_SCALARBYTES);
static_assert(kEphemeralSize == kPublicKeySize);
static_assert(kProofSize == 16, "tags are compared with crypto_verify_16");
static_assert(kKeySize <= crypto_generichash_blake2b_BYTES_MAX &&
              kKeySize >= crypto_generichash_blake2b_KEYBYTES_MIN);

// Only fails for out-of-range sizes, which the static_asserts rule out.
void blake2b(std::span<std::uint8_t> out, std::span<const std::uint8_t> in,
             std::span<const std::uint8_t> key, const Personal& personal) {
  (void)crypto_generichash_blake2b_salt_personal(out.data(), out.size(), in.data(), in.size(),
                                                 key.empty() ? nullptr : key.data(), key.size(),
                                                 nullptr, personal);
}

Proof tag(const Key& k, std::uint8_t side) {
  Proof p{};
  const std::uint8_t in[1] = {side};
  blake2b(p, in, k.bytes, kHelloPersonal);
  return p;
}

PublicKey from_bytes(const Ephemeral& e) {
  PublicKey k;
  k.bytes = e;
  return k;
}

}  // namespace

bool PublicKey::empty() const {
  return sodium_is_zero(bytes.data(), bytes.size()) == 1;
}

KeyPair generate_keypair() {
  KeyPair kp;
  randombytes_buf(kp.secret_key.bytes.data(), kp.secret_key.bytes.size());
  (void)crypto_scalarmult_base(kp.public_key.bytes.data(), kp.secret_key.bytes.data());
  return kp;
}

Result<PublicKey> public_key_of(const SecretKey& secret) {
  PublicKey pk;
  if (crypto_scalarmult_base(pk.bytes.data(), secret.bytes.data()) != 0) return Status::kInternal;
  return pk;
}

std::array<char, kFingerprintChars + 1> fingerprint(const PublicKey& key) {
  std::array<std::uint8_t, 32> digest{};
  blake2b(digest, key.bytes, {}, kFingerprintPersonal);
  std::array<char, kFingerprintChars + 1> out{};
  constexpr char kHex[] = "0123456789abcdef";
  for (std::size_t i = 0; i < kFingerprintChars / 2; ++i) {
    out[2 * i] = kHex[digest[i] >> 4];
    out[2 * i + 1] = kHex[digest[i] & 0x0F];
  }
  return out;
}

const Key& handshake_frame_key() {
  static const Key key = [] {
    Key k;
    const std::uint8_t label[] = {'c', 'o', 'u', 'p', 'l', 'e', 't'};
    blake2b(k.bytes, label, {}, kFramePersonal);
    return k;
  }();
  return key;
}

Status Handshake::derive(bool initiator) {
  const std::uint16_t a = initiator ? self_ : peer_;
  const std::uint16_t b = initiator ? peer_ : self_;
  const PublicKey& static_a = initiator ? static_.public_key : peer_static_;
  const PublicKey& static_b = initiator ? peer_static_ : static_.public_key;
  const PublicKey& eph_a = initiator ? ephemeral_.public_key : peer_ephemeral_;
  const PublicKey& eph_b = initiator ? peer_ephemeral_ : ephemeral_.public_key;

  std::array<std::uint8_t, kTranscriptSize> t{};
  Writer w(t);
  w.num(a);
  w.num(b);
  w.raw(static_a.bytes);
  w.raw(static_b.bytes);
  w.raw(eph_a.bytes);
  w.raw(eph_b.bytes);
  w.num(role_);
  w.num(flags_);
  std::array<std::uint8_t, 32> h{};
  blake2b(h, t, {}, kTranscriptPersonal);

  // ee, se, es: the initiator's view DH(e_a,E_b), DH(s_a,E_b), DH(e_a,S_b); the responder's
  // DH(e_b,E_a), DH(e_b,S_a), DH(s_b,E_a) are the same three values.
  std::array<std::uint8_t, 3 * kDhSize> dh{};
  const SecretKey& e = ephemeral_.secret_key;
  const SecretKey& se_secret = initiator ? static_.secret_key : ephemeral_.secret_key;
  const PublicKey& se_public = initiator ? peer_ephemeral_ : peer_static_;
  const SecretKey& es_secret = initiator ? ephemeral_.secret_key : static_.secret_key;
  const PublicKey& es_public = initiator ? peer_static_ : peer_ephemeral_;
  const bool ok =
      crypto_scalarmult(dh.data(), e.bytes.data(), peer_ephemeral_.bytes.data()) == 0 &&
      crypto_scalarmult(dh.data() + kDhSize, se_secret.bytes.data(), se_public.bytes.data()) == 0 &&
      crypto_scalarmult(dh.data() + 2 * kDhSize, es_secret.bytes.data(), es_public.bytes.data()) ==
          0;
  if (ok) blake2b(k_.bytes, dh, h, kTranscriptPersonal);
  sodium_memzero(dh.data(), dh.size());
  return ok ? Status::kOk : Status::kUnauthenticated;
}

void Handshake::wipe() {
  sodium_memzero(static_.secret_key.bytes.data(), static_.secret_key.bytes.size());
  sodium_memzero(ephemeral_.secret_key.bytes.data(), ephemeral_.secret_key.bytes.size());
  sodium_memzero(k_.bytes.data(), k_.bytes.size());
}

Status Handshake::fail(Status s) {
  phase_ = Phase::kFailed;
  wipe();
  sodium_memzero(session_.bytes.data(), session_.bytes.size());
  return s;
}

std::optional<std::uint16_t> Handshake::peer() const {
  // While awaiting the ack this is the agent we dialled, not yet proven.
  if (phase_ == Phase::kAwaitAck || phase_ == Phase::kAwaitProof || phase_ == Phase::kDone)
    return peer_;
  return std::nullopt;
}

Hello Handshake::start_initiator(const KeyPair& self_key, std::uint16_t self,
                                 std::uint16_t expected_peer, const PublicKey& peer_key,
                                 const KeyPair& ephemeral, std::uint8_t flags) {
  wipe();
  *this = Handshake{};
  static_ = self_key;
  ephemeral_ = ephemeral;
  self_ = self;
  peer_ = expected_peer;
  peer_static_ = peer_key;
  role_ = self == kHostSender ? Role::kHost : Role::kAgent;
  flags_ = flags;
  phase_ = Phase::kAwaitAck;
  Hello h;
  h.agent = self;
  h.ephemeral = ephemeral.public_key.bytes;
  h.role = role_;
  h.flags = flags;
  return h;
}

Result<HelloProof> Handshake::on_ack(std::uint16_t frame_sender, const HelloAck& ack) {
  if (phase_ != Phase::kAwaitAck) return fail(Status::kInvalidArgument);
  if (ack.agent != frame_sender) return fail(Status::kCorrupt);
  if (ack.agent != peer_ || ack.agent == self_ || peer_static_.empty())
    return fail(Status::kUnauthenticated);
  peer_ephemeral_ = from_bytes(ack.ephemeral);
  if (const Status st = derive(true); st != Status::kOk) return fail(st);
  const Proof expected = tag(k_, 'R');
  if (crypto_verify_16(expected.data(), ack.proof.data()) != 0)
    return fail(Status::kUnauthenticated);
  HelloProof p;
  p.agent = self_;
  p.proof = tag(k_, 'I');
  blake2b(session_.bytes, std::array<std::uint8_t, 1>{'S'}, k_.bytes, kSessionPersonal);
  phase_ = Phase::kDone;
  wipe();
  return p;
}

void Handshake::start_responder(const KeyPair& self_key, std::uint16_t self,
                                const KeyPair& ephemeral) {
  wipe();
  *this = Handshake{};
  static_ = self_key;
  ephemeral_ = ephemeral;
  self_ = self;
  phase_ = Phase::kAwaitHello;
}

Result<HelloAck> Handshake::on_hello(std::uint16_t frame_sender, const Hello& hello,
                                     const PublicKey& claimed_key) {
  if (phase_ != Phase::kAwaitHello) return fail(Status::kInvalidArgument);
  if (hello.agent != frame_sender) return fail(Status::kCorrupt);
  if (hello.agent == self_ || claimed_key.empty()) return fail(Status::kUnauthenticated);
  peer_ = hello.agent;
  peer_flags_ = hello.flags;
  role_ = hello.role;
  flags_ = hello.flags;
  peer_static_ = claimed_key;
  peer_ephemeral_ = from_bytes(hello.ephemeral);
  if (const Status st = derive(false); st != Status::kOk) return fail(st);
  phase_ = Phase::kAwaitProof;
  HelloAck a;
  a.agent = self_;
  a.ephemeral = ephemeral_.public_key.bytes;
  a.proof = tag(k_, 'R');
  return a;
}

Status Handshake::on_proof(std::uint16_t frame_sender, const HelloProof& proof) {
  if (phase_ != Phase::kAwaitProof) return fail(Status::kInvalidArgument);
  if (proof.agent != frame_sender) return fail(Status::kCorrupt);
  if (proof.agent != peer_) return fail(Status::kUnauthenticated);
  const Proof expected = tag(k_, 'I');
  if (crypto_verify_16(expected.data(), proof.proof.data()) != 0)
    return fail(Status::kUnauthenticated);
  blake2b(session_.bytes, std::array<std::uint8_t, 1>{'S'}, k_.bytes, kSessionPersonal);
  phase_ = Phase::kDone;
  wipe();
  return Status::kOk;
}

}  // namespace couplet::wire
