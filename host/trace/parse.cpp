#include "host/trace/parse.h"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <type_traits>
#include <utility>

namespace couplet::trace {
namespace {

using Json = nlohmann::json;

// Names the line in errors.
struct Where {
  const std::string& file;
  std::size_t line;
};

[[noreturn]] void fail(const Where& w, const std::string& message) {
  throw TraceError(w.file, w.line, message);
}

template <class T>
std::string expected() {
  if constexpr (std::is_same_v<T, std::string>) {
    return "a string";
  } else if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_integral_v<T>) {
    return std::is_signed_v<T> ? "an integer" : "an integer >= 0";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "a number";
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return "a list of strings";
  } else if constexpr (std::is_same_v<T, Counts>) {
    return "an object of counts (integers >= 0)";
  } else {
    std::string s = "one of";
    for (const auto& n : enum_names<T>()) s += " \"" + n + "\"";
    return s;
  }
}

template <class T>
bool read_integer(const Json& v, T& out) {
  if (!v.is_number_integer()) return false;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return false;
    out = static_cast<T>(u);
    return true;
  }
  const auto s = v.get<std::int64_t>();
  if constexpr (std::is_unsigned_v<T>) {
    if (s < 0) return false;
    if (static_cast<std::uint64_t>(s) > static_cast<std::uint64_t>(std::numeric_limits<T>::max()))
      return false;
  } else {
    if (s < std::numeric_limits<T>::min() || s > std::numeric_limits<T>::max()) return false;
  }
  out = static_cast<T>(s);
  return true;
}

// False when `v` is not of T's JSON type (or out of its range).
template <class T>
bool read_value(const Json& v, T& out) {
  if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) return false;
    out = v.get<std::string>();
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) return false;
    out = v.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    return read_integer(v, out);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) return false;
    out = v.get<double>();
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    if (!v.is_array()) return false;
    out.clear();
    for (const auto& s : v) {
      if (!s.is_string()) return false;
      out.push_back(s.get<std::string>());
    }
  } else if constexpr (std::is_same_v<T, Counts>) {
    if (!v.is_object()) return false;
    out.clear();
    for (const auto& [k, n] : v.items())
      if (!read_integer(n, out[k])) return false;
  } else {
    if (!v.is_string()) return false;
    const auto e = enum_from_string<T>(v.get_ref<const std::string&>());
    if (!e) return false;
    out = *e;
  }
  return true;
}

std::string shown(const Json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

template <class T>
void read_checked(const Json& v, T& out, const Where& w, const std::string& path) {
  if (!read_value(v, out)) fail(w, path + ": expected " + expected<T>() + ", got " + shown(v));
}

template <class S, class T>
void read_field(const Json& obj, S& s, const Field<S, T>& f, const Where& w) {
  const std::string path = std::string(S::kName) + "/" + std::string(f.name);
  const auto it = obj.find(std::string(f.name));
  if (it == obj.end()) {
    if (f.presence == Presence::kOptional) return;
    fail(w, std::string(S::kName) + ": no \"" + std::string(f.name) + "\" field");
  }
  if constexpr (IsOptional<T>::value) {
    if (it->is_null()) {
      if (f.presence != Presence::kNullable) fail(w, path + ": expected a value, got null");
      (s.*f.member).reset();
      return;
    }
    typename T::value_type v{};
    read_checked(*it, v, w, path);
    s.*f.member = std::move(v);
  } else {
    read_checked(*it, s.*f.member, w, path);
  }
}

bool is_common(const std::string& key) {
  return key == "tick" || key == "t" || key == "agent" || key == "event";
}

template <class S>
Body parse_body(const Json& obj, const Where& w) {
  S s{};
  std::apply([&](const auto&... f) { (read_field(obj, s, f, w), ...); }, S::fields());
  for (const auto& item : obj.items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
    bool known = is_common(key);
    std::apply([&](const auto&... f) { ((known = known || f.name == key), ...); }, S::fields());
    if (!known) fail(w, std::string(S::kName) + ": unknown field \"" + key + "\"");
  }
  return s;
}

struct BodyParser {
  std::string_view name;
  Body (*parse)(const Json&, const Where&);
};

template <std::size_t... I>
constexpr std::array<BodyParser, sizeof...(I)> make_parsers(std::index_sequence<I...>) {
  return {BodyParser{std::variant_alternative_t<I, Body>::kName,
                     &parse_body<std::variant_alternative_t<I, Body>>}...};
}

constexpr auto kParsers = make_parsers(std::make_index_sequence<std::variant_size_v<Body>>{});

const Json& common_field(const Json& obj, const char* key, const Where& w) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(w, std::string("no \"") + key + "\" field");
  return *it;
}

}  // namespace

TraceError::TraceError(const std::string& where, std::size_t line_number,
                       const std::string& message)
    : UserError(where + ":" + std::to_string(line_number) + ": " + message), line(line_number) {}

Event parse_event(const Json& value, std::size_t line, const std::string& where) {
  const Where w{where, line};
  if (!value.is_object()) fail(w, "expected a JSON object (one event per line)");
  Event e;
  read_checked(common_field(value, "tick", w), e.tick, w, "tick");
  read_checked(common_field(value, "t", w), e.t, w, "t");
  if (!std::isfinite(e.t)) fail(w, "t: expected a finite number of seconds");
  read_checked(common_field(value, "agent", w), e.agent, w, "agent");
  std::string name;
  read_checked(common_field(value, "event", w), name, w, "event");
  for (const auto& p : kParsers)
    if (p.name == name) {
      e.body = p.parse(value, w);
      return e;
    }
  fail(w, "unknown event \"" + name + "\"");
}

Event parse_line(std::string_view text, std::size_t line, const std::string& where) {
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::exception& err) {  // syntax, or a number out of range (5e1441)
    throw TraceError(where, line, std::string("not valid JSON (") + err.what() + ")");
  }
  return parse_event(value, line, where);
}

std::vector<Event> parse_trace(std::istream& in, const std::string& where) {
  std::vector<Event> events;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos)
      throw TraceError(where, line, "an empty line (expected one event per line)");
    events.push_back(parse_line(text, line, where));
  }
  return events;
}

std::vector<Event> read_trace(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot be read");
  return parse_trace(in, path);
}

Journal parse_journal(std::istream& in, const std::string& where) {
  Journal j;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (in.eof()) {  // no newline after it: cut short
      j.torn = true;
      break;
    }
    if (text.find_first_not_of(" \t\r") == std::string::npos)
      throw TraceError(where, line, "an empty line (expected one event per line)");
    j.events.push_back(parse_line(text, line, where));
  }
  return j;
}

Journal read_journal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot be read");
  return parse_journal(in, path);
}

}  // namespace couplet::trace
