// The format as data, from the event structs themselves: every event with its fields and their
// types, and every enum with its values. docs/trace-format.md is tested against this.
#pragma once

#include <string>
#include <vector>

#include "host/trace/schema.h"

namespace couplet::trace {

struct FieldInfo {
  std::string name;
  std::string type;  // the value's type: "string", "integer", ..., or an enum's name
  Presence presence = Presence::kRequired;
  std::string cell;  // as the document writes it, e.g. "integer or null"
};

struct EventInfo {
  std::string name;               // the JSON `event`
  std::vector<FieldInfo> fields;  // in the order they are written, after the common ones
};

struct EnumInfo {
  std::string name;
  std::vector<std::string> values;  // JSON spellings, by number
};

// The fields every line starts with: tick, t, agent, event.
[[nodiscard]] std::vector<FieldInfo> common_fields();
// Every event, in the order of Body's alternatives.
[[nodiscard]] std::vector<EventInfo> events();
[[nodiscard]] std::vector<EnumInfo> enums();

}  // namespace couplet::trace
