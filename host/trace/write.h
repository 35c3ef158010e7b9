// Writes typed events as trace.jsonl lines: the common fields (tick, t, agent, event), then the
// event's own in the order its struct lists them; a null field is written as null, an absent
// optional one left out.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/trace/events.h"

namespace couplet::trace {

[[nodiscard]] nlohmann::ordered_json to_json(const Event& event);
// The line as written (no newline).
[[nodiscard]] std::string to_line(const Event& event);
// One line per event.
void write_trace(std::ostream& out, const std::vector<Event>& events);

}  // namespace couplet::trace
