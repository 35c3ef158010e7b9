// HOA v1 (Hanoi Omega-Automata, the format Spot's autfilt reads): a writer for state-based
// Büchi automata and a reader for the same subset (explicit labels, one initial state, Buchi or
// all-accepting acceptance with state-based marks), used to check that the output round-trips.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "host/automata/buchi.h"

namespace couplet::automata {

// `name`, when not empty, goes into the name: header (typically the formula).
[[nodiscard]] std::string write_hoa(const Buchi& b, std::string_view name = {});

// The largest `States:` count read: the reader allocates per state before the body.
inline constexpr std::size_t kMaxHoaStates = std::size_t{1} << 20;

// Throws UserError naming the line and what was expected (also for more than one AP: header,
// more than 64 propositions or more than kMaxHoaStates states).
[[nodiscard]] Buchi read_hoa(std::string_view text);

}  // namespace couplet::automata
