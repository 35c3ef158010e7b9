#include "host/util/text.h"

#include <cstdio>

namespace couplet {

std::string join(const std::vector<std::string>& parts, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += sep;
    out += parts[i];
  }
  return out;
}

std::string format_number(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string format_seconds(double seconds, int digits) {
  return format_number(seconds, digits) + " s";
}

std::string numbered(std::string_view prefix, std::size_t n) {
  // Appending: "q" + std::to_string(n) trips a GCC 12 -Wrestrict false positive.
  std::string s(prefix);
  s += std::to_string(n);
  return s;
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

}  // namespace couplet
