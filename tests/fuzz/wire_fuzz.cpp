// libFuzzer harness for the wire protocol (scripts/fuzz.sh builds and runs it). Each input is
// used three ways: as one whole frame, as a type byte plus payload for the payload decoder (the
// tag would otherwise stop the fuzzer at the first byte it changes), and as a TCP byte stream.
// Besides crashes and sanitizer reports it traps on broken invariants: a decoded payload must
// re-encode to the same bytes, and a frame sealed with the right key must decode exactly as its
// payload does.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"
#include "tests/fuzz/fuzz_key.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::wire;
using couplet::fuzz::require;

namespace {

bool is_handshake(std::uint8_t type) {
  return type == static_cast<std::uint8_t>(MessageType::kHello) ||
         type == static_cast<std::uint8_t>(MessageType::kHelloAck) ||
         type == static_cast<std::uint8_t>(MessageType::kHelloProof);
}

PeerSessionBuffer<> g_stream;
PeerSessionBuffer<kMaxFrameSize> g_sealed;
std::array<std::uint8_t, kMaxFrameSize> g_buf;

void whole_frame(const Key& key, std::span<const std::uint8_t> in) {
  const Result<Received> r = decode_frame(key, in);
  const Result<std::size_t> size = frame_size_from_header(in);
  if (r.ok()) require(size.ok() && *size == in.size());
}

void payload(std::span<const std::uint8_t> in) {
  if (in.empty()) return;
  const std::uint8_t type = in[0];
  const std::span<const std::uint8_t> body = in.subspan(1);
  const Result<Message> m = decode(type, body);
  if (!m.ok()) {
    require(m.status() != Status::kOk);
    return;
  }
  require(is_known_type(type));
  require(static_cast<std::uint8_t>(type_of(*m)) == type);
  require(validate(*m) == Status::kOk);
  // One encoding per message: decode then encode gives back the very same bytes.
  const Result<std::size_t> n = encode(*m, g_buf);
  require(n.ok() && *n == body.size());
  for (std::size_t i = 0; i < body.size(); ++i) require(g_buf[i] == body[i]);

  // Drive a handshake with whatever the input decoded to: it must refuse or proceed, not crash.
  Handshake hs;
  if (const auto* hello = std::get_if<Hello>(&*m)) {
    hs.start_responder(fuzz_keys()[0], 7, fuzz_keys()[1]);
    (void)hs.on_hello(hello->agent, *hello, fuzz_keys()[2].public_key);
  } else if (const auto* ack = std::get_if<HelloAck>(&*m)) {
    (void)hs.start_initiator(fuzz_keys()[0], 7, ack->agent, fuzz_keys()[2].public_key,
                             fuzz_keys()[1]);
    (void)hs.on_ack(ack->agent, *ack);
  } else if (const auto* proof = std::get_if<HelloProof>(&*m)) {
    (void)hs.on_proof(proof->agent, *proof);
  }
}

void sealed(std::span<const std::uint8_t> in) {
  if (in.empty()) return;
  const std::uint8_t type = in[0];
  std::span<const std::uint8_t> body = in.subspan(1);
  if (body.size() > kMaxPayload) body = body.first(kMaxPayload);
  Header h;
  h.type = type;
  h.sender = 3;
  h.sequence = 1;
  const Result<std::size_t> n = seal_frame(fuzz_key(), h, body, g_buf);
  require(n.ok());
  g_sealed.reset(fuzz_key());
  if (!is_handshake(type)) g_sealed.set_session_key(fuzz_key());
  require(g_sealed.push(std::span(g_buf).first(*n)) == *n);
  Received got;
  const StreamEvent ev = g_sealed.poll(got);
  const Result<Message> direct = decode(type, body);
  if (direct.ok()) {
    require(ev == StreamEvent::kFrame);
    require(got.message == *direct);
    require(got.header.type == type && got.header.sender == 3);
  } else {
    require(ev == StreamEvent::kNeedMore);
    require(g_sealed.drops().frames() > 0);
  }
}

void stream(std::span<const std::uint8_t> in) {
  g_stream.reset(fuzz_key());
  if (!in.empty() && (in[0] & 1) != 0) g_stream.set_session_key(fuzz_key());
  // Chunk sizes taken from the input, so the split points vary with it.
  const std::size_t chunk = in.empty() ? 1 : 1 + in[in.size() - 1] % 97;
  std::size_t off = 0;
  Received got;
  for (;;) {
    StreamEvent ev;
    while ((ev = g_stream.poll(got)) == StreamEvent::kFrame) {
      require(validate(got.message) == Status::kOk);
    }
    if (ev == StreamEvent::kClose || off == in.size()) break;
    const std::size_t n = g_stream.push(in.subspan(off, std::min(chunk, in.size() - off)));
    require(n > 0);
    off += n;
  }
  g_stream.end_of_stream();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = init() == Status::kOk;
  require(ready);
  const std::span<const std::uint8_t> in(data, size);
  whole_frame(fuzz_key(), in);
  payload(in);
  sealed(in);
  stream(in);
  return 0;
}
