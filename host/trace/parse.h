// Reads trace.jsonl into typed events, validating every line once: an unknown event, an unknown,
// missing or null-where-not-allowed field, or a value of the wrong type is a TraceError naming the
// line. What a trace means (agents of the scenario, regions of its workspace) is the reader's
// business (report::check_events, the verifier).
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/trace/events.h"
#include "host/util/error.h"

namespace couplet::trace {

// A line that is not an event of the format; what() is "WHERE:LINE: message".
struct TraceError : UserError {
  TraceError(const std::string& where, std::size_t line_number, const std::string& message);
  std::size_t line;  // 1-based
};

// One line, already parsed as JSON (`line` and `where` only name it in errors).
[[nodiscard]] Event parse_event(const nlohmann::json& value, std::size_t line,
                                const std::string& where = "trace.jsonl");
// One line of text.
[[nodiscard]] Event parse_line(std::string_view text, std::size_t line,
                               const std::string& where = "trace.jsonl");
// Every line of `in` (one event per line; an empty line is an error too).
[[nodiscard]] std::vector<Event> parse_trace(std::istream& in,
                                             const std::string& where = "trace.jsonl");
// The file at `path`; UserError when it cannot be read.
[[nodiscard]] std::vector<Event> read_trace(const std::string& path);

// A trace as a journal a run may have left unfinished: its last line, when it does not end in a
// newline (a write cut short when the run was killed), is left out and `torn` set; every other
// line is read as by parse_trace.
struct Journal {
  std::vector<Event> events;
  bool torn = false;
};
[[nodiscard]] Journal parse_journal(std::istream& in, const std::string& where = "trace.jsonl");
[[nodiscard]] Journal read_journal(const std::string& path);

}  // namespace couplet::trace
