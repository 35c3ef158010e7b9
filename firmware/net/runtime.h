// The agent's main loop around its collaboration core (docs/protocol.md): boot handshake
// with the host (TickDone(0) and the boot traces once the mesh is complete), the lockstep loop
// (act on Tick(t, n) once n peer messages stamped t-1 have arrived, in (sender, sequence)
// order; send the outbox stamped t, the traces, TickDone), the realtime loop (step on the own
// steady clock every tick/scale), host control (Break, Repair) and the final stats on Stop.
// Heartbeats and failure handling are the core's (they are peer messages like any other).
#pragma once

#include <array>
#include <cstdint>

#include "firmware/core/agent.h"
#include "firmware/net/node.h"
#include "shared/core/fixed_vector.h"
#include "shared/model/model_view.h"
#include "shared/wire/messages.h"
#include "shared/wire/run_stats.h"

namespace couplet::firmware::net {

inline constexpr std::size_t kMaxInbox = 4096;        // peer messages buffered between steps
inline constexpr std::uint32_t kMaxCatchUpSteps = 8;  // realtime: steps run back to back when late
// Frames stamped for a later step than the next may take at most this much of the inbox; the
// rest is kept for frames a step can consume (docs/protocol.md §8).
inline constexpr std::size_t kMaxEarlyInbox = kMaxInbox / 2;
// Realtime: a frame stamped more than this many ticks ahead of the own clock is dropped.
inline constexpr std::uint32_t kMaxAheadTicks = 4;
// Lockstep: the frames of the last two steps, kept (encoded, kRetainBytes in all) to be sent
// again when a link to their peer is replaced, so that the counts in TickDone stay true.
inline constexpr std::size_t kRetainBytes = 32 * 1024;
// An agent that has not completed its mesh and host link within this bound exits
// (kExitBootTimeout). `couplet run` passes its own boot timeout plus a margin instead.
inline constexpr std::int64_t kBootTimeoutMs = 30000;
inline constexpr std::int64_t kBootTimeoutPerAgentMs = 100;
// Realtime: after losing the host link the agent redials and keeps stepping for this long.
inline constexpr std::int64_t kHostGraceMs = 2000;

// Exit codes of couplet-agent.
inline constexpr int kExitStopped = 0;      // Stop from the host
inline constexpr int kExitBadImage = 2;     // refused at boot (record, image, start state)
inline constexpr int kExitHostLost = 3;     // the control link died during the run
inline constexpr int kExitNetwork = 4;      // cannot listen
inline constexpr int kExitCoreFault = 5;    // the agent core failed during the run (a fault trace)
inline constexpr int kExitBootTimeout = 6;  // no complete mesh and host link within the boot bound

enum class Phase : std::uint8_t { kBooting, kReady, kRunning, kStopping };

struct RuntimeStats {
  std::uint32_t steps = 0;
  std::uint64_t step_ns_total = 0;
  std::uint64_t step_ns_max = 0;
  std::uint32_t inbox_full = 0;
  std::uint32_t future_stamp = 0;  // stamped too far ahead, or no room left for early frames
  std::uint32_t duplicates = 0;    // lockstep: frames sent again on a new link that were in
  std::uint32_t stale = 0;         // a restarted agent: frames meant for its previous process
  std::uint32_t resent = 0;        // lockstep: frames sent again after a link was replaced
  std::uint32_t retain_full = 0;   // frames that could not be kept for sending again
  std::uint32_t ignored = 0;  // peer messages the core does not handle (Warning, ...) and strays
  std::uint64_t boot_allocations = 0;
  std::int64_t mesh_ms = 0;  // from start() to a complete mesh
};

class Runtime final : public NodeEvents {
 public:
  Runtime() = default;
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // `core` is booted on `model`; `tick_ms` is the deployment's tick. Starts the node (errors of
  // Node::start).
  [[nodiscard]] Status start(asio::io_context& io, Node& node, const NodeConfig& config,
                             AgentCore& core, const ModelView& model, std::uint32_t tick_ms,
                             bool restarted = false);

  // Replaces the boot bound (kBootTimeoutMs + kBootTimeoutPerAgentMs per agent); before start().
  void set_boot_timeout_ms(std::int64_t ms) { boot_timeout_ms_ = ms; }

  [[nodiscard]] int exit_code() const { return exit_code_; }
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] const RuntimeStats& stats() const { return stats_; }
  [[nodiscard]] std::uint32_t last_tick() const { return last_tick_; }
  [[nodiscard]] wire::ClockMode clock() const { return clock_; }

  void on_peer_message(std::uint16_t peer, const wire::Received& m) override;
  void on_host_message(const wire::Received& m) override;
  void on_link_up(std::uint16_t peer) override;
  void on_link_down(std::uint16_t peer) override;
  void on_wakeup() override;

 private:
  struct Arrivals {
    std::uint32_t tick = 0xFFFFFFFFu;
    std::uint32_t count = 0;
  };
  struct PendingLink {
    std::uint16_t peer = 0;
    bool up = false;
  };

  // Per (peer, stamp) frame counts of the last two stamps (slot: stamp % 2).
  struct StampCount {
    std::uint32_t stamp = 0xFFFFFFFFu;
    std::uint32_t count = 0;
  };
  using PeerCounts = std::array<std::array<StampCount, 2>, kMaxAgents>;

  void become_ready();
  // false when the frame stamped `stamp` from `peer` is to be dropped: too far ahead, no room
  // for early frames, or (lockstep) a copy sent again on a new link of one already here.
  [[nodiscard]] bool admit(std::uint16_t peer, std::uint32_t stamp, std::uint8_t type);
  void retain(std::uint16_t to, std::uint32_t stamp, const wire::Message& m);
  void resend_to(std::uint16_t peer);
  // Lockstep, before step `stamp` sends: keeps only the frames of the step before it.
  void forget_retained(std::uint32_t stamp);
  void on_host_link_lost();
  void try_step();
  void step(std::uint32_t tick, std::uint32_t stamp);
  // Puts the messages of this step (stamped before `before_tick`) at the front of inbox_ in
  // (sender, sequence) order and returns how many; the others follow in arrival order.
  [[nodiscard]] std::size_t collect_inbox(std::uint32_t before_tick);
  void drop_front(std::size_t n);
  void report_network_events(std::uint32_t stamp);
  // One kLoss trace per kind of loss (wire::LossKind) whose count moved in this step.
  void report_losses(std::uint32_t stamp);
  void send_trace(std::uint32_t stamp, wire::Trace t);
  [[nodiscard]] wire::Trace event_trace(wire::TraceEvent ev, std::uint32_t stamp) const;
  // Stop from the host: the final counters, then exit code 0.
  void finish();
  // The core failed (`st`, its first error): one log line, the final counters, then
  // kExitCoreFault. Its state may be inconsistent, so it takes no further step; the team sees
  // a crash and inherits its task.
  void halt(Status st);
  void stop(int exit_code);
  void send_stats(std::uint32_t stamp);
  [[nodiscard]] std::uint32_t arrived(std::uint32_t tick) const;
  void count_arrival(std::uint32_t tick);
  [[nodiscard]] std::array<std::uint32_t, static_cast<std::size_t>(wire::DropReason::kCount)>
  drop_totals() const;

  asio::io_context* io_ = nullptr;
  Node* node_ = nullptr;
  AgentCore* core_ = nullptr;
  ModelView model_{};
  std::uint16_t self_ = 0;
  std::uint16_t agent_count_ = 0;
  bool have_host_ = false;
  bool restarted_ = false;  // the core announces itself with its first step
  std::uint32_t tick_ms_ = 500;

  Phase phase_ = Phase::kBooting;
  int exit_code_ = kExitStopped;
  std::int64_t started_ms_ = 0;
  std::int64_t boot_timeout_ms_ = 0;  // 0: the default bound
  std::int64_t host_lost_ms_ = -1;    // realtime: when the host link went down, -1 while it is up
  wire::ClockMode clock_ = wire::ClockMode::kLockstep;

  // Lockstep.
  bool tick_pending_ = false;
  wire::Tick pending_{};
  std::array<Arrivals, 4> arrivals_{};
  std::uint32_t last_tick_ = 0;
  std::array<std::uint16_t, kMaxAgents> sent_to_{};
  std::array<std::uint32_t, 64> asked_{};  // peer frames the core sent, by type
  PeerCounts received_{};                  // frames from each peer by stamp
  PeerCounts skip_{};                      // of those, how many a new link's first frames repeat
  std::array<std::uint32_t, 64> duplicates_{};  // such copies, by type
  // Retained frames: (to u16, stamp u32, type u8, length u16, payload) back to back.
  std::array<std::uint8_t, kRetainBytes> retained_{};
  std::size_t retained_size_ = 0;

  // Realtime.
  std::int64_t origin_ms_ = 0;  // steady clock reading at simulated time 0
  double period_ms_ = 500.0;
  std::uint32_t next_step_ = 1;

  // Received peer messages and their frame sequence numbers (parallel arrays, so the front of
  // inbox_ can be handed to the core as it is, after an in-place sort).
  FixedVector<Incoming, kMaxInbox> inbox_;
  std::array<std::uint32_t, kMaxInbox> sequence_{};
  std::array<std::uint16_t, kMaxInbox> order_{};

  // Network events reported with the next step's traces.
  FixedVector<PendingLink, 2 * kMaxAgents> link_events_;
  std::array<std::uint32_t, static_cast<std::size_t>(wire::DropReason::kCount)> reported_drops_{};
  std::uint32_t reported_lost_messages_ = 0;
  std::uint32_t reported_lost_traces_ = 0;

  RuntimeStats stats_{};
};

}  // namespace couplet::firmware::net
