// Small text helpers the host's messages and reports share.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace couplet {

[[nodiscard]] std::string join(const std::vector<std::string>& parts, std::string_view sep);
// Formats a double with up to `digits` decimals, trailing zeros removed ("1.5", "2").
[[nodiscard]] std::string format_number(double value, int digits = 3);
// A time in seconds with up to `digits` decimals and its unit: "1.5 s".
[[nodiscard]] std::string format_seconds(double seconds, int digits = 2);
// A name made of a prefix and a number: numbered("q", 3) is "q3".
[[nodiscard]] std::string numbered(std::string_view prefix, std::size_t n);
// `s` in single quotes for a message: control bytes as \xNN, cut after `max` bytes ("...").
[[nodiscard]] std::string quoted_excerpt(std::string_view s, std::size_t max);
// `s` padded with spaces to at least `width` bytes, for aligned columns.
[[nodiscard]] std::string pad(std::string s, std::size_t width);

}  // namespace couplet
