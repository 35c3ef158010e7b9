// A run directory as the report reads it (docs/trace-format.md): the scenario as run, the trace,
// and verify.json / summary.json when present. Every problem is a UserError naming the file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/scenario/scenario.h"
#include "host/trace/events.h"

namespace couplet::report {

struct RunData {
  std::string dir;
  scenario::Scenario scenario;
  std::vector<trace::Event> trace;        // trace.jsonl, in file order
  std::optional<nlohmann::json> verify;   // verify.json
  std::optional<nlohmann::json> summary;  // summary.json
};

// Reads RUNDIR/scenario.json and RUNDIR/trace.jsonl (both required; the trace through
// host/trace, which refuses any line that is not an event of the format) and the optional files.
// Then checks what the format cannot: check_events.
[[nodiscard]] RunData load_run(const std::string& rundir);

// Every event's time >= 0 and not before its agent's previous one, its agent one of the
// scenario's, its `region` and `to` regions of the workspace (`where` names the trace).
void check_events(const scenario::Scenario& scenario, const std::vector<trace::Event>& events,
                  const std::string& where);

}  // namespace couplet::report
