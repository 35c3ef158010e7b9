// Strict parsing of JSON config text: syntax errors as file:line:column, duplicate keys refused
// with their JSON path, and a nesting limit checked before the parser runs, so no input can make
// later (recursive) code run out of stack.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace couplet::scenario {

inline constexpr std::size_t kMaxJsonDepth = 64;
inline constexpr std::size_t kMaxJsonValues = std::size_t{1} << 22;

// Throws UserError: "file:3:17: JSON syntax error: …", "file: /groups/0/speed: duplicate key …".
[[nodiscard]] nlohmann::json parse_json_text(const std::string& text,
                                             const std::string& path_for_messages);

// JSON pointer (RFC 6901) helpers: `child("/groups", 1)` is "/groups/1".
[[nodiscard]] std::string json_child(const std::string& pointer, std::string_view key);
[[nodiscard]] std::string json_child(const std::string& pointer, std::size_t index);

}  // namespace couplet::scenario
