#include "firmware/core/liveness.h"

#include <cmath>

namespace couplet::firmware {

void Liveness::reset(double tick_seconds) {
  for (std::uint16_t a = 0; a < kMaxAgents; ++a) {
    peers_[a] = PeerInfo{};
    peers_[a].task = a;
  }
  heartbeat_sent_ = false;
  last_heartbeat_tick_ = 0;
  const double period = std::round(kHeartbeatSeconds / tick_seconds);
  period_ = period < 1.0 ? 1u : static_cast<std::uint32_t>(period);
}

void Liveness::heard(std::uint16_t sender, std::uint32_t tick) {
  if (sender >= kMaxAgents) return;
  PeerInfo& p = peers_[sender];
  if (!p.heard || tick > p.last_heard) p.last_heard = tick;
  p.heard = true;
}

std::uint16_t Liveness::runner_of(std::uint16_t owner, std::uint16_t agent_count) const {
  for (std::uint16_t a = 0; a < agent_count; ++a)
    if (!peers_[a].failed && peers_[a].task == owner) return a;
  return kNoAgent;
}

// A lost link shortens the bound to one more heartbeat period of silence (a link that drops and
// comes back is not a crash).
void Liveness::link_lost(std::uint16_t peer, std::uint32_t tick) {
  const std::uint32_t bound = kHeartbeatMisses * period_;
  const std::uint32_t soon = tick + period_ > bound ? tick + period_ - bound : 0;
  if (peers_[peer].last_heard > soon) peers_[peer].last_heard = soon;
}

bool Liveness::heartbeat_due(std::uint32_t tick) {
  if (heartbeat_sent_ && tick - last_heartbeat_tick_ < period_) return false;
  heartbeat_sent_ = true;
  last_heartbeat_tick_ = tick;
  return true;
}

void Liveness::on_heartbeat(std::uint16_t sender, const wire::Heartbeat& h, bool restarted,
                            std::uint16_t agent_count) {
  PeerInfo& p = peers_[sender];
  p.last_state = h.product_state;
  p.last_region = h.region;
  p.last_group = h.group;
  // A restarted agent learns from its group who is away on another task, or broken; the others
  // know it from the elections they took part in.
  if (restarted && !p.failed) {
    if (h.task < agent_count) p.task = h.task;
    if (h.mode == wire::Mode::kBroken) p.failed = true;
  }
}

Silent Liveness::silent(const TeamView& team, std::uint32_t tick) const {
  const std::uint32_t bound = kHeartbeatMisses * period_;
  const std::uint8_t g = team.agent_group[team.self];
  Silent out;
  for (std::uint16_t a = 0; a < team.agent_count; ++a) {
    if (a == team.self || team.agent_group[a] != g || peers_[a].failed) continue;
    const std::uint32_t heard = peers_[a].heard ? peers_[a].last_heard : 0;
    if (tick > heard + bound) out.agents.set(a);
  }
  if (out.agents.none()) return out;
  // The lowest-id live member of the group reports (every member computes the same one).
  for (std::uint16_t a = 0; a < team.agent_count && out.reporter == kNoAgent; ++a)
    if (team.agent_group[a] == g && !peers_[a].failed && !out.agents.test(a)) out.reporter = a;
  return out;
}

}  // namespace couplet::firmware
