#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"
#include "tests/shared/wire/samples.h"

using namespace couplet;
using namespace couplet::wire;

namespace {

using Bytes = std::vector<std::uint8_t>;

// One end of a connection as the firmware would drive it: its static key pair, a handshake, a
// frame encoder with the current send key and a PeerSession with the current receive key.
struct End {
  End(std::uint16_t id, const KeyPair& k)
      : self(id), key(k), send_key(handshake_frame_key()), enc(id) {
    rx.reset(handshake_frame_key());
  }
  std::uint16_t self;
  KeyPair key;
  Key send_key;
  FrameEncoder enc;
  Handshake hs;
  PeerSessionBuffer<> rx;

  Bytes send(const Message& m) {
    Bytes buf(kMaxFrameSize);
    const Result<std::size_t> n = enc.encode(send_key, 0, m, buf);
    REQUIRE(n.ok());
    buf.resize(*n);
    return buf;
  }
  std::vector<Received> receive(const Bytes& bytes) {
    REQUIRE(rx.push(bytes) == bytes.size());
    std::vector<Received> out;
    Received r;
    while (rx.poll(r) == StreamEvent::kFrame) out.push_back(r);
    return out;
  }
};

// Runs the handshake between initiator `a` and responder `b` over byte streams: `a` expects
// `b_key` at b, `b` looks up `a_key` for a's claimed index. Returns whether both ends finished.
// `wire_ab` collects every byte a sent.
bool connect(End& a, End& b, const PublicKey& b_key, const PublicKey& a_key,
             Bytes* wire_ab = nullptr) {
  const Hello hello = a.hs.start_initiator(a.key, a.self, b.self, b_key, generate_keypair());
  b.hs.start_responder(b.key, b.self, generate_keypair());
  Bytes ab = a.send(hello);
  if (wire_ab) wire_ab->insert(wire_ab->end(), ab.begin(), ab.end());
  std::vector<Received> at_b = b.receive(ab);
  if (at_b.size() != 1) return false;
  const Result<HelloAck> ack =
      b.hs.on_hello(at_b[0].header.sender, std::get<Hello>(at_b[0].message), a_key);
  if (!ack.ok()) return false;
  std::vector<Received> at_a = a.receive(b.send(*ack));
  if (at_a.size() != 1) return false;
  const Result<HelloProof> proof =
      a.hs.on_ack(at_a[0].header.sender, std::get<HelloAck>(at_a[0].message));
  if (!proof.ok()) return false;
  a.rx.set_session_key(a.hs.session_key());
  Bytes pf = a.send(*proof);
  if (wire_ab) wire_ab->insert(wire_ab->end(), pf.begin(), pf.end());
  a.send_key = a.hs.session_key();
  at_b = b.receive(pf);
  if (at_b.size() != 1) return false;
  if (b.hs.on_proof(at_b[0].header.sender, std::get<HelloProof>(at_b[0].message)) != Status::kOk)
    return false;
  b.rx.set_session_key(b.hs.session_key());
  b.send_key = b.hs.session_key();
  return a.hs.done() && b.hs.done();
}

bool connect(End& a, End& b, Bytes* wire_ab = nullptr) {
  return connect(a, b, b.key.public_key, a.key.public_key, wire_ab);
}

// A key pair holding someone else's public key with its own secret: what an impostor has.
KeyPair impostor_of(const KeyPair& victim) {
  KeyPair k = generate_keypair();
  k.public_key = victim.public_key;
  return k;
}

const bool kReady = testing::kWireReady;

}  // namespace

TEST_CASE("the handshake succeeds with the table's keys and both ends derive one session key") {
  REQUIRE(kReady);
  End a(1, generate_keypair());
  End b(2, generate_keypair());
  REQUIRE(connect(a, b));
  CHECK(a.hs.session_key() == b.hs.session_key());
  CHECK_FALSE(a.hs.session_key() == handshake_frame_key());
  CHECK(a.hs.peer() == std::optional<std::uint16_t>(2));
  CHECK(b.hs.peer() == std::optional<std::uint16_t>(1));
  CHECK(b.hs.peer_key() == a.key.public_key);
  CHECK(a.hs.peer_key() == b.key.public_key);

  // Traffic now flows under the session key, both ways.
  const Request req{1, 1, 0x3, 4, 5, 6, 7, 0};
  std::vector<Received> got = b.receive(a.send(req));
  REQUIRE(got.size() == 1);
  CHECK(std::get<Request>(got[0].message) == req);
  got = a.receive(b.send(Reply{2, 1, 1, 0}));
  REQUIRE(got.size() == 1);
  CHECK(std::get<Reply>(got[0].message) == Reply{2, 1, 1, 0});
  CHECK(a.rx.drops().frames() == 0);
  CHECK(b.rx.drops().frames() == 0);
}

TEST_CASE("two connections of the same pair get different session keys (fresh ephemeral keys)") {
  const KeyPair ka = generate_keypair(), kb = generate_keypair();
  End a(1, ka), b(2, kb);
  REQUIRE(connect(a, b));
  const Key first = a.hs.session_key();
  End a2(1, ka), b2(2, kb);
  REQUIRE(connect(a2, b2));
  CHECK_FALSE(first == a2.hs.session_key());
}

TEST_CASE("a claimed index is bound to its table key: an impostor without the secret fails") {
  const KeyPair real_a = generate_keypair();
  const KeyPair b_key = generate_keypair();
  SUBCASE("the initiator claims a but holds another secret: both tags fail") {
    Handshake i, r;
    const Hello hello =
        i.start_initiator(impostor_of(real_a), 1, 2, b_key.public_key, generate_keypair());
    r.start_responder(b_key, 2, generate_keypair());
    const Result<HelloAck> ack = r.on_hello(1, hello, real_a.public_key);
    REQUIRE(ack.ok());  // the responder cannot tell yet; the proof decides
    CHECK(i.on_ack(2, *ack).status() == Status::kUnauthenticated);
    // Whatever it sends as proof, the responder refuses it.
    CHECK(r.on_proof(1, HelloProof{1, ack->proof}) == Status::kUnauthenticated);
    CHECK(r.phase() == Handshake::Phase::kFailed);
    CHECK_FALSE(r.done());
  }
  SUBCASE("an impostor with its own key pair, claiming a: refused at the proof") {
    End mallory(1, generate_keypair());
    End b(2, b_key);
    CHECK_FALSE(connect(mallory, b, b_key.public_key, real_a.public_key));
    CHECK_FALSE(b.hs.done());
  }
  SUBCASE("the same secret works for its own index only") {
    const KeyPair real_c = generate_keypair();
    End c_as_a(1, real_c);  // c's genuine key pair, claiming to be a
    End b(2, b_key);
    CHECK_FALSE(connect(c_as_a, b, b_key.public_key, real_a.public_key));
    End c(3, real_c), b2(2, b_key);
    CHECK(connect(c, b2, b_key.public_key, real_c.public_key));
  }
  SUBCASE("a responder without b's secret at b's address: the initiator refuses its ack") {
    Handshake i, r;
    const Hello hello = i.start_initiator(real_a, 1, 2, b_key.public_key, generate_keypair());
    r.start_responder(impostor_of(b_key), 2, generate_keypair());
    const Result<HelloAck> ack = r.on_hello(1, hello, real_a.public_key);
    REQUIRE(ack.ok());
    CHECK(i.on_ack(2, *ack).status() == Status::kUnauthenticated);
    CHECK(i.phase() == Handshake::Phase::kFailed);
  }
  SUBCASE("an index with no key in the table (revoked) is refused at Hello") {
    Handshake i, r;
    const Hello hello = i.start_initiator(real_a, 1, 2, b_key.public_key, generate_keypair());
    r.start_responder(b_key, 2, generate_keypair());
    CHECK(r.on_hello(1, hello, PublicKey{}).status() == Status::kUnauthenticated);
    Handshake i2;
    (void)i2.start_initiator(real_a, 1, 2, PublicKey{}, generate_keypair());
    CHECK(i2.on_ack(2, HelloAck{2, generate_keypair().public_key.bytes, {}}).status() ==
          Status::kUnauthenticated);
  }
  SUBCASE("a degenerate ephemeral key (the zero point) is refused") {
    Handshake r;
    r.start_responder(b_key, 2, generate_keypair());
    CHECK(r.on_hello(1, Hello{1, {}, Role::kAgent, 0}, real_a.public_key).status() ==
          Status::kUnauthenticated);
  }
}

TEST_CASE("handshake frames need no shared secret: they are tagged with the public frame key") {
  const Key& k = handshake_frame_key();
  CHECK_FALSE(k == Key{});
  CHECK(&k == &handshake_frame_key());
  End a(1, generate_keypair());
  PeerSessionBuffer<> stranger;
  stranger.reset(handshake_frame_key());
  const Bytes hello =
      a.send(a.hs.start_initiator(a.key, 1, 2, generate_keypair().public_key, generate_keypair()));
  REQUIRE(stranger.push(hello) == hello.size());
  Received r;
  CHECK(stranger.poll(r) == StreamEvent::kFrame);
  CHECK(std::holds_alternative<Hello>(r.message));
}

TEST_CASE("a recorded handshake replayed on a new connection fails at the proof") {
  const KeyPair ka = generate_keypair(), kb = generate_keypair();
  End a(1, ka), b(2, kb);
  Bytes recorded;
  REQUIRE(connect(a, b, &recorded));
  Bytes req = a.send(Request{1, 1, 1, 0, 0, 0, 0, 0});
  recorded.insert(recorded.end(), req.begin(), req.end());

  // The attacker replays a's bytes to a fresh responder (new ephemeral key).
  End b2(2, kb);
  b2.hs.start_responder(b2.key, 2, generate_keypair());
  std::vector<Received> got = b2.receive(recorded);
  // The Hello and the old HelloProof pass the frame check; the Request, tagged with the old
  // session key, does not.
  REQUIRE(got.size() == 2);
  REQUIRE(
      b2.hs.on_hello(got[0].header.sender, std::get<Hello>(got[0].message), ka.public_key).ok());
  CHECK(b2.hs.on_proof(got[1].header.sender, std::get<HelloProof>(got[1].message)) ==
        Status::kUnauthenticated);
  CHECK_FALSE(b2.hs.done());
  CHECK(b2.rx.drops().unauthenticated >= 1);
}

TEST_CASE("a responder's tag cannot be reflected as the initiator's") {
  const KeyPair ka = generate_keypair(), kb = generate_keypair();
  Handshake i, r;
  const Hello hello = i.start_initiator(ka, 1, 2, kb.public_key, generate_keypair());
  r.start_responder(kb, 2, generate_keypair());
  const Result<HelloAck> ack = r.on_hello(1, hello, ka.public_key);
  REQUIRE(ack.ok());
  CHECK(r.on_proof(1, HelloProof{1, ack->proof}) == Status::kUnauthenticated);
}

TEST_CASE("the Hello's fields are bound: a changed flag or role breaks the handshake") {
  const KeyPair ka = generate_keypair(), kb = generate_keypair();
  for (int change = 0; change < 2; ++change) {
    CAPTURE(change);
    Handshake i, r;
    Hello hello = i.start_initiator(ka, 1, 2, kb.public_key, generate_keypair());
    if (change == 0) hello.flags = kHelloRestarted;
    if (change == 1) hello.ephemeral[0] ^= 1;
    r.start_responder(kb, 2, generate_keypair());
    const Result<HelloAck> ack = r.on_hello(1, hello, ka.public_key);
    if (ack.ok()) CHECK(i.on_ack(2, *ack).status() == Status::kUnauthenticated);
    CHECK_FALSE(i.done());
  }
}

TEST_CASE("identities are checked: the dialled peer, the frame's sender, no self-connection") {
  const KeyPair ka = generate_keypair(), kb = generate_keypair();
  SUBCASE("an ack from another agent than the one dialled") {
    Handshake i, r;
    const Hello hello = i.start_initiator(ka, 1, 2, kb.public_key, generate_keypair());
    r.start_responder(kb, 3, generate_keypair());  // agent 3 answers at 2's address
    const Result<HelloAck> ack = r.on_hello(1, hello, ka.public_key);
    REQUIRE(ack.ok());
    CHECK(i.on_ack(3, *ack).status() == Status::kUnauthenticated);
  }
  SUBCASE("a Hello naming someone other than the frame's sender") {
    Handshake r;
    r.start_responder(kb, 2, generate_keypair());
    const Hello h{1, generate_keypair().public_key.bytes, Role::kAgent, 0};
    CHECK(r.on_hello(5, h, ka.public_key).status() == Status::kCorrupt);
  }
  SUBCASE("a Hello from ourselves") {
    Handshake r;
    r.start_responder(kb, 2, generate_keypair());
    const Hello h{2, generate_keypair().public_key.bytes, Role::kAgent, 0};
    CHECK(r.on_hello(2, h, kb.public_key).status() == Status::kUnauthenticated);
  }
  SUBCASE("messages out of order") {
    Handshake r;
    r.start_responder(kb, 2, generate_keypair());
    CHECK(r.on_proof(1, HelloProof{1, {}}) == Status::kInvalidArgument);
    Handshake i;
    CHECK(i.on_ack(2, HelloAck{2, {}, {}}).status() == Status::kInvalidArgument);
  }
}

TEST_CASE("an agent and the host prove their keys to each other on the control link") {
  const KeyPair host_key = generate_keypair(), agent_key = generate_keypair();
  End agent(6, agent_key);
  End host(kHostSender, host_key);
  REQUIRE(connect(agent, host));
  CHECK(host.hs.peer() == std::optional<std::uint16_t>(6));
  CHECK(agent.hs.peer() == std::optional<std::uint16_t>(kHostSender));
  std::vector<Received> got = agent.receive(host.send(Tick{1, 0}));
  REQUIRE(got.size() == 1);
  CHECK(got[0].header.sender == kHostSender);
  // A host without the host's secret is refused by the agent.
  End fake_host(kHostSender, impostor_of(host_key));
  End agent2(6, agent_key);
  CHECK_FALSE(connect(agent2, fake_host, host_key.public_key, agent_key.public_key));
}

TEST_CASE("the restarted flag of a Hello reaches the responder") {
  const KeyPair ka = generate_keypair(), kb = generate_keypair();
  Handshake i, r;
  const Hello hello =
      i.start_initiator(ka, 1, 2, kb.public_key, generate_keypair(), kHelloRestarted);
  CHECK(hello.flags == kHelloRestarted);
  r.start_responder(kb, 2, generate_keypair());
  REQUIRE(r.on_hello(1, hello, ka.public_key).ok());
  CHECK(r.peer_flags() == kHelloRestarted);
}

TEST_CASE("key pairs are fresh, their public keys derivable, their fingerprints short and stable") {
  const KeyPair a = generate_keypair(), b = generate_keypair();
  CHECK_FALSE(a.public_key == b.public_key);
  CHECK_FALSE(a.public_key.empty());
  CHECK(PublicKey{}.empty());
  const Result<PublicKey> derived = public_key_of(a.secret_key);
  REQUIRE(derived.ok());
  CHECK(*derived == a.public_key);
  const auto fa = fingerprint(a.public_key);
  const std::string text(fa.data());
  CHECK(text.size() == kFingerprintChars);
  CHECK(text.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(std::string(fingerprint(a.public_key).data()) == text);
  CHECK_FALSE(std::string(fingerprint(b.public_key).data()) == text);
}
