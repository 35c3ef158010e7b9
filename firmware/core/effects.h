// What one step of the agent core does to the world: the messages it sends, the trace events it
// records (one helper per event kind), its counters, and the first error it met. Every role
// writes here; the network shell (or a test) reads it after the step.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "firmware/core/liveness.h"
#include "firmware/core/motion.h"
#include "firmware/core/team.h"
#include "shared/core/fixed_vector.h"
#include "shared/core/status.h"
#include "shared/wire/messages.h"
#include "shared/wire/trace_kinds.h"

namespace couplet::firmware {

// Where a step's first error arose: the `site` of a fault trace (shared with the host).
using wire::FaultSite;

struct Fault {
  Status status = Status::kOk;
  FaultSite site = FaultSite::kNone;
  std::uint32_t time_ms = 0;
};

// The codes trace events carry in their value (shared with the host).
using wire::BootKind;
using wire::ReturnRole;
using wire::UnlockReason;
using wire::WaitReason;

class Effects {
 public:
  // Stamps traces with `self` and the position `motion` walks in `model` (both must outlive this),
  // and holds back messages for agents `liveness` knows crashed.
  void bind(std::uint16_t self, const Motion& motion, const ModelView& model,
            const Liveness& liveness);
  // A new step at `now` seconds: empty outbox and traces.
  void begin_step(double now);
  void clear_traces() { traces_.clear(); }
  void reset_stats() { stats_ = {}; }

  [[nodiscard]] std::span<const Outgoing> outbox() const { return outbox_.span(); }
  [[nodiscard]] std::span<const wire::Trace> traces() const { return traces_.span(); }
  [[nodiscard]] AgentStats& stats() { return stats_; }
  [[nodiscard]] const AgentStats& stats() const { return stats_; }
  [[nodiscard]] std::uint32_t errors() const { return errors_; }
  // Since boot: messages a full outbox refused, trace events a full step's traces refused.
  [[nodiscard]] std::uint32_t lost_messages() const { return lost_messages_; }
  [[nodiscard]] std::uint32_t lost_traces() const { return lost_traces_; }
  // The first error since boot, if any.
  [[nodiscard]] const std::optional<Fault>& fault() const { return fault_; }

  // Nothing goes to an agent known to have crashed until it says it is back: whether a frame to
  // a dead link is refused or lost depends on when the OS notices, not on the protocol.
  void send(std::uint16_t to, const PeerMessage& m);
  // A Reply for (requester, id, prop), counted and traced; a repeat (the same helper elected
  // again for a re-sent request) is not traced again.
  enum class Repeat : bool { kNo, kYes };
  void send_reply(std::uint16_t requester, std::uint32_t id, std::uint8_t prop, Repeat repeat);
  // Records a failed Status: the first one is kept with its site and traced (replacing the last
  // trace of the step when the step's traces are full).
  void fail(Status s, FaultSite site);

  // One helper per trace event kind.
  void trace_boot(BootKind kind, std::uint8_t group);
  void trace_plan(const planner::Plan& plan);
  void trace_arrive(bool accepting);
  void trace_accept();
  void trace_depart(RegionId region, std::optional<planner::StateId> next);
  void trace_request(bool resend, std::uint32_t id, PropSet chi, std::uint32_t te_ms);
  void trace_bid(std::uint16_t requester, std::uint32_t id, std::uint8_t prop, std::int32_t cost);
  void trace_elected(std::uint16_t requester, std::uint32_t id, std::uint8_t prop,
                     std::int32_t cost);
  void trace_reply_received(std::uint16_t helper, std::uint32_t id, std::uint8_t prop);
  void trace_wait_begin(WaitReason reason);
  void trace_wait_end();
  void trace_confirm_sent(std::uint32_t id, PropSet chi);
  void trace_confirm_received(std::uint16_t requester, std::uint32_t id, PropSet props);
  void trace_unlock();
  void trace_unlock_failed(std::uint16_t requester);
  void trace_warning_sent(std::uint16_t failed, std::uint32_t failure, wire::FailureKind kind);
  void trace_warning_received(std::uint16_t failed, std::uint32_t failure, wire::FailureKind kind);
  void trace_inherit_bid(std::uint16_t failed, std::uint32_t failure, std::int32_t cost);
  void trace_inherit(std::uint16_t task, std::uint32_t failure, std::uint8_t group,
                     std::int32_t cost);
  void trace_model(std::uint16_t task, std::uint8_t group);
  void trace_return(std::uint16_t agent, std::uint32_t failure, ReturnRole role);
  void trace_break(std::uint32_t failure);
  void trace_repair(std::uint32_t failure);
  void trace_restart();
  void trace_mode(AgentMode mode);
  // A refused peer message from `sender` of type `type`, naming `claimed`; traced only for the
  // first kMaxForgedTraces of a step.
  void trace_forged(std::uint16_t sender, std::uint16_t claimed, wire::ForgedReason reason,
                    wire::MessageType type);

 private:
  [[nodiscard]] wire::Trace stamp(wire::TraceEvent ev) const;
  void record(const wire::Trace& t);
  void emit(wire::TraceEvent ev, std::optional<std::uint16_t> other,
            std::optional<std::uint32_t> request, PropSet props = 0, std::int32_t value = 0);

  std::uint16_t self_ = 0;
  const Motion* motion_ = nullptr;
  const ModelView* model_ = nullptr;
  const Liveness* liveness_ = nullptr;
  double now_ = 0.0;
  FixedVector<Outgoing, kMaxOutbox> outbox_;
  FixedVector<wire::Trace, kMaxTraces> traces_;
  std::size_t forged_traced_ = 0;  // this step's
  AgentStats stats_{};
  std::uint32_t errors_ = 0;
  std::uint32_t lost_messages_ = 0;
  std::uint32_t lost_traces_ = 0;
  std::optional<Fault> fault_;
};

}  // namespace couplet::firmware
