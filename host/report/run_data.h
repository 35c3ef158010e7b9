// A run directory as the report reads it (docs/trace-format.md): the scenario as run, the trace,
// and verify.json / summary.json when present. Every problem is a UserError naming the file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/scenario/scenario.h"

namespace couplet::report {

struct RunData {
  std::string dir;
  scenario::Scenario scenario;
  std::vector<nlohmann::json> events;     // trace.jsonl, one object per line, in file order
  std::optional<nlohmann::json> verify;   // verify.json
  std::optional<nlohmann::json> summary;  // summary.json
};

// Reads RUNDIR/scenario.json and RUNDIR/trace.jsonl (both required) and the optional files.
// Checks what the report relies on: every line an object with a numeric `t` >= 0 and a string
// `event`; an `agent` (when given) of the scenario; a `region`/`to` (when given) of its workspace.
[[nodiscard]] RunData load_run(const std::string& rundir);

// The same checks on events already in memory (`where` names the trace in messages).
void check_events(const scenario::Scenario& scenario, const std::vector<nlohmann::json>& events,
                  const std::string& where);

}  // namespace couplet::report
