#include "firmware/core/senders.h"

#include <variant>

namespace couplet::firmware {
namespace {

using Verdict = std::optional<Forgery>;

Verdict refuse(ForgedReason reason, std::uint16_t claimed) {
  return Forgery{reason, claimed};
}

// One rule set per message type; `sender` is the link's authenticated agent (< agent_count, not
// this agent).
struct Rules {
  const TeamView& team;
  const Requester& requester;
  std::uint16_t sender;

  [[nodiscard]] std::uint8_t group_of(std::uint16_t a) const { return team.agent_group[a]; }
  // Whether `agent`'s group may run `task`'s task (the capacity ℵ of Algorithm 4).
  [[nodiscard]] bool may_run(std::uint16_t agent, std::uint16_t task) const {
    if (agent == task) return true;
    const std::uint8_t h = group_of(agent);
    return task < team.agent_count && h < team.groups.size() &&
           ((team.groups[h].inherits >> group_of(task)) & 1u) != 0;
  }

  Verdict operator()(const wire::Request& r) const {
    if (r.requester != sender) return refuse(ForgedReason::kSender, r.requester);
    return {};
  }

  // Bids go between the candidates of one proposition; the requester is none.
  Verdict operator()(const wire::Bid& b) const {
    if (b.bidder != sender) return refuse(ForgedReason::kSender, b.bidder);
    if (b.requester >= team.agent_count) return refuse(ForgedReason::kRequest, b.requester);
    if (b.requester == sender || !team.provides(sender, b.proposition))
      return refuse(ForgedReason::kRole, sender);
    const bool serving = (b.flags & wire::kBidAlreadyServing) != 0;
    if (serving ? b.cost != 0 : b.cost < kMinCost) return refuse(ForgedReason::kCost, sender);
    return {};
  }

  // A Reply comes from a helper of the proposition's providers, for a request this agent made.
  Verdict operator()(const wire::Reply& r) const {
    if (r.helper != sender) return refuse(ForgedReason::kSender, r.helper);
    if (r.requester != team.self) return refuse(ForgedReason::kRequest, r.requester);
    if (!team.provides(sender, r.proposition)) return refuse(ForgedReason::kRole, sender);
    const Outstanding& out = requester.outstanding();
    const bool unasked =
        out.active && out.id == r.request_id && ((out.chi >> r.proposition) & 1u) == 0;
    if (r.request_id >= requester.next_id() || unasked)
      return refuse(ForgedReason::kRequest, team.self);
    return {};
  }

  // A Confirm goes to the helpers it lists.
  Verdict operator()(const wire::Confirm& c) const {
    if (c.requester != sender) return refuse(ForgedReason::kSender, c.requester);
    for (std::uint16_t h : c.helpers)
      if (h == team.self) return {};
    return refuse(ForgedReason::kRequest, team.self);
  }

  // Heartbeats stay within a group, from an agent running its own task or one it may inherit.
  Verdict operator()(const wire::Heartbeat& h) const {
    if (group_of(sender) != group_of(team.self)) return refuse(ForgedReason::kRole, sender);
    if (!may_run(sender, h.task)) return refuse(ForgedReason::kRole, h.task);
    return {};
  }

  // A break is reported by the broken agent, a crash by a member of the crashed agent's group.
  Verdict operator()(const wire::Warning& w) const {
    if (w.reporter != sender) return refuse(ForgedReason::kSender, w.reporter);
    const std::uint16_t failed = w.failed_agent;
    if (failed >= team.agent_count) return refuse(ForgedReason::kReporter, failed);
    const bool allowed = w.kind == wire::FailureKind::kBreak
                             ? failed == sender
                             : failed != sender && group_of(failed) == group_of(sender);
    if (!allowed) return refuse(ForgedReason::kReporter, failed);
    return {};
  }

  Verdict operator()(const wire::Inherit& b) const {
    if (b.inheritor != sender) return refuse(ForgedReason::kSender, b.inheritor);
    if (b.cost < kMinCost) return refuse(ForgedReason::kCost, sender);
    return {};
  }

  Verdict operator()(const wire::Return& r) const {
    if (r.agent != sender) return refuse(ForgedReason::kSender, r.agent);
    return {};
  }
};

}  // namespace

std::optional<Forgery> forgery(const TeamView& team, const Requester& requester,
                               const Incoming& in) {
  if (in.sender >= team.agent_count || in.sender == team.self)
    return refuse(ForgedReason::kSender, in.sender);
  return std::visit(Rules{team, requester, in.sender}, in.message);
}

wire::MessageType type_of(const PeerMessage& message) {
  return std::visit([](const auto& m) { return std::remove_cvref_t<decltype(m)>::kType; }, message);
}

}  // namespace couplet::firmware
