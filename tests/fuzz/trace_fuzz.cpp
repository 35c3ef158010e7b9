// libFuzzer harness for the trace reader (host/trace/parse): trace.jsonl text in, typed events
// out. A bad line must be a TraceError (a UserError for an unreadable stream); anything else
// thrown escapes and libFuzzer reports it. Every event the reader accepts must survive the
// writer: written as a line and read back, it is the same event, and it is written the same way.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "host/trace/events.h"
#include "host/trace/parse.h"
#include "host/trace/write.h"
#include "host/util/error.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::trace;
using couplet::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<Event> events;
  try {
    events = parse_trace(in, "fuzz.jsonl");
  } catch (const TraceError& e) {
    require(e.line >= 1);
    return 0;
  } catch (const UserError&) {
    return 0;
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string line = to_line(events[i]);
    const Event again = parse_line(line, i + 1, "rewritten");  // a TraceError here escapes
    require(again == events[i]);
    require(to_line(again) == line);
  }
  return 0;
}
