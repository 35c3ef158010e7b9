// Graphviz DOT pictures of Büchi automata: accepting states doubly circled, the initial state
// marked by an arrow from nowhere, edges labelled with their guards.
#pragma once

#include <string>
#include <string_view>

#include "host/automata/buchi.h"

namespace couplet::automata {

[[nodiscard]] std::string write_dot(const Buchi& b, std::string_view title = {});

}  // namespace couplet::automata
