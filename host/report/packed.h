// The replay's data, packed once for the page's script: every leg, state change, failure mark and
// request–reply engagement of the run as flat integer arrays (times in whole quanta, legs chained
// from the previous arrival), so a report grows by a few bytes per trace event and the map's
// markers, paths and links are drawn by the script from it. docs/report.md describes the format.
#pragma once

#include <nlohmann/json.hpp>

#include "host/report/timeline.h"
#include "host/scenario/scenario.h"

namespace couplet::report {

// The time quantum of the packed data: the tick when every time of the timeline is a whole
// number of ticks (lockstep runs), else a millisecond.
[[nodiscard]] double time_quantum(const Timeline& timeline);

[[nodiscard]] nlohmann::json replay_data(const scenario::Scenario& scenario,
                                         const Timeline& timeline);

}  // namespace couplet::report
