// The bounds of the failure contract: within the bound B, a requester gets its replies
// (waits_forever), a helper is released when every requester it serves is down
// (locked_forever), and a failed agent's task is inherited or repaired (task_unheld).
#pragma once

#include "host/scenario/scenario.h"
#include "host/verify/replay.h"
#include "host/verify/report.h"

namespace couplet::verify {

// `bound`: B in seconds. A task nobody may inherit is a note in the report, not a violation.
void check_bounds(const scenario::Scenario& scenario, double bound, Replay& replay, Report& report);

}  // namespace couplet::verify
