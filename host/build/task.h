// A group's task automaton: translated from its LTL, or the one its HOA file holds (already
// degeneralized by the loader).
#pragma once

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"

namespace couplet::build {

[[nodiscard]] automata::Buchi task_automaton(const scenario::Group& g);

}  // namespace couplet::build
