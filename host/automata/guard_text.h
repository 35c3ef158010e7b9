// Guards as readable text over proposition names ("g & !b | r", "1" for true), for DOT, JSON and
// messages.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "shared/logic/guard.h"

namespace couplet::automata {

[[nodiscard]] std::string guard_text(std::span<const Cube> guard,
                                     const std::vector<std::string>& props);

}  // namespace couplet::automata
