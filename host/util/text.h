// Small text helpers the host's messages and reports share.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace couplet {

[[nodiscard]] std::string join(const std::vector<std::string>& parts, std::string_view sep);
// Formats a double with up to `digits` decimals, trailing zeros removed ("1.5", "2").
[[nodiscard]] std::string format_number(double value, int digits = 3);

}  // namespace couplet
