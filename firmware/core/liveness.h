// Liveness (docs/design.md §3.10): what this agent knows of every agent — failed or not, whose task
// it runs, when it was last heard — and the heartbeats within its group that tell a crash.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>

#include "firmware/core/team.h"
#include "shared/wire/messages.h"

namespace couplet::firmware {

struct PeerInfo {  // what this agent knows of every agent (itself included)
  bool failed = false;
  bool crashed = false;  // failed by a crash (a broken agent still listens)
  std::uint32_t failure_id = 0;
  std::uint16_t task = 0;        // whose task it runs
  std::uint32_t last_heard = 0;  // tick of its last message
  std::uint32_t last_state = 0;  // from its last Heartbeat
  RegionId last_region = 0;
  std::uint8_t last_group = 0;
  bool heard = false;
};

// Members of a group silent past the bound, and who reports them.
struct Silent {
  std::bitset<kMaxAgents> agents;
  std::uint16_t reporter = kNoAgent;  // the lowest-id live member still heard, or kNoAgent
};

class Liveness {
 public:
  // Every agent live on its own task, nobody heard yet; one heartbeat per kHeartbeatSeconds.
  void reset(double tick_seconds);

  [[nodiscard]] PeerInfo& peer(std::uint16_t a) { return peers_[a]; }
  [[nodiscard]] const PeerInfo& peer(std::uint16_t a) const { return peers_[a]; }
  [[nodiscard]] std::uint32_t period() const { return period_; }
  // A message from `sender` stamped `tick`.
  void heard(std::uint16_t sender, std::uint32_t tick);
  // Nothing goes to an agent known to have crashed until it says it is back.
  [[nodiscard]] bool unreachable(std::uint16_t a) const {
    return a < kMaxAgents && peers_[a].crashed;
  }
  // Live and on its own task (a candidate for elections).
  [[nodiscard]] bool live_own(std::uint16_t agent) const {
    return agent < kMaxAgents && !peers_[agent].failed && peers_[agent].task == agent;
  }
  // Who runs `owner`'s task (kNoAgent when nobody live does).
  [[nodiscard]] std::uint16_t runner_of(std::uint16_t owner, std::uint16_t agent_count) const;
  // A lost link: `peer` counts as silent from one more heartbeat period on.
  void link_lost(std::uint16_t peer, std::uint32_t tick);
  // Whether this tick sends the heartbeats (and notes that it does).
  [[nodiscard]] bool heartbeat_due(std::uint32_t tick);
  // A Heartbeat from `sender`; a restarted agent learns from it who is away or broken.
  void on_heartbeat(std::uint16_t sender, const wire::Heartbeat& h, bool restarted,
                    std::uint16_t agent_count);
  // The members of `team.self`'s group silent for kHeartbeatMisses periods at `tick`.
  [[nodiscard]] Silent silent(const TeamView& team, std::uint32_t tick) const;

 private:
  std::array<PeerInfo, kMaxAgents> peers_{};
  std::uint32_t last_heartbeat_tick_ = 0;
  bool heartbeat_sent_ = false;
  std::uint32_t period_ = 1;  // ticks
};

}  // namespace couplet::firmware
