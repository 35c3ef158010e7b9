// libFuzzer harness for the control frames between host and agent: Start, Tick, TickDone,
// Break, Repair and Stop. The first input byte picks the type (so every mutation lands on a
// control decoder), the rest is the payload. A payload the decoder accepts must be in its
// documented domain and re-encode to the very same bytes; sealed under a session key, sent by
// the host and split at an input-chosen point, it must come out of the agent's stream as the
// same message, and a refused one must be dropped and counted, never delivered.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>

#include "shared/core/capacity.h"
#include "shared/wire/codec.h"
#include "shared/wire/session.h"
#include "tests/fuzz/fuzz_key.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::wire;
using couplet::fuzz::require;

namespace {

constexpr std::uint8_t kFirstControl = static_cast<std::uint8_t>(MessageType::kStart);
constexpr std::uint8_t kControlTypes = 6;  // Start, Tick, TickDone, Break, Repair, Stop
static_assert(static_cast<std::uint8_t>(MessageType::kStop) == kFirstControl + kControlTypes - 1);

PeerSessionBuffer<> g_stream;
std::array<std::uint8_t, kMaxFrameSize> g_buf;

void check_domain(const Message& m) {
  if (const auto* s = std::get_if<Start>(&m)) {
    require(s->scale_milli > 0 && s->tick_ms > 0);
    require(s->clock == ClockMode::kLockstep || s->clock == ClockMode::kRealtime);
  } else if (const auto* d = std::get_if<TickDone>(&m)) {
    require(d->sent.size() <= kMaxTickDonePeers);
    for (std::size_t i = 0; i < d->sent.size(); ++i) {
      require(d->sent[i].peer < kMaxAgents);
      require(i == 0 || d->sent[i - 1].peer < d->sent[i].peer);
    }
  } else if (const auto* b = std::get_if<Break>(&m)) {
    require(b->agent < kMaxAgents);
  } else if (const auto* r = std::get_if<Repair>(&m)) {
    require(r->agent < kMaxAgents);
  } else {
    require(std::holds_alternative<Tick>(m) || std::holds_alternative<Stop>(m));
  }
}

// The payload sealed in a host frame, pushed in two pieces split at `split`.
void through_stream(std::uint8_t type, std::span<const std::uint8_t> body, std::size_t split,
                    const Result<Message>& direct) {
  Header h;
  h.type = type;
  h.sender = kHostSender;
  h.sequence = 1;
  const Result<std::size_t> n = seal_frame(fuzz_key(), h, body, g_buf);
  require(n.ok());
  const std::span<const std::uint8_t> frame = std::span(g_buf).first(*n);
  split = std::min(split, frame.size());
  g_stream.reset(fuzz_key());
  g_stream.set_session_key(fuzz_key());
  require(g_stream.push(frame.first(split)) == split);
  Received got;
  StreamEvent ev = g_stream.poll(got);
  if (split < frame.size()) {
    require(ev == StreamEvent::kNeedMore);  // nothing is delivered before the frame is whole
    require(g_stream.push(frame.subspan(split)) == frame.size() - split);
    ev = g_stream.poll(got);
  }
  if (direct.ok()) {
    require(ev == StreamEvent::kFrame && got.message == *direct);
    require(got.header.type == type && got.header.sender == kHostSender);
  } else {
    require(ev == StreamEvent::kNeedMore && g_stream.drops().frames() > 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = init() == Status::kOk;
  require(ready);
  if (size == 0) return 0;
  const std::uint8_t type = static_cast<std::uint8_t>(kFirstControl + data[0] % kControlTypes);
  std::span<const std::uint8_t> body(data + 1, size - 1);
  if (body.size() > kMaxPayload) body = body.first(kMaxPayload);
  const Result<Message> m = decode(type, body);
  if (m.ok()) {
    require(static_cast<std::uint8_t>(type_of(*m)) == type);
    require(validate(*m) == Status::kOk);
    check_domain(*m);
    const Result<std::size_t> n = encode(*m, g_buf);
    require(n.ok() && *n == body.size() && std::equal(body.begin(), body.end(), g_buf.begin()));
  } else {
    require(m.status() != Status::kOk);
  }
  through_stream(type, body, data[0] / kControlTypes, m);
  return 0;
}
