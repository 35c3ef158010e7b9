#include "host/report/style.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace couplet::report {

std::string group_color(const scenario::Scenario& s, std::size_t g) {
  static constexpr std::array<const char*, 8> kPalette = {
      "#d62728", "#2ca02c", "#e6b800", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#5c7cfa"};
  if (g < s.groups.size() && !s.groups[g].color.empty()) return s.groups[g].color;
  return kPalette[g % kPalette.size()];
}

std::string state_color(const scenario::Scenario& s, std::size_t g, AgentState state) {
  switch (state) {
    case AgentState::kNormal:
      return group_color(s, g);
    case AgentState::kRequesting:
      return kRequestingColor;
    case AgentState::kLocked:
      return kLockedColor;
    case AgentState::kBroken:
      return kBrokenColor;
    case AgentState::kInheriting:
      return kInheritingColor;
    case AgentState::kCrashed:
      return kCrashedColor;
  }
  return group_color(s, g);
}

const char* mark_color(std::string_view kind) {
  if (kind == "break" || kind == "warning") return kBrokenColor;
  if (kind == "crash") return kCrashedColor;
  if (kind == "repair") return kRepairColor;
  return kInheritingColor;
}

const char* state_label(AgentState state) {
  switch (state) {
    case AgentState::kNormal:
      return "normal (group colour)";
    case AgentState::kRequesting:
      return "requesting";
    case AgentState::kLocked:
      return "replying / locked";
    case AgentState::kBroken:
      return "broken";
    case AgentState::kInheriting:
      return "inheriting";
    case AgentState::kCrashed:
      return "crashed";
  }
  return "";
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "0";
  double r = std::round(v * 1000.0) / 1000.0;
  if (r == 0.0) r = 0.0;  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", r);
  std::string s(buf);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

}  // namespace couplet::report
