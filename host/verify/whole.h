// Whether a trace is a whole run, and what it lost (docs/trace-format.md, "The journal"): a trace
// that starts with its `run` line but has no `end` line is partial (the run was killed); one whose
// run ran no tick, or in which an agent never booted, is not verified. `loss` and `dropped` lines
// make the run degraded; each is reported beside the violations.
#pragma once

#include <vector>

#include "host/trace/events.h"
#include "host/verify/report.h"

namespace couplet::verify {

// Sets report.verdict, why, ok, degraded and losses; run after the other passes (it reads
// protocol_violations).
void check_whole(const std::vector<trace::Event>& events, Report& report);

}  // namespace couplet::verify
