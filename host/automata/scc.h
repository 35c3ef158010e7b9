// Strongly connected components (Tarjan, iterative so that large automata and product graphs
// cannot exhaust the stack). Components are numbered in reverse topological order: every edge
// goes from a component to one with the same or a smaller number.
#pragma once

#include <cstdint>
#include <vector>

namespace couplet::automata {

struct SccResult {
  std::vector<std::uint32_t> component;  // per vertex; kUnreached for vertices not visited
  std::uint32_t count = 0;
  static constexpr std::uint32_t kUnreached = 0xffffffffu;
};

// Components of the vertices reachable from `roots`.
[[nodiscard]] SccResult strongly_connected(const std::vector<std::vector<std::uint32_t>>& succ,
                                           const std::vector<std::uint32_t>& roots);

}  // namespace couplet::automata
