// The Gantt chart of agent states as SVG (the paper's Fig. 3): one row per agent, time on x, a
// coloured segment per state, at the start of each replying/locked segment the requester it
// serves and of each requesting segment the helpers that replied; failures, repairs,
// inheritance and returns marked; a thin red tie from helper to requester at each Reply.
#pragma once

#include <string>

#include "host/report/timeline.h"
#include "host/scenario/scenario.h"

namespace couplet::report {

struct GanttOptions {
  bool standalone = true;  // an .svg file (XML header, namespace)
  // For the HTML page: the cursor it moves, and bars, ties and marks as one path per agent and
  // kind (the page's script writes their tooltips) rather than an element with a title each.
  bool replay = false;
  double px_per_second = 0.0;  // 0 = chosen from the duration
};

// Pixels per second that keep short sections readable yet a long run within a few screens.
[[nodiscard]] double gantt_scale(double duration);

[[nodiscard]] std::string gantt_svg(const scenario::Scenario& scenario, const Timeline& timeline,
                                    const GanttOptions& options);

}  // namespace couplet::report
