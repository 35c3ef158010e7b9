#include <doctest/doctest.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/messages.h"
#include "tests/shared/wire/samples.h"

using namespace couplet;
using namespace couplet::wire;
using couplet::wire::testing::ephemeral_of;
using couplet::wire::testing::key_of;
using couplet::wire::testing::sample_messages;

namespace {

std::vector<std::uint8_t> payload_of(const Message& m) {
  std::vector<std::uint8_t> buf(kMaxPayload);
  const Result<std::size_t> n = encode(m, buf);
  REQUIRE(n.ok());
  buf.resize(*n);
  return buf;
}

std::uint8_t type_byte(const Message& m) {
  return static_cast<std::uint8_t>(type_of(m));
}

}  // namespace

TEST_CASE("every message type survives encode, frame and decode with all fields equal") {
  const Key key = key_of(7);
  std::vector<bool> seen(256, false);
  std::uint32_t seq = 100;
  for (const Message& m : sample_messages()) {
    CAPTURE(to_string(type_of(m)));
    std::vector<std::uint8_t> buf(kMaxFrameSize);
    const Result<std::size_t> n = encode_frame(key, 17, seq, 5000 + seq, m, buf);
    REQUIRE(n.ok());
    buf.resize(*n);
    const Result<Received> r = decode_frame(key, buf);
    REQUIRE(r.ok());
    CHECK(r->header.type == type_byte(m));
    CHECK(r->header.sender == 17);
    CHECK(r->header.sequence == seq);
    CHECK(r->header.tick == 5000 + seq);
    CHECK(r->header.payload_size == *n - kMinFrameSize);
    CHECK(r->message == m);
    seen[type_byte(m)] = true;
    ++seq;
  }
  for (int t = 0; t < 256; ++t) {
    CAPTURE(t);
    CHECK(seen[static_cast<std::size_t>(t)] == is_known_type(static_cast<std::uint8_t>(t)));
  }
}

TEST_CASE("payload sizes are the documented ones") {
  const std::vector<std::pair<Message, std::size_t>> table = {
      {Hello{}, 36},
      {HelloAck{}, 50},
      {HelloProof{}, 18},
      {Heartbeat{}, 12},
      {Request{0, 0, 1}, 28},
      {Bid{}, 14},
      {Reply{}, 9},
      {Confirm{0, 0, 1, {}}, 15},
      {Warning{}, 24},
      {Inherit{}, 10},
      {Return{}, 10},
      {Start{}, 25},
      {Tick{}, 6},
      {TickDone{}, 6},
      {Break{}, 2},
      {Repair{}, 2},
      {Stop{}, 0},
      {Trace{}, 34},
  };
  for (const auto& [m, size] : table) {
    CAPTURE(to_string(type_of(m)));
    CHECK(payload_of(m).size() == size);
  }
  for (const Message& m : sample_messages()) {
    if (const auto* c = std::get_if<Confirm>(&m))
      CHECK(payload_of(m).size() == 15 + 2 * c->helpers.size());
    if (const auto* t = std::get_if<TickDone>(&m))
      CHECK(payload_of(m).size() == 6 + 4 * t->sent.size());
  }
}

TEST_CASE("every truncated payload is truncated and every extended one corrupt") {
  for (const Message& m : sample_messages()) {
    const std::vector<std::uint8_t> p = payload_of(m);
    CAPTURE(to_string(type_of(m)));
    for (std::size_t n = 0; n < p.size(); ++n) {
      CAPTURE(n);
      REQUIRE(decode(type_byte(m), std::span(p).first(n)).status() == Status::kTruncated);
    }
    std::vector<std::uint8_t> longer = p;
    longer.push_back(0);
    CHECK(decode(type_byte(m), longer).status() == Status::kCorrupt);
    const Result<Message> back = decode(type_byte(m), p);
    REQUIRE(back.ok());
    CHECK(*back == m);
  }
}

TEST_CASE("fields outside their domain are corrupt on decode and refused on encode") {
  // Each row starts from a valid message and breaks one field.
  const std::vector<std::pair<const char*, Message>> bad = {
      {"hello agent too large", Hello{kMaxAgents, ephemeral_of(1), Role::kAgent, 0}},
      {"hello host without host id", Hello{3, ephemeral_of(1), Role::kHost, 0}},
      {"hello host id as agent", Hello{kHostSender, ephemeral_of(1), Role::kAgent, 0}},
      {"hello unknown role", Hello{3, ephemeral_of(1), static_cast<Role>(2), 0}},
      {"hello unknown flag", Hello{3, ephemeral_of(1), Role::kAgent, 0x02}},
      {"ack agent", HelloAck{kMaxAgents, {}, {}}},
      {"proof agent", HelloProof{0xFFFE, {}}},
      {"heartbeat state", Heartbeat{kMaxProductStates, 0, Mode::kNormal}},
      {"heartbeat mode", Heartbeat{0, 0, static_cast<Mode>(5)}},
      {"heartbeat region", Heartbeat{0, kMaxWorkspaceRegions, Mode::kNormal}},
      {"heartbeat group", Heartbeat{0, 0, Mode::kNormal, kMaxGroups, 0}},
      {"request empty chi", Request{1, 2, 0, 3, 0, 0, 0, 0}},
      {"request requester", Request{1, kMaxAgents, 1, 3, 0, 0, 0, 0}},
      {"request buchi state", Request{1, 2, 1, 3, kMaxBuchiStates, 0, 0, 0}},
      {"request product state", Request{1, 2, 1, 3, 0, kMaxProductStates, 0, 0}},
      {"request region", Request{1, 2, 1, kMaxWorkspaceRegions, 0, 0, 0, 0}},
      {"bid proposition", Bid{1, 2, 64, 0, 3, 0}},
      {"bid bidder", Bid{1, 2, 1, 0, kMaxAgents, 0}},
      {"bid flags", Bid{1, 2, 1, 0, 3, 0x80}},
      {"reply proposition", Reply{1, 2, 3, 64}},
      {"reply helper", Reply{kHostSender, 2, 3, 1}},
      {"confirm empty", Confirm{1, 2, 0, {}}},
      {"warning break by other", Warning{1, 2, 3, FailureKind::kBreak, 0, 0, 0, 0}},
      {"warning crash by itself", Warning{1, 2, 2, FailureKind::kCrash, 0, 0, 0, 0}},
      {"warning kind", Warning{1, 2, 3, static_cast<FailureKind>(2), 0, 0, 0, 0}},
      {"warning state", Warning{1, 2, 2, FailureKind::kBreak, 0, kMaxProductStates, 0, 0}},
      {"warning group", Warning{1, 2, 2, FailureKind::kBreak, kMaxGroups, 0, 0, 0}},
      {"warning region", Warning{1, 2, 2, FailureKind::kBreak, 0, 0, kMaxWorkspaceRegions, 0}},
      {"warning capacity mask beyond the groups",
       Warning{1, 2, 2, FailureKind::kBreak, 0, 0, 0, 1u << kMaxGroups}},
      {"inherit inheritor", Inherit{1, kMaxAgents, 0}},
      {"return agent", Return{1, kMaxAgents, 0}},
      {"start clock", Start{0, static_cast<ClockMode>(2), 0, 1000, 100}},
      {"start scale", Start{0, ClockMode::kRealtime, 0, 0, 100}},
      {"start tick", Start{0, ClockMode::kLockstep, 0, 1000, 0}},
      {"break agent", Break{kMaxAgents}},
      {"repair agent", Repair{kHostSender}},
      {"trace event", Trace{0, 0, TraceEvent::kCount, 0, 0, std::nullopt, std::nullopt, 0, 0}},
      {"trace other", Trace{0, 0, TraceEvent::kArrive, 0, 0, kMaxAgents, std::nullopt, 0, 0}},
      {"trace agent", Trace{0, kMaxAgents, TraceEvent::kArrive, 0, 0, {}, {}, 0, 0}},
      {"trace region", Trace{0, 0, TraceEvent::kArrive, kMaxWorkspaceRegions, 0, {}, {}, 0, 0}},
  };
  for (const auto& [what, m] : bad) {
    CAPTURE(what);
    CHECK(validate(m) == Status::kCorrupt);
    std::vector<std::uint8_t> buf(kMaxPayload);
    CHECK(encode(m, buf).status() == Status::kInvalidArgument);
  }
}

TEST_CASE("decoding a hand-made payload with a field out of domain gives corrupt") {
  // Heartbeat with mode 9: 12 bytes, valid length, invalid value.
  const std::vector<std::uint8_t> hb = {1, 0, 0, 0, 2, 0, 0, 0, 9, 0, 0, 0};
  CHECK(decode(static_cast<std::uint8_t>(MessageType::kHeartbeat), hb).status() ==
        Status::kCorrupt);
  // Request with chi = 0.
  std::vector<std::uint8_t> rq = payload_of(Request{1, 2, 1, 3, 0, 0, 0, 0});
  rq[6] = 0;
  CHECK(decode(static_cast<std::uint8_t>(MessageType::kRequest), rq).status() == Status::kCorrupt);
}

TEST_CASE("a global region id above 16 bits survives every message that carries one") {
  // Row 16 of a 17x4096 grid: the id 16 * 4096 + 4 that 16 bits would cut to 4.
  constexpr RegionId kWide = 16 * 4096 + 4;
  const std::vector<Message> carriers = {
      Heartbeat{1, kWide, Mode::kNormal, 0, 0},
      Request{1, 2, 1, kWide, 0, 0, 0, 0},
      Warning{1, 2, 2, FailureKind::kBreak, 0, 0, kWide, 0, 2},
      Trace{0, 0, TraceEvent::kArrive, kWide, 0, std::nullopt, std::nullopt, 0, 0},
  };
  for (const Message& m : carriers) {
    CAPTURE(to_string(type_of(m)));
    const Result<Message> back = decode(type_byte(m), payload_of(m));
    REQUIRE(back.ok());
    const RegionId region = std::visit(
        [](const auto& x) -> RegionId {
          if constexpr (requires { x.region; })
            return x.region;
          else
            return 0;
        },
        *back);
    CHECK(region == kWide);
  }
}

TEST_CASE("a list count at its capacity decodes") {
  Confirm full{1, 2, 1, {}};
  for (std::size_t h = 0; h < kMaxConfirmHelpers; ++h)
    REQUIRE(full.helpers.push_back(static_cast<std::uint16_t>(h)) == Status::kOk);
  const std::vector<std::uint8_t> p = payload_of(full);
  CHECK(p[14] == kMaxConfirmHelpers);
  const Result<Message> back = decode(static_cast<std::uint8_t>(MessageType::kConfirm), p);
  REQUIRE(back.ok());
  CHECK(std::get<Confirm>(*back) == full);
}

TEST_CASE("a list count above its capacity is oversized") {
  std::vector<std::uint8_t> confirm = payload_of(Confirm{1, 2, 1, {}});
  confirm[14] = static_cast<std::uint8_t>(kMaxConfirmHelpers + 1);
  confirm.resize(15 + 2 * (kMaxConfirmHelpers + 1), 0);
  CHECK(decode(static_cast<std::uint8_t>(MessageType::kConfirm), confirm).status() ==
        Status::kOversized);

  std::vector<std::uint8_t> done = payload_of(TickDone{1, {}});
  done[4] = static_cast<std::uint8_t>((kMaxTickDonePeers + 1) & 0xFF);
  done[5] = static_cast<std::uint8_t>((kMaxTickDonePeers + 1) >> 8);
  CHECK(decode(static_cast<std::uint8_t>(MessageType::kTickDone), done).status() ==
        Status::kOversized);
}

TEST_CASE("TickDone peers must be strictly increasing so the encoding is unique") {
  TickDone t{1, {}};
  REQUIRE(t.sent.push_back({4, 1}) == Status::kOk);
  REQUIRE(t.sent.push_back({4, 2}) == Status::kOk);
  CHECK(validate(t) == Status::kCorrupt);
  t.sent[1].peer = 3;
  CHECK(validate(t) == Status::kCorrupt);
  t.sent[1].peer = 5;
  CHECK(validate(t) == Status::kOk);
}

TEST_CASE("an absent optional trace field must be encoded as zero") {
  const Trace plain{5, 1, TraceEvent::kArrive, 2, 3, std::nullopt, std::nullopt, 0, 0};
  std::vector<std::uint8_t> p = payload_of(plain);
  REQUIRE(p.size() == 34);
  const std::uint8_t type = static_cast<std::uint8_t>(MessageType::kTrace);
  CHECK(decode(type, p).ok());
  std::vector<std::uint8_t> other_set = p;
  other_set[16] = 1;  // `other` value without its presence bit
  CHECK(decode(type, other_set).status() == Status::kCorrupt);
  std::vector<std::uint8_t> request_set = p;
  request_set[18] = 1;  // `request_id` value without its presence bit
  CHECK(decode(type, request_set).status() == Status::kCorrupt);
  std::vector<std::uint8_t> unknown_bit = p;
  unknown_bit[7] = 0x04;
  CHECK(decode(type, unknown_bit).status() == Status::kCorrupt);
  // With the bit set, a zero value is a present zero, distinct from absent.
  std::vector<std::uint8_t> present_zero = p;
  present_zero[7] = 0x01;
  const Result<Message> m = decode(type, present_zero);
  REQUIRE(m.ok());
  CHECK(std::get<Trace>(*m).other == std::optional<std::uint16_t>(0));
}

TEST_CASE("unknown types are reported as such by the payload decoder") {
  for (int t = 0; t < 256; ++t) {
    if (is_known_type(static_cast<std::uint8_t>(t))) continue;
    CHECK(decode(static_cast<std::uint8_t>(t), {}).status() == Status::kUnknownType);
  }
}

TEST_CASE("encoding reports a buffer that is too small") {
  for (const Message& m : sample_messages()) {
    const std::size_t size = payload_of(m).size();
    if (size == 0) continue;
    std::vector<std::uint8_t> buf(size - 1);
    CHECK(encode(m, buf).status() == Status::kCapacityExceeded);
  }
}

TEST_CASE("costs travel as rounded, saturated fixed point") {
  CHECK(to_fixed_cost(1.2344) == 1234);
  CHECK(to_fixed_cost(1.2346) == 1235);
  CHECK(to_fixed_cost(-0.5) == -500);
  CHECK(to_fixed_cost(1e12) == std::numeric_limits<std::int32_t>::max());
  CHECK(to_fixed_cost(-1e12) == std::numeric_limits<std::int32_t>::min());
  CHECK(to_fixed_cost(std::numeric_limits<double>::quiet_NaN()) ==
        std::numeric_limits<std::int32_t>::max());
  CHECK(to_fixed_cost(std::numeric_limits<double>::infinity()) ==
        std::numeric_limits<std::int32_t>::max());
}

TEST_CASE("names of types and trace events are distinct") {
  std::vector<std::string> names;
  for (int t = 0; t < 256; ++t)
    if (is_known_type(static_cast<std::uint8_t>(t)))
      names.emplace_back(to_string(static_cast<MessageType>(t)));
  for (int e = 0; e < static_cast<int>(TraceEvent::kCount); ++e)
    names.push_back(std::string("event:") + to_string(static_cast<TraceEvent>(e)));
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  for (const std::string& n : names) CHECK(n.find("unknown") == std::string::npos);
}
