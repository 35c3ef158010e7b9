// Run verification (docs/design.md §3.11): replays a run's trace against the scenario and checks
// that every agent's executed sequence of product states is a run of its *true* product (no
// couple-edges) on the actual global labels, independent of what the agents claim. With failures
// (docs/design.md §3.10) a run is split into segments by model switches and restarts, each checked
// in its model's product; violations are attributed to injected failures or to the protocol, and
// the progress of every task is counted across whoever ran it.
//
// The passes, in order: replay.h (stays, segments, locks, holds), labels.h (the global label),
// product.h (start, step, bridge, guard), bounds.h (waits_forever, locked_forever, task_unheld);
// report_io.h writes and reads what they found.
#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"
#include "host/trace/events.h"
#include "host/verify/report.h"
#include "host/verify/report_io.h"

namespace couplet::verify {

struct Options {
  // The bound B of waits_forever, locked_forever and task_unheld (seconds); default: 2·T_u.
  std::optional<double> bound;
};

// `automata[g]` is the NBA of group g's task (the same translation the agents' images hold);
// `events` are trace.jsonl's lines in order (host/trace). Throws UserError on a scenario it
// cannot check (automata missing, more than 64 propositions, a bound that is no time).
[[nodiscard]] Report verify_trace(const scenario::Scenario& scenario,
                                  const std::vector<automata::Buchi>& automata,
                                  const std::vector<trace::Event>& events,
                                  const Options& options = {});
// The same on the lines as JSON objects, each read through host/trace first: a line that is no
// event of the format throws trace::TraceError naming it (1-based).
[[nodiscard]] Report verify_trace(const scenario::Scenario& scenario,
                                  const std::vector<automata::Buchi>& automata,
                                  const std::vector<nlohmann::json>& events,
                                  const Options& options = {});

}  // namespace couplet::verify
