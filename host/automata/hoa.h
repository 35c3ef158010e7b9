// HOA v1 (Hanoi Omega-Automata, the format Spot's autfilt reads): a writer for state-based
// Büchi automata, and a reader for Büchi and generalized Büchi automata with explicit labels and
// one initial state, marks on states or transitions; anything but one state-based set is
// degeneralized (degeneralize.h), so the reader always gives a state-based Büchi automaton.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "host/automata/buchi.h"

namespace couplet::automata {

// `name`, when not empty, goes into the name: header (typically the formula).
[[nodiscard]] std::string write_hoa(const Buchi& b, std::string_view name = {});

// The largest `States:` count read: the reader allocates per state before the body.
inline constexpr std::size_t kMaxHoaStates = std::size_t{1} << 20;

struct HoaPosition {
  int line = 0;
  int column = 0;  // 1-based, in bytes
};

struct HoaAutomaton {
  Buchi buchi;                     // props in AP: order
  std::vector<HoaPosition> ap_at;  // where each proposition is named in the AP: header
  // Per proposition: the first label where it occurs under an odd number of '!', if any.
  std::vector<std::optional<HoaPosition>> negated_at;
  int acceptance_sets = 0;     // as declared in Acceptance:
  bool degeneralized = false;  // true when the states are (state, level) pairs of the input
};

// Throws UserError "SOURCE:LINE:COLUMN: what was expected" ("HOA line L, column C: ..." when
// `source` is empty), also for acceptance other than (generalized) Büchi, all (t) or none (f),
// implicit labels, state labels, aliases, alternation, several initial states, more than 64
// propositions or acceptance sets, more than kMaxHoaStates states.
[[nodiscard]] HoaAutomaton read_hoa_automaton(std::string_view text, std::string_view source = {});
// read_hoa_automaton(text).buchi.
[[nodiscard]] Buchi read_hoa(std::string_view text);

}  // namespace couplet::automata
