// Formula families from the literature used to measure the translator: Holeček et al.'s
// Liberouter patterns, Pelánek's BEEM patterns, and the chain of nested X (the first two as
// published with Spot's genltl). Dwyer et al., Etessami-Holzmann and Somenzi-Bloem live in
// configs/bench/ltl-patterns.tsv with the reference translators' sizes.
#pragma once

#include <string>
#include <vector>

namespace couplet::ltl {

struct FormulaFamily {
  std::string name;
  std::vector<std::string> formulas;  // in the parser's syntax
};

[[nodiscard]] const FormulaFamily& hkrss_patterns();    // Holeček et al., 55 formulas
[[nodiscard]] const FormulaFamily& pelanek_patterns();  // Pelánek, 20 formulas
// G(!p0 | X(!p0 | X(… X !p0))) with `depth` X operators.
[[nodiscard]] std::string nested_x(int depth);
// nested_x(1) … nested_x(max_depth).
[[nodiscard]] FormulaFamily nested_x_family(int max_depth = 10);

}  // namespace couplet::ltl
