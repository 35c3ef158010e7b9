#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"
#include "tests/shared/wire/samples.h"

using namespace couplet;
using namespace couplet::wire;
using couplet::wire::testing::key_of;
using couplet::wire::testing::nonce_of;

namespace {

using Bytes = std::vector<std::uint8_t>;

// One end of a connection as the firmware would drive it: a handshake, a frame encoder with the
// current send key, and a PeerSession with the current receive key.
struct End {
  End(std::uint16_t id, const Key& k) : self(id), key(k), send_key(k), enc(id) { rx.reset(k); }
  std::uint16_t self;
  Key key;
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

// Runs the handshake between initiator `a` and responder `b` over byte streams; returns whether
// both ends finished. `wire_ab` collects every byte a sent.
bool connect(End& a, End& b, Bytes* wire_ab = nullptr) {
  const Hello hello = a.hs.start_initiator(a.key, a.self, b.self, random_nonce());
  b.hs.start_responder(b.key, b.self, random_nonce());
  Bytes ab = a.send(hello);
  if (wire_ab) wire_ab->insert(wire_ab->end(), ab.begin(), ab.end());
  std::vector<Received> at_b = b.receive(ab);
  if (at_b.size() != 1) return false;
  const Result<HelloAck> ack =
      b.hs.on_hello(at_b[0].header.sender, std::get<Hello>(at_b[0].message));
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

}  // namespace

TEST_CASE("the handshake succeeds with the right key and both ends derive one session key") {
  End a(1, key_of(1));
  End b(2, key_of(1));
  REQUIRE(connect(a, b));
  CHECK(a.hs.session_key() == b.hs.session_key());
  CHECK_FALSE(a.hs.session_key() == key_of(1));
  CHECK(a.hs.peer() == std::optional<std::uint16_t>(2));
  CHECK(b.hs.peer() == std::optional<std::uint16_t>(1));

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

TEST_CASE("two connections of the same pair get different session keys") {
  End a(1, key_of(1)), b(2, key_of(1));
  REQUIRE(connect(a, b));
  const Key first = a.hs.session_key();
  End a2(1, key_of(1)), b2(2, key_of(1));
  REQUIRE(connect(a2, b2));
  CHECK_FALSE(first == a2.hs.session_key());
}

TEST_CASE("a peer without the key is refused at Hello") {
  SUBCASE("the initiator has the wrong key: its frames never pass the responder's tag check") {
    End a(1, key_of(9));
    End b(2, key_of(1));
    const Hello hello = a.hs.start_initiator(a.key, 1, 2, random_nonce());
    b.hs.start_responder(b.key, 2, random_nonce());
    CHECK(b.receive(a.send(hello)).empty());
    CHECK(b.rx.drops().unauthenticated == 1);
    CHECK_FALSE(b.hs.done());
  }
  SUBCASE("the responder has the wrong key: its proof does not verify") {
    Handshake i, r;
    const Hello hello = i.start_initiator(key_of(1), 1, 2, nonce_of(1));
    r.start_responder(key_of(9), 2, nonce_of(2));
    const Result<HelloAck> ack = r.on_hello(1, hello);
    REQUIRE(ack.ok());
    CHECK(i.on_ack(2, *ack).status() == Status::kUnauthenticated);
    CHECK(i.phase() == Handshake::Phase::kFailed);
  }
  SUBCASE("the initiator has the wrong key but forges frames: its proof does not verify") {
    Handshake i, r;
    const Hello hello = i.start_initiator(key_of(9), 1, 2, nonce_of(1));
    r.start_responder(key_of(1), 2, nonce_of(2));
    const Result<HelloAck> ack = r.on_hello(1, hello);
    REQUIRE(ack.ok());
    // i cannot check r's proof either (it fails), but even a proof computed under its own key
    // is useless to it:
    HelloProof forged{
        1, handshake_proof(key_of(9), HandshakeSide::kInitiator, 1, 2, nonce_of(1), ack->nonce)};
    CHECK(r.on_proof(1, forged) == Status::kUnauthenticated);
    CHECK(r.phase() == Handshake::Phase::kFailed);
    CHECK_FALSE(r.done());
  }
}

TEST_CASE("a recorded handshake replayed on a new connection fails at the proof") {
  End a(1, key_of(1)), b(2, key_of(1));
  Bytes recorded;
  REQUIRE(connect(a, b, &recorded));
  Bytes req = a.send(Request{1, 1, 1, 0, 0, 0, 0, 0});
  recorded.insert(recorded.end(), req.begin(), req.end());

  // The attacker replays a's bytes to a fresh responder (new nonce_b).
  End b2(2, key_of(1));
  b2.hs.start_responder(b2.key, 2, random_nonce());
  std::vector<Received> got = b2.receive(recorded);
  // The Hello passes (it is a genuine frame under K), the old HelloProof does too, the Request,
  // tagged with the old session key, does not.
  REQUIRE(got.size() == 2);
  REQUIRE(b2.hs.on_hello(got[0].header.sender, std::get<Hello>(got[0].message)).ok());
  CHECK(b2.hs.on_proof(got[1].header.sender, std::get<HelloProof>(got[1].message)) ==
        Status::kUnauthenticated);
  CHECK_FALSE(b2.hs.done());
  CHECK(b2.rx.drops().unauthenticated >= 1);
}

TEST_CASE("a responder's proof cannot be reflected as the initiator's") {
  Handshake i, r;
  const Hello hello = i.start_initiator(key_of(1), 1, 2, nonce_of(1));
  r.start_responder(key_of(1), 2, nonce_of(2));
  const Result<HelloAck> ack = r.on_hello(1, hello);
  REQUIRE(ack.ok());
  CHECK(r.on_proof(1, HelloProof{1, ack->proof}) == Status::kUnauthenticated);
}

TEST_CASE("identities are checked: the dialled peer, the frame's sender, no self-connection") {
  SUBCASE("an ack from another agent than the one dialled") {
    Handshake i, r;
    const Hello hello = i.start_initiator(key_of(1), 1, 2, nonce_of(1));
    r.start_responder(key_of(1), 3, nonce_of(2));  // agent 3 answers at 2's address
    const Result<HelloAck> ack = r.on_hello(1, hello);
    REQUIRE(ack.ok());
    CHECK(i.on_ack(3, *ack).status() == Status::kUnauthenticated);
  }
  SUBCASE("a Hello naming someone other than the frame's sender") {
    Handshake r;
    r.start_responder(key_of(1), 2, nonce_of(2));
    CHECK(r.on_hello(5, Hello{1, nonce_of(1), Role::kAgent, 0}).status() == Status::kCorrupt);
  }
  SUBCASE("a Hello from ourselves") {
    Handshake r;
    r.start_responder(key_of(1), 2, nonce_of(2));
    CHECK(r.on_hello(2, Hello{2, nonce_of(1), Role::kAgent, 0}).status() ==
          Status::kUnauthenticated);
  }
  SUBCASE("messages out of order") {
    Handshake r;
    r.start_responder(key_of(1), 2, nonce_of(2));
    CHECK(r.on_proof(1, HelloProof{1, {}}) == Status::kInvalidArgument);
    Handshake i;
    CHECK(i.on_ack(2, HelloAck{2, {}, {}}).status() == Status::kInvalidArgument);
  }
}

TEST_CASE("the host handshakes like an agent, as kHostSender with the host role") {
  End host(kHostSender, key_of(4));
  End agent(6, key_of(4));
  REQUIRE(connect(host, agent));
  CHECK(agent.hs.peer() == std::optional<std::uint16_t>(kHostSender));
  std::vector<Received> got = agent.receive(host.send(Tick{1, 0}));
  REQUIRE(got.size() == 1);
  CHECK(got[0].header.sender == kHostSender);
}

TEST_CASE("the restarted flag of a Hello reaches the responder") {
  Handshake i, r;
  const Hello hello = i.start_initiator(key_of(1), 1, 2, nonce_of(1), kHelloRestarted);
  CHECK(hello.flags == kHelloRestarted);
  r.start_responder(key_of(1), 2, nonce_of(2));
  REQUIRE(r.on_hello(1, hello).ok());
  CHECK(r.peer_flags() == kHelloRestarted);
}
