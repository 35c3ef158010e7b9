// The report's visual vocabulary, shared by the map, the Gantt chart and the HTML page: one
// colour per agent state (normal = the group's colour, as the paper's figures do), group
// colours, and the small text helpers SVG and HTML writing needs.
#pragma once

#include <string>
#include <string_view>

#include "host/report/timeline.h"
#include "host/scenario/scenario.h"

namespace couplet::report {

// Fixed state colours; kNormal has none of its own (the group colour is used).
inline constexpr const char* kRequestingColor = "#1f6fd1";  // blue, as in Figs. 1–3
inline constexpr const char* kLockedColor = "#1b1b1b";      // black: replying / locked helper
inline constexpr const char* kBrokenColor = "#ff7f0e";
inline constexpr const char* kInheritingColor = "#9b4dca";
inline constexpr const char* kCrashedColor = "#7a7a7a";
inline constexpr const char* kRepairColor = "#2ca02c";
inline constexpr const char* kLinkColor = "#e0201b";  // request–reply links (Fig. 1b's red lines)
// The font family of every SVG text.
inline constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";

// The display colour of group g: its own `color` when set, otherwise from a fixed palette that
// avoids the state colours.
[[nodiscard]] std::string group_color(const scenario::Scenario& scenario, std::size_t g);
// The colour of `state` for an agent of group g.
[[nodiscard]] std::string state_color(const scenario::Scenario& scenario, std::size_t g,
                                      AgentState state);
// The colour of a failure mark of `kind` (a Mark's kind): break, crash, repair, warning, and the
// inheritance family (inherit, model, return).
[[nodiscard]] const char* mark_color(std::string_view kind);
// Every kind a Mark may have, in the order legends and filters list them.
inline constexpr const char* kMarkKinds[] = {"break",   "crash", "repair", "warning",
                                             "inherit", "model", "return"};
// Human name of a state for legends ("replying / locked").
[[nodiscard]] const char* state_label(AgentState state);

// Escapes text for XML/HTML element content and attribute values.
[[nodiscard]] std::string xml_escape(std::string_view text);
// A coordinate or length for SVG: at most 3 decimals, no trailing zeros, no "-0".
[[nodiscard]] std::string num(double value);

}  // namespace couplet::report
