// The keys a record of a scenario or map file may hold, shared by the JSON and YAML readers.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "host/util/text.h"

namespace couplet::scenario {

struct KeySet {
  std::initializer_list<const char*> required;
  std::initializer_list<const char*> optional;

  [[nodiscard]] bool has(const std::string& key) const {
    for (const char* k : required)
      if (key == k) return true;
    for (const char* k : optional)
      if (key == k) return true;
    return false;
  }
  // "a, b, c": the required keys, then the optional ones.
  [[nodiscard]] std::string listed() const {
    std::vector<std::string> keys(required.begin(), required.end());
    keys.insert(keys.end(), optional.begin(), optional.end());
    return join(keys, ", ");
  }
};

}  // namespace couplet::scenario
