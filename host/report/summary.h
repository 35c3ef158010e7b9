// The report's numbers: per-agent deliveries (accepting visits), waiting and locked time,
// requests and messages, and the verification verdict with its violations — read from
// verify.json when the run directory has one, otherwise computed from the trace.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "host/report/run_data.h"
#include "host/verify/verifier.h"

namespace couplet::report {

struct Summary {
  verify::Report verification;
  bool from_file = false;                    // verify.json, rather than computed here
  std::map<std::string, std::string> exits;  // agent → exit status (summary.json)
  std::string clock;                         // summary.json: lockstep | realtime
  std::optional<double> wall_seconds;
  std::optional<long long> ticks;
};

// UserError naming verify.json or summary.json when a field has the wrong type.
[[nodiscard]] Summary summarize(const RunData& run);

}  // namespace couplet::report
