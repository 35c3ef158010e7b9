#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/session.h"
#include "tests/shared/wire/samples.h"

using namespace couplet;
using namespace couplet::wire;
using couplet::wire::testing::ephemeral_of;
using couplet::wire::testing::key_of;
using couplet::wire::testing::sample_messages;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes frame(const Key& key, std::uint16_t sender, std::uint32_t seq, const Message& m) {
  Bytes buf(kMaxFrameSize);
  const Result<std::size_t> n = encode_frame(key, sender, seq, seq * 10, m, buf);
  REQUIRE(n.ok());
  buf.resize(*n);
  return buf;
}

Bytes raw_frame(const Key& key, std::uint16_t sender, std::uint32_t seq, std::uint8_t type,
                const Bytes& payload) {
  Bytes buf(kMaxFrameSize);
  Header h;
  h.type = type;
  h.sender = sender;
  h.sequence = seq;
  const Result<std::size_t> n = seal_frame(key, h, payload, buf);
  REQUIRE(n.ok());
  buf.resize(*n);
  return buf;
}

void append(Bytes& to, const Bytes& b) {
  to.insert(to.end(), b.begin(), b.end());
}

std::vector<Message> non_handshake_samples() {
  std::vector<Message> out;
  for (const Message& m : sample_messages()) {
    const MessageType t = type_of(m);
    if (t != MessageType::kHello && t != MessageType::kHelloAck && t != MessageType::kHelloProof)
      out.push_back(m);
  }
  return out;
}

struct Fed {
  std::vector<Received> got;
  bool closed = false;
};

// Pushes `bytes` in chunks of at most `chunk`, polling after every push.
void feed(PeerSession& s, std::span<const std::uint8_t> bytes, std::size_t chunk, Fed& fed) {
  std::size_t off = 0;
  for (;;) {
    Received r;
    StreamEvent ev;
    while ((ev = s.poll(r)) == StreamEvent::kFrame) fed.got.push_back(r);
    if (ev == StreamEvent::kClose) {
      fed.closed = true;
      return;
    }
    if (off == bytes.size()) return;
    const std::size_t n = s.push(bytes.subspan(off, std::min(chunk, bytes.size() - off)));
    REQUIRE(n > 0);  // after draining, there is always room
    off += n;
  }
}

// An established session whose peer tags with `key` (deployment and session key alike here).
void establish(PeerSession& s, const Key& key) {
  s.reset(key);
  s.set_session_key(key);
}

void check_same(const std::vector<Received>& got, const std::vector<Message>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    CAPTURE(i);
    CHECK(got[i].message == want[i]);
  }
}

}  // namespace

TEST_CASE("the replay window accepts only sequence numbers above the highest seen") {
  ReplayWindow w;
  CHECK_FALSE(w.highest().has_value());
  CHECK(w.accept(5) == Status::kOk);
  CHECK(w.accept(5) == Status::kReplay);
  CHECK(w.accept(4) == Status::kReplay);
  CHECK(w.accept(9) == Status::kOk);  // gaps are fine: one sender counter, many connections
  CHECK(w.highest() == std::optional<std::uint32_t>(9));
  w.reset();
  CHECK(w.accept(0) == Status::kOk);
}

TEST_CASE("a replayed sequence number is dropped and counted") {
  const Key key = key_of(1);
  PeerSessionBuffer<> s;
  establish(s, key);
  Bytes stream;
  const Bytes f1 = frame(key, 3, 1, Heartbeat{1, 1, Mode::kNormal});
  const Bytes f2 = frame(key, 3, 2, Heartbeat{2, 2, Mode::kNormal});
  const Bytes f3 = frame(key, 3, 3, Heartbeat{3, 3, Mode::kNormal});
  for (const Bytes* f : {&f1, &f2, &f3, &f2, &f1, &f3}) append(stream, *f);
  append(stream, frame(key, 3, 7, Heartbeat{7, 7, Mode::kNormal}));
  Fed fed;
  feed(s, stream, stream.size(), fed);
  REQUIRE(fed.got.size() == 4);
  CHECK(std::get<Heartbeat>(fed.got[3].message).product_state == 7);
  CHECK(fed.got[3].header.sequence == 7);
  CHECK(s.drops().replay == 3);
  CHECK(s.drops().frames() == 3);
  CHECK(s.highest_sequence() == std::optional<std::uint32_t>(7));
}

TEST_CASE("frames split at every byte boundary are reassembled in order") {
  const Key key = key_of(2);
  const std::vector<Message> msgs = non_handshake_samples();
  Bytes stream;
  for (std::size_t i = 0; i < msgs.size(); ++i)
    append(stream, frame(key, 9, static_cast<std::uint32_t>(i + 1), msgs[i]));
  PeerSessionBuffer<> s;
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    CAPTURE(cut);
    establish(s, key);
    Fed fed;
    feed(s, std::span(stream).first(cut), stream.size(), fed);
    feed(s, std::span(stream).subspan(cut), stream.size(), fed);
    REQUIRE(fed.got.size() == msgs.size());
    REQUIRE(fed.got.back().message == msgs.back());
    REQUIRE(s.drops().frames() == 0);
  }
  establish(s, key);
  Fed fed;
  feed(s, stream, 1, fed);  // one byte at a time
  check_same(fed.got, msgs);
}

TEST_CASE("a ring of exactly one largest frame wraps and still yields every frame") {
  const Key key = key_of(3);
  const std::vector<Message> msgs = non_handshake_samples();
  Bytes stream;
  std::uint32_t seq = 1;
  for (int round = 0; round < 3; ++round)
    for (const Message& m : msgs) append(stream, frame(key, 9, seq++, m));
  for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{333}, kMaxFrameSize}) {
    CAPTURE(chunk);
    PeerSessionBuffer<kMaxFrameSize> s;
    establish(s, key);
    Fed fed;
    feed(s, stream, chunk, fed);
    REQUIRE(fed.got.size() == 3 * msgs.size());
    for (std::size_t i = 0; i < fed.got.size(); ++i)
      REQUIRE(fed.got[i].message == msgs[i % msgs.size()]);
  }
}

TEST_CASE("reading through writable() and commit() reassembles the same frames") {
  const Key key = key_of(4);
  const std::vector<Message> msgs = non_handshake_samples();
  Bytes stream;
  for (std::size_t i = 0; i < msgs.size(); ++i)
    append(stream, frame(key, 9, static_cast<std::uint32_t>(i + 1), msgs[i]));
  PeerSessionBuffer<> s;
  establish(s, key);
  std::vector<Received> got;
  std::size_t off = 0;
  for (;;) {
    Received r;
    while (s.poll(r) == StreamEvent::kFrame) got.push_back(r);
    if (off == stream.size()) break;
    const std::span<std::uint8_t> space = s.writable();
    REQUIRE_FALSE(space.empty());
    const std::size_t n = std::min({space.size(), stream.size() - off, std::size_t{500}});
    std::copy_n(stream.begin() + static_cast<std::ptrdiff_t>(off), n, space.begin());
    s.commit(n);
    off += n;
  }
  check_same(got, msgs);
}

TEST_CASE("random garbage between frames is skipped and every frame is still delivered") {
  const Key key = key_of(5);
  const std::vector<Message> msgs = non_handshake_samples();
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> len(0, 60);
  Bytes stream;
  std::size_t false_headers = 0;
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    Bytes garbage(static_cast<std::size_t>(len(rng)));
    for (auto& b : garbage) b = static_cast<std::uint8_t>(byte(rng));
    if (i % 3 == 1) {
      // A false header (magic, version, small length) whose announced frame covers the real
      // frame behind it: it must fail authentication without swallowing that frame.
      const Bytes fake = {0x43, 0x4C, kVersion, 4, 20, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0};
      garbage.insert(garbage.end(), fake.begin(), fake.end());
      ++false_headers;
    }
    append(stream, garbage);
    append(stream, frame(key, 9, static_cast<std::uint32_t>(i + 1), msgs[i]));
  }
  // A last real frame long enough to complete any false header announced before it.
  append(stream, frame(key, 9, 1000, msgs.back()));
  std::vector<Message> want = msgs;
  want.push_back(msgs.back());

  for (std::size_t chunk : {std::size_t{1}, std::size_t{64}, std::size_t{4096}}) {
    CAPTURE(chunk);
    PeerSessionBuffer<> s;
    establish(s, key);
    Fed fed;
    feed(s, stream, chunk, fed);
    CHECK_FALSE(fed.closed);
    check_same(fed.got, want);
    CHECK(s.drops().bad_magic > 0);
    CHECK(s.drops().skipped_bytes > 0);
    CHECK(s.drops().unauthenticated >= false_headers);
    CHECK(s.drops().replay == 0);
  }
}

TEST_CASE("an oversized length is dropped, counted and closes the connection") {
  const Key key = key_of(6);
  PeerSessionBuffer<> s;
  establish(s, key);
  Bytes stream = frame(key, 2, 1, Tick{1, 0});
  const std::uint16_t huge = kMaxPayload + 1;
  const Bytes bad = {0x43,
                     0x4C,
                     kVersion,
                     33,
                     static_cast<std::uint8_t>(huge & 0xFF),
                     static_cast<std::uint8_t>(huge >> 8),
                     2,
                     0,
                     2,
                     0,
                     0,
                     0,
                     0,
                     0,
                     0,
                     0};
  append(stream, bad);
  append(stream, frame(key, 2, 3, Tick{3, 0}));
  Fed fed;
  feed(s, stream, stream.size(), fed);
  CHECK(fed.closed);
  REQUIRE(fed.got.size() == 1);
  CHECK(s.drops().oversized == 1);
  Received r;
  CHECK(s.poll(r) == StreamEvent::kClose);
  CHECK(s.writable().empty());
  // The slot is reusable for the next connection.
  establish(s, key);
  Fed again;
  feed(s, frame(key, 2, 1, Tick{1, 0}), 100, again);
  CHECK(again.got.size() == 1);
  CHECK(s.drops().oversized == 1);  // counters describe the slot, they survive reset
}

TEST_CASE("frames under a wrong key are dropped and counted without losing the good ones") {
  const Key key = key_of(7);
  const Key wrong = key_of(8);
  PeerSessionBuffer<> s;
  establish(s, key);
  Bytes stream;
  std::vector<Message> want;
  std::uint32_t seq = 1;
  for (const Message& m : non_handshake_samples()) {
    append(stream, frame(wrong, 2, seq++, m));
    append(stream, frame(key, 2, seq++, m));
    want.push_back(m);
  }
  Fed fed;
  feed(s, stream, 256, fed);
  check_same(fed.got, want);
  CHECK(s.drops().unauthenticated == want.size());
}

TEST_CASE("an authenticated frame of unknown type is dropped as unknown type") {
  const Key key = key_of(9);
  PeerSessionBuffer<> s;
  establish(s, key);
  Bytes stream = raw_frame(key, 2, 1, 99, {1, 2, 3});
  append(stream, frame(key, 2, 2, Tick{2, 0}));
  Fed fed;
  feed(s, stream, stream.size(), fed);
  REQUIRE(fed.got.size() == 1);
  CHECK(std::get<Tick>(fed.got[0].message).t == 2);
  CHECK(s.drops().unknown_type == 1);
  CHECK(s.drops().unauthenticated == 0);
}

TEST_CASE("an authenticated but malformed payload is dropped by reason") {
  const Key key = key_of(10);
  PeerSessionBuffer<> s;
  establish(s, key);
  const std::uint8_t hb = static_cast<std::uint8_t>(MessageType::kHeartbeat);
  Bytes stream = raw_frame(key, 2, 1, hb, {1, 0, 0});                              // too short
  append(stream, raw_frame(key, 2, 2, hb, {1, 0, 0, 0, 0, 0, 0, 0, 9, 0, 0, 0}));  // mode 9
  append(stream,
         raw_frame(key, 2, 3, hb, {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // a byte too many
  append(stream, frame(key, 2, 4, Heartbeat{5, 6, Mode::kWaiting}));
  Fed fed;
  feed(s, stream, stream.size(), fed);
  REQUIRE(fed.got.size() == 1);
  CHECK(std::get<Heartbeat>(fed.got[0].message) == Heartbeat{5, 6, Mode::kWaiting});
  CHECK(s.drops().truncated == 1);
  CHECK(s.drops().corrupt == 2);
}

TEST_CASE("a frame of another protocol version is skipped and counted") {
  const Key key = key_of(11);
  PeerSessionBuffer<> s;
  establish(s, key);
  Bytes old = frame(key, 2, 1, Tick{1, 0});
  old[2] = kVersion + 1;
  Bytes stream = old;
  append(stream, frame(key, 2, 2, Tick{2, 0}));
  Fed fed;
  feed(s, stream, stream.size(), fed);
  REQUIRE(fed.got.size() == 1);
  CHECK(std::get<Tick>(fed.got[0].message).t == 2);
  CHECK(s.drops().bad_version == 1);
}

TEST_CASE("a connection carries one sender: frames from another are dropped") {
  const Key key = key_of(12);
  PeerSessionBuffer<> s;
  establish(s, key);
  Bytes stream = frame(key, 3, 1, Tick{1, 0});
  append(stream, frame(key, 4, 2, Tick{2, 0}));
  append(stream, frame(key, 3, 3, Tick{3, 0}));
  Fed fed;
  feed(s, stream, stream.size(), fed);
  REQUIRE(fed.got.size() == 2);
  CHECK(s.peer() == std::optional<std::uint16_t>(3));
  CHECK(s.drops().wrong_sender == 1);
}

TEST_CASE("before the session key only handshake messages pass, afterwards only the others") {
  const Key k = key_of(13);
  const Key session = key_of(14);
  PeerSessionBuffer<> s;
  s.reset(k);
  Bytes before = frame(k, 3, 1, Heartbeat{});
  append(before, frame(k, 3, 2, Hello{3, ephemeral_of(1), Role::kAgent, 0}));
  Fed fed;
  feed(s, before, before.size(), fed);
  REQUIRE(fed.got.size() == 1);
  CHECK(std::holds_alternative<Hello>(fed.got[0].message));
  CHECK(s.drops().unexpected == 1);
  CHECK_FALSE(s.established());

  s.set_session_key(session);
  CHECK(s.established());
  Bytes after = frame(session, 3, 3, HelloProof{3, {}});
  append(after, frame(k, 3, 4, Heartbeat{}));  // the deployment key is no longer accepted
  append(after, frame(session, 3, 5, Heartbeat{1, 2, Mode::kNormal}));
  feed(s, after, after.size(), fed);
  REQUIRE(fed.got.size() == 2);
  CHECK(std::get<Heartbeat>(fed.got[1].message) == Heartbeat{1, 2, Mode::kNormal});
  CHECK(s.drops().unexpected == 2);
  CHECK(s.drops().unauthenticated == 1);
}

TEST_CASE("the stream ending inside a frame counts as truncated") {
  const Key key = key_of(15);
  PeerSessionBuffer<> s;
  establish(s, key);
  const Bytes f = frame(key, 2, 1, Tick{1, 0});
  Fed fed;
  feed(s, std::span(f).first(f.size() - 1), 100, fed);
  CHECK(fed.got.empty());
  s.end_of_stream();
  CHECK(s.drops().truncated == 1);
}

TEST_CASE("a reassembler over too small a ring refuses instead of misbehaving") {
  std::array<std::uint8_t, kMaxFrameSize - 1> ring{};
  StreamReassembler r(ring);
  DropCounters d;
  std::span<const std::uint8_t> frame_out;
  CHECK(r.next(frame_out, d) == StreamEvent::kClose);
  CHECK(r.push(std::vector<std::uint8_t>(10, 0)) == 0);
}

TEST_CASE("the bare reassembler hands out candidates and resynchronises on reject") {
  const Key key = key_of(16);
  StreamReassemblerBuffer<> r;
  DropCounters d;
  const Bytes f = frame(key, 2, 1, Tick{1, 0});
  const Bytes f2 = frame(key, 2, 2, Tick{2, 0});
  Bytes stream = {0x00, 0x43, 0x43};
  append(stream, f);
  append(stream, f2);
  REQUIRE(r.push(stream) == stream.size());
  std::span<const std::uint8_t> got;
  REQUIRE(r.next(got, d) == StreamEvent::kFrame);
  CHECK(std::equal(got.begin(), got.end(), f.begin(), f.end()));
  CHECK(d.bad_magic == 1);
  CHECK(d.skipped_bytes == 3);
  r.reject(d);  // as if the tag had failed: the search continues inside the frame
  REQUIRE(r.next(got, d) == StreamEvent::kFrame);
  CHECK(std::equal(got.begin(), got.end(), f2.begin(), f2.end()));
  CHECK(d.skipped_bytes == 3 + f.size());
  CHECK(d.bad_magic == 1);  // the rejected frame's bytes are not a new garbage run
  r.consume();
  CHECK(r.buffered() == 0);
  CHECK(r.next(got, d) == StreamEvent::kNeedMore);
}
