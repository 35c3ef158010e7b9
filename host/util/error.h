// Host-side error kinds that end a command: each maps to one exit code (docs/design.md §6).
#pragma once

#include <stdexcept>
#include <string>

namespace couplet {

// Bad input or usage: the message names the file, JSON path or formula position. Exit code 2.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The input is well-formed but cannot be satisfied, or a run violated its specification. Exit 1.
struct Infeasible : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitInfeasible = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

}  // namespace couplet
