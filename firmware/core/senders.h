// Senders bound to links (docs/failures.md, "Refused messages"): the network shell names the
// authenticated peer of every Incoming. A peer message whose agent fields name someone else, or
// that claims what the protocol never lets that agent claim, is refused before any role sees it.
#pragma once

#include <cstdint>
#include <optional>

#include "firmware/core/requester.h"
#include "firmware/core/team.h"
#include "shared/wire/messages.h"
#include "shared/wire/trace_kinds.h"

namespace couplet::firmware {

using wire::ForgedReason;

struct Forgery {
  ForgedReason reason = ForgedReason::kSender;
  std::uint16_t claimed = 0;  // the agent the message names (the sender, for a lie about itself)
};

// No honest cost is below this. A Bid is Eq. 1, |T_arrive − T_e| + β·(cost(R+) − cost(R−)), where
// R− is the plan's own walk to the target R+ leads to: a piece of a cheapest lasso, so never
// dearer than R+. An Inherit bid is a union plan's cost plus the rest of the current edge, sums
// of non-negative weights. Either is negative only by rounding.
inline constexpr std::int32_t kMinCost = -wire::kCostScale;

// The first rule `in` breaks (docs/failures.md lists them per message type), or nothing.
// `requester` is this agent's own request: a Reply must be for one it made.
[[nodiscard]] std::optional<Forgery> forgery(const TeamView& team, const Requester& requester,
                                             const Incoming& in);

[[nodiscard]] wire::MessageType type_of(const PeerMessage& message);

}  // namespace couplet::firmware
