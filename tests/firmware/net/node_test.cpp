// The network shell in one process: real loopback sockets between Node instances and a test
// thread playing strangers and misbehaving peers.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "firmware/net/node.h"
#include "host/run/deployment_info.h"
#include "tests/support/hostile.h"
#include "tests/support/impostor.h"

using namespace couplet;
using namespace couplet::firmware::net;

namespace {

struct Recorder final : NodeEvents {
  std::vector<std::pair<std::uint16_t, wire::Received>> messages;
  std::vector<std::uint16_t> ups, downs;
  void on_peer_message(std::uint16_t peer, const wire::Received& m) override {
    messages.emplace_back(peer, m);
  }
  void on_host_message(const wire::Received&) override {}
  void on_link_up(std::uint16_t peer) override { ups.push_back(peer); }
  void on_link_down(std::uint16_t peer) override { downs.push_back(peer); }
  void on_wakeup() override {}
};

template <class Pred>
bool run_until(asio::io_context& io, Pred pred, int ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    io.restart();
    io.run_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Agent i's key pair, the same for every node and test of this process (a deployment's table).
const wire::KeyPair& test_key(std::uint16_t agent) {
  static const std::vector<wire::KeyPair> keys = [] {
    (void)wire::init();
    std::vector<wire::KeyPair> out;
    for (int i = 0; i < 8; ++i) out.push_back(wire::generate_keypair());
    return out;
  }();
  return keys.at(agent);
}

NodeConfig config(std::uint16_t self, const std::vector<std::uint16_t>& ports) {
  NodeConfig c;
  c.self = self;
  c.agent_count = static_cast<std::uint16_t>(ports.size());
  c.identity = test_key(self);
  for (std::uint16_t i = 0; i < ports.size(); ++i) c.peer_keys[i] = test_key(i).public_key;
  for (std::size_t i = 0; i < ports.size(); ++i)
    c.peers[i] = Tcp::endpoint(asio::ip::make_address("127.0.0.1"), ports[i]);
  return c;
}

wire::Request request(std::uint32_t id) {
  wire::Request r;
  r.request_id = id;
  r.requester = 0;
  r.chi = 3;
  return r;
}

// Plays agent `self` towards a node: the initiator's half of the handshake over a raw socket.
struct KeyHolder {
  testing::RawClient socket;
  wire::Key session;
  bool ok = false;
  std::uint32_t seq = 1;
  KeyHolder(std::uint16_t port, std::uint16_t self, std::uint16_t responder,
            const wire::KeyPair& key)
      : socket(port) {
    wire::Handshake hs;
    const wire::Key& frames = wire::handshake_frame_key();
    const wire::Hello hello = hs.start_initiator(
        key, self, responder, test_key(responder).public_key, wire::generate_keypair());
    socket.send(testing::frame(frames, self, seq++, hello));
    const std::size_t ack_size = wire::kHeaderSize + 50 + wire::kTagSize;
    std::vector<std::uint8_t> bytes;
    // The ack, however busy the machine: up to 3 s, in short reads.
    for (int waited = 0; bytes.size() < ack_size && waited < 3000; waited += 20) {
      const auto more = socket.read_for(20);
      bytes.insert(bytes.end(), more.begin(), more.end());
    }
    if (bytes.size() < ack_size) return;
    const auto ack = wire::decode_frame(frames, std::span(bytes.data(), ack_size));
    if (!ack.ok() || !std::holds_alternative<wire::HelloAck>(ack->message)) return;
    const auto proof = hs.on_ack(ack->header.sender, std::get<wire::HelloAck>(ack->message));
    if (!proof.ok()) return;
    ok = socket.send(testing::frame(frames, self, seq++, *proof));
    session = hs.session_key();
  }
};

// Starts one node per port, agent i on ports[i], each reporting to rec[i].
void start_nodes(asio::io_context& io, const std::vector<std::uint16_t>& ports,
                 std::vector<std::unique_ptr<Node>>& nodes, std::vector<Recorder>& rec) {
  for (std::uint16_t i = 0; i < ports.size(); ++i) {
    nodes.push_back(std::make_unique<Node>());
    REQUIRE(nodes.back()->start(io, config(i, ports), rec[i]) == Status::kOk);
  }
}

}  // namespace

TEST_CASE("three nodes form a mesh, deliver frames in order and reconnect after a peer restarts") {
  const auto ports = run::pick_free_ports(3);
  asio::io_context io;
  std::vector<std::unique_ptr<Node>> nodes;
  std::vector<Recorder> rec(3);
  start_nodes(io, ports, nodes, rec);
  const auto all_meshed = [&] {
    for (auto& n : nodes)
      if (!n->mesh_complete()) return false;
    return true;
  };
  REQUIRE(run_until(io, all_meshed, 3000));
  CHECK(nodes[0]->open_peers() == 2);

  for (std::uint32_t id = 1; id <= 3; ++id)
    REQUIRE(nodes[0]->send_peer(2, 7, request(id)) == Status::kOk);
  REQUIRE(nodes[1]->send_peer(2, 8, wire::Reply{1, 0, 9, 1}) == Status::kOk);
  CHECK(nodes[0]->send_peer(0, 7, request(4)) == Status::kUnavailable);  // no link to itself
  REQUIRE(run_until(
      io, [&] { return rec[2].messages.size() == 4; }, 2000));
  std::vector<std::uint32_t> ids;
  for (const auto& [peer, m] : rec[2].messages) {
    if (peer != 0) continue;
    CHECK(m.header.tick == 7);
    CHECK(m.header.sender == 0);
    ids.push_back(std::get<wire::Request>(m.message).request_id);
  }
  CHECK(ids == std::vector<std::uint32_t>{1, 2, 3});
  CHECK(nodes[0]->stats().sent[static_cast<std::size_t>(wire::MessageType::kRequest)] == 3);
  CHECK(nodes[2]->stats().received[static_cast<std::size_t>(wire::MessageType::kRequest)] == 3);

  // Agent 1 goes away and comes back as a fresh process would: agent 0 dials it again.
  nodes[1]->shutdown();
  REQUIRE(run_until(
      io, [&] { return !nodes[0]->peer_open(1) && !nodes[2]->peer_open(1); }, 2000));
  CHECK(rec[0].downs == std::vector<std::uint16_t>{1});
  Recorder again;
  auto reborn = std::make_unique<Node>();
  REQUIRE(run_until(
      io, [&] { return nodes[0]->stats().connect_failures > 0; }, 2000));
  REQUIRE(reborn->start(io, config(1, ports), again) == Status::kOk);
  REQUIRE(run_until(
      io, [&] { return reborn->mesh_complete() && nodes[0]->mesh_complete(); }, 4000));
  CHECK(nodes[0]->peer_open(1));
  reborn->shutdown();
  for (auto& n : nodes) n->shutdown();
  io.restart();
  io.run_for(std::chrono::milliseconds(200));
}

TEST_CASE("strangers, wrong keys, garbage and wrong-direction peers are refused and counted") {
  const auto ports = run::pick_free_ports(3);
  asio::io_context io;
  Recorder rec;
  Node node;
  REQUIRE(node.start(io, config(1, ports), rec) == Status::kOk);
  std::atomic<int> closed{0};
  std::atomic<bool> done{false};
  std::thread attacker([&] {
    {
      testing::RawClient s(ports[1]);
      s.send(testing::garbage(2000));
      closed += s.closed_within(2000);
    }
    {
      testing::RawClient s(ports[1]);
      s.send(testing::frame(testing::wrong_key(), 0, 1, wire::Hello{0, wire::Ephemeral{}}));
      closed += s.closed_within(2000);
    }
    {
      testing::RawClient s(ports[1]);
      s.send(testing::flood(500, 0));
      closed += s.closed_within(2000);
    }
    {  // holds the key, but agent 2 must be dialled by agent 1, not dial it
      KeyHolder k(ports[1], 2, 1, test_key(2));
      closed += k.socket.closed_within(2000);
    }
    done = true;
  });
  REQUIRE(run_until(
      io, [&] { return done.load(); }, 10000));
  attacker.join();
  CHECK(closed == 4);
  CHECK(node.stats().handshake_failures == 3);
  CHECK(node.stats().refused == 1);
  CHECK(node.all_drops().unauthenticated >= 2);
  CHECK(node.all_drops().bad_magic >= 1);
  CHECK(rec.ups.empty());
  CHECK(rec.messages.empty());
  node.shutdown();
  io.restart();
  io.run_for(std::chrono::milliseconds(100));
}

TEST_CASE("an authenticated peer loses replays and is cut off after too many refused frames") {
  const auto ports = run::pick_free_ports(2);
  asio::io_context io;
  Recorder rec;
  Node node;
  REQUIRE(node.start(io, config(1, ports), rec) == Status::kOk);
  std::atomic<bool> done{false}, handshake_ok{false}, cut_off{false};
  std::thread peer([&] {
    KeyHolder k(ports[1], 0, 1, test_key(0));
    handshake_ok = k.ok;
    const auto first = testing::frame(k.session, 0, k.seq++, request(1));
    k.socket.send(first);
    k.socket.send(first);  // a replay
    for (std::uint32_t i = 0; i < kMaxDropsPerLink + 5; ++i) {
      auto f = testing::frame(k.session, 0, k.seq++, request(2 + i));
      if (f.empty()) break;
      f[f.size() - 1] ^= 1;  // the tag no longer matches
      if (!k.socket.send(f)) break;
    }
    cut_off = k.socket.closed_within(2000);
    done = true;
  });
  REQUIRE(run_until(
      io, [&] { return done.load(); }, 8000));
  peer.join();
  CHECK(handshake_ok);
  CHECK(cut_off);
  CHECK(rec.ups == std::vector<std::uint16_t>{0});
  CHECK(rec.downs == std::vector<std::uint16_t>{0});
  REQUIRE(rec.messages.size() == 1);
  CHECK(std::get<wire::Request>(rec.messages[0].second.message).request_id == 1);
  CHECK(node.all_drops().replay == 1);
  CHECK(node.all_drops().unauthenticated >= kMaxDropsPerLink - 1);
  CHECK(node.stats().closed_for_drops == 1);
  node.shutdown();
  io.restart();
  io.run_for(std::chrono::milliseconds(100));
}

TEST_CASE("a connection that never says Hello is closed after the stranger's timeout") {
  const auto ports = run::pick_free_ports(2);
  asio::io_context io;
  Recorder rec;
  Node node;
  REQUIRE(node.start(io, config(1, ports), rec) == Status::kOk);
  std::atomic<bool> done{false}, closed{false};
  std::atomic<long long> waited{0};
  std::thread idle([&] {
    testing::RawClient s(ports[1]);
    const auto t0 = std::chrono::steady_clock::now();
    closed = s.closed_within(static_cast<int>(kHelloTimeoutMs) + 2000);
    waited =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0)
            .count();
    done = true;
  });
  REQUIRE(run_until(
      io, [&] { return done.load(); }, 8000));
  idle.join();
  CHECK(closed);
  CHECK(waited >= kHelloTimeoutMs - 200);
  CHECK(waited < kHandshakeTimeoutMs);
  CHECK(node.stats().handshake_failures == 1);
  node.shutdown();
  io.restart();
  io.run_for(std::chrono::milliseconds(100));
}

TEST_CASE("a second link for an index must prove that index's key; the open link survives") {
  const auto ports = run::pick_free_ports(3);
  asio::io_context io;
  std::vector<std::unique_ptr<Node>> nodes;
  std::vector<Recorder> rec(3);
  start_nodes(io, ports, nodes, rec);
  REQUIRE(run_until(
      io, [&] { return nodes[0]->mesh_complete() && nodes[2]->mesh_complete(); }, 3000));
  std::atomic<bool> done{false};
  std::atomic<int> refused{0}, accepted{0};
  std::thread attacker([&] {
    // Claims agent 0 towards agent 2: with a fresh key, and with agent 1's genuine key.
    for (const wire::KeyPair& k : {wire::generate_keypair(), test_key(1)}) {
      testing::Impostor h(ports[2], 0, k, 2, test_key(2).public_key);
      accepted += h.acked() && !h.proven() ? 0 : 1;
      refused += h.hung_up(2000) ? 1 : 0;
    }
    done = true;
  });
  REQUIRE(run_until(
      io, [&] { return done.load(); }, 8000));
  attacker.join();
  CHECK(accepted == 0);
  CHECK(refused == 2);
  CHECK(nodes[2]->stats().handshake_failures >= 2);
  // The real link from agent 0 was never replaced: still open, one up and no down on agent 2.
  CHECK(nodes[2]->peer_open(0));
  CHECK(rec[2].downs.empty());
  REQUIRE(nodes[0]->send_peer(2, 3, request(42)) == Status::kOk);
  REQUIRE(run_until(
      io, [&] { return !rec[2].messages.empty(); }, 2000));
  CHECK(rec[2].messages.back().first == 0);
  CHECK(std::get<wire::Request>(rec[2].messages.back().second.message).request_id == 42);
  for (auto& n : nodes) n->shutdown();
  io.restart();
  io.run_for(std::chrono::milliseconds(200));
}
