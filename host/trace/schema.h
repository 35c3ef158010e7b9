// How an event struct describes its JSON fields, once, for the reader, the writer and the format
// document's test: a field is a name, a member and whether it may be null or absent. Value kinds
// are strings, booleans, integers, numbers, string lists, counts by name and the trace's enums.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "shared/core/status.h"
#include "shared/wire/run_stats.h"
#include "shared/wire/trace_kinds.h"

namespace couplet::trace {

// Counts by name (a message type, a drop reason): a JSON object of integers.
using Counts = std::map<std::string, std::uint64_t>;

enum class Presence {
  kRequired,  // always there, never null
  kNullable,  // always there, null when unknown (the member is a std::optional)
  kOptional,  // left out when unknown (the member is a std::optional)
};

template <class S, class T>
struct Field {
  std::string_view name;
  T S::*member;
  Presence presence = Presence::kRequired;
};

template <class S, class T>
constexpr Field<S, T> required(std::string_view name, T S::*member) {
  return {name, member, Presence::kRequired};
}
template <class S, class T>
constexpr Field<S, std::optional<T>> nullable(std::string_view name, std::optional<T> S::*member) {
  return {name, member, Presence::kNullable};
}
template <class S, class T>
constexpr Field<S, std::optional<T>> optional(std::string_view name, std::optional<T> S::*member) {
  return {name, member, Presence::kOptional};
}

// A mode as trace.jsonl spells it: the agents' modes (wire::AgentMode, same numbers) and the
// host's "crashed", which a `crash` line leaves as the next `mode` event's `previous`.
enum class Mode : std::uint8_t {
  kNormal = 0,
  kRequesting = 1,
  kLocked = 2,
  kBroken = 3,
  kInheriting = 4,
  kCrashed = 5,
};
[[nodiscard]] const char* to_string(Mode mode);

// Why a peer link changed (`peer_up`, `peer_lost`).
enum class PeerReason : std::uint8_t { kConnected = 0, kClosed = 1 };
[[nodiscard]] const char* to_string(PeerReason reason);

// The enums a field may hold: their name in the format document and how many values they have
// (numbered from 0; to_string gives each one's JSON spelling).
template <class E>
struct EnumTraits;
template <>
struct EnumTraits<Mode> {
  static constexpr std::string_view kName = "Mode";
  static constexpr std::size_t kCount = 6;
};
template <>
struct EnumTraits<PeerReason> {
  static constexpr std::string_view kName = "PeerReason";
  static constexpr std::size_t kCount = 2;
};
template <>
struct EnumTraits<wire::WaitReason> {
  static constexpr std::string_view kName = "WaitReason";
  static constexpr std::size_t kCount = 3;
};
template <>
struct EnumTraits<wire::FailureKind> {
  static constexpr std::string_view kName = "FailureKind";
  static constexpr std::size_t kCount = 2;
};
template <>
struct EnumTraits<wire::UnlockReason> {
  static constexpr std::string_view kName = "UnlockReason";
  static constexpr std::size_t kCount = 3;
};
template <>
struct EnumTraits<wire::ReturnRole> {
  static constexpr std::string_view kName = "ReturnRole";
  static constexpr std::size_t kCount = 2;
};
template <>
struct EnumTraits<wire::DropReason> {
  static constexpr std::string_view kName = "DropReason";
  static constexpr std::size_t kCount = static_cast<std::size_t>(wire::DropReason::kCount);
};
template <>
struct EnumTraits<wire::LossKind> {
  static constexpr std::string_view kName = "LossKind";
  static constexpr std::size_t kCount = static_cast<std::size_t>(wire::LossKind::kCount);
};

template <>
struct EnumTraits<wire::FaultSite> {
  static constexpr std::string_view kName = "FaultSite";
  static constexpr std::size_t kCount = static_cast<std::size_t>(wire::FaultSite::kCount);
};
template <>
struct EnumTraits<wire::ForgedReason> {
  static constexpr std::string_view kName = "ForgedReason";
  static constexpr std::size_t kCount = static_cast<std::size_t>(wire::ForgedReason::kCount);
};
template <>
struct EnumTraits<Status> {
  static constexpr std::string_view kName = "Status";
  static constexpr std::size_t kCount = static_cast<std::size_t>(Status::kInternal) + 1;
};

template <class E>
concept TraceEnum = std::is_enum_v<E> && requires {
  EnumTraits<E>::kCount;
};

// The value whose JSON spelling is `name`, if any.
template <TraceEnum E>
[[nodiscard]] std::optional<E> enum_from_string(std::string_view name) {
  for (std::size_t v = 0; v < EnumTraits<E>::kCount; ++v) {
    const E e = static_cast<E>(v);
    if (name == to_string(e)) return e;
  }
  return std::nullopt;
}

// Every JSON spelling of E, in numeric order.
template <TraceEnum E>
[[nodiscard]] std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (std::size_t v = 0; v < EnumTraits<E>::kCount; ++v)
    out.emplace_back(to_string(static_cast<E>(v)));
  return out;
}

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// A field's JSON type as the format document writes it: "string", "integer", "number",
// "boolean", "string[]", "counts" or an enum's name.
template <class T>
[[nodiscard]] std::string value_type_name() {
  if constexpr (IsOptional<T>::value) {
    return value_type_name<typename T::value_type>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else if constexpr (std::is_same_v<T, bool>) {
    return "boolean";
  } else if constexpr (std::is_integral_v<T>) {
    return "integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "number";
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return "string[]";
  } else if constexpr (std::is_same_v<T, Counts>) {
    return "counts";
  } else {
    static_assert(TraceEnum<T>, "a trace field holds a value kind the schema knows");
    return std::string(EnumTraits<T>::kName);
  }
}

// The whole type cell: e.g. "integer", "string or null", "integer, optional".
template <class S, class T>
[[nodiscard]] std::string type_cell(const Field<S, T>& f) {
  std::string s = value_type_name<T>();
  if (f.presence == Presence::kNullable) s += " or null";
  if (f.presence == Presence::kOptional) s += ", optional";
  return s;
}

}  // namespace couplet::trace
