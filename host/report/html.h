// The run report as one self-contained HTML page: map with motion paths and an animated replay
// (time slider, play/pause, request–reply links), the Gantt chart with a moving column, the
// summary tables and the verdict. Inline SVG, CSS and plain JavaScript: nothing is fetched.
#pragma once

#include <string>

#include "host/report/run_data.h"
#include "host/report/summary.h"
#include "host/report/timeline.h"

namespace couplet::report {

[[nodiscard]] std::string report_html(const RunData& run, const Timeline& timeline,
                                      const Summary& summary);

}  // namespace couplet::report
