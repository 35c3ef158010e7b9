#include "host/trace/schema.h"

namespace couplet::trace {

static_assert(static_cast<int>(Mode::kInheriting) ==
                  static_cast<int>(wire::AgentMode::kInheriting) &&
              static_cast<int>(Mode::kCrashed) == static_cast<int>(wire::AgentMode::kCount));

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::kNormal:
    case Mode::kRequesting:
    case Mode::kLocked:
    case Mode::kBroken:
    case Mode::kInheriting:
      return wire::to_string(static_cast<wire::AgentMode>(mode));
    case Mode::kCrashed:
      return "crashed";
  }
  return "unknown";
}

const char* to_string(PeerReason reason) {
  switch (reason) {
    case PeerReason::kConnected:
      return "connected";
    case PeerReason::kClosed:
      return "closed";
  }
  return "unknown";
}

}  // namespace couplet::trace
