#include "host/trace/write.h"

#include <type_traits>

namespace couplet::trace {
namespace {

using OrderedJson = nlohmann::ordered_json;

template <class T>
OrderedJson value_json(const T& v) {
  if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T> ||
                std::is_same_v<T, std::vector<std::string>> || std::is_same_v<T, Counts>) {
    return OrderedJson(v);
  } else {
    static_assert(TraceEnum<T>);
    return to_string(v);
  }
}

template <class S, class T>
void write_field(OrderedJson& j, const S& s, const Field<S, T>& f) {
  const T& v = s.*f.member;
  const std::string key(f.name);
  if constexpr (IsOptional<T>::value) {
    if (v)
      j[key] = value_json(*v);
    else if (f.presence == Presence::kNullable)
      j[key] = nullptr;
  } else {
    j[key] = value_json(v);
  }
}

}  // namespace

std::string_view event_name(const Body& body) {
  return std::visit([](const auto& b) { return std::decay_t<decltype(b)>::kName; }, body);
}

OrderedJson to_json(const Event& event) {
  OrderedJson j;
  j["tick"] = event.tick;
  j["t"] = event.t;
  j["agent"] = event.agent;
  j["event"] = event_name(event.body);
  std::visit(
      [&](const auto& b) {
        std::apply([&](const auto&... f) { (write_field(j, b, f), ...); },
                   std::decay_t<decltype(b)>::fields());
      },
      event.body);
  return j;
}

std::string to_line(const Event& event) {
  return to_json(event).dump();
}

void write_trace(std::ostream& out, const std::vector<Event>& events) {
  for (const auto& e : events) out << to_line(e) << '\n';
}

}  // namespace couplet::trace
