#include "host/trace/describe.h"

#include <tuple>
#include <utility>
#include <variant>

#include "host/trace/events.h"

namespace couplet::trace {
namespace {

template <class S, class T>
FieldInfo info(const Field<S, T>& f) {
  return {std::string(f.name), value_type_name<T>(), f.presence, type_cell(f)};
}

template <class S>
EventInfo event_info() {
  EventInfo e{std::string(S::kName), {}};
  std::apply([&](const auto&... f) { (e.fields.push_back(info(f)), ...); }, S::fields());
  return e;
}

template <std::size_t... I>
std::vector<EventInfo> all_events(std::index_sequence<I...>) {
  return {event_info<std::variant_alternative_t<I, Body>>()...};
}

template <class E>
EnumInfo enum_info() {
  return {std::string(EnumTraits<E>::kName), enum_names<E>()};
}

// The common fields, described like an event's.
struct Common {
  std::uint32_t tick = 0;
  double t = 0.0;
  std::string agent;
  std::string event;
  static constexpr auto fields() {
    return std::tuple{required("tick", &Common::tick), required("t", &Common::t),
                      required("agent", &Common::agent), required("event", &Common::event)};
  }
};

}  // namespace

std::vector<FieldInfo> common_fields() {
  std::vector<FieldInfo> out;
  std::apply([&](const auto&... f) { (out.push_back(info(f)), ...); }, Common::fields());
  return out;
}

std::vector<EventInfo> events() {
  return all_events(std::make_index_sequence<std::variant_size_v<Body>>{});
}

std::vector<EnumInfo> enums() {
  return {enum_info<Mode>(),
          enum_info<wire::WaitReason>(),
          enum_info<wire::UnlockReason>(),
          enum_info<wire::FailureKind>(),
          enum_info<wire::ReturnRole>(),
          enum_info<PeerReason>(),
          enum_info<wire::DropReason>(),
          enum_info<wire::FaultSite>(),
          enum_info<Status>(),
          enum_info<wire::ForgedReason>(),
          enum_info<wire::LossKind>()};
}

}  // namespace couplet::trace
