// Büchi automata as JSON: {"props", "initial", "states": [{"accepting", "edges": [{"target",
// "guard" (text), "cubes": [{"pos": [names], "neg": [names]}]}]}]}.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "host/automata/buchi.h"

namespace couplet::automata {

[[nodiscard]] nlohmann::json to_json(const Buchi& b, std::string_view formula = {});

}  // namespace couplet::automata
