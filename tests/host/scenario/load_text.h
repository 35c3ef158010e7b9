// Loading scenario text in-process against tests/data/scenario, for the map readers' tests.
#pragma once

#include <string>

#include "host/scenario/loader.h"
#include "host/util/error.h"

namespace couplet::scenario::testing {

inline std::string data_dir() {
  return std::string(COUPLET_SOURCE_DIR) + "/tests/data/scenario";
}

inline Scenario load_text(const std::string& text) {
  return load_scenario_from_string(text, "t.json", data_dir());
}

// The message of the UserError loading `text` throws ("" when it loads).
inline std::string error_of(const std::string& text) {
  try {
    (void)load_text(text);
  } catch (const couplet::UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace couplet::scenario::testing
