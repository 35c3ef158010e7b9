#include "host/automata/scc.h"

#include <algorithm>

namespace couplet::automata {

SccResult strongly_connected(const std::vector<std::vector<std::uint32_t>>& succ,
                             const std::vector<std::uint32_t>& roots) {
  constexpr std::uint32_t kNone = SccResult::kUnreached;
  const std::size_t n = succ.size();
  SccResult r;
  r.component.assign(n, kNone);
  std::vector<std::uint32_t> index(n, kNone), low(n, 0);
  std::vector<std::uint32_t> stack;
  std::vector<bool> on_stack(n, false);
  struct Frame {
    std::uint32_t v;
    std::size_t next;
  };
  std::vector<Frame> calls;
  std::uint32_t counter = 0;
  for (std::uint32_t root : roots) {
    if (index[root] != kNone) continue;
    calls.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!calls.empty()) {
      Frame& f = calls.back();
      const std::uint32_t v = f.v;
      if (f.next < succ[v].size()) {
        const std::uint32_t w = succ[v][f.next++];
        if (index[w] == kNone) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          calls.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          r.component[w] = r.count;
        } while (w != v);
        ++r.count;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back().v] = std::min(low[calls.back().v], low[v]);
    }
  }
  return r;
}

}  // namespace couplet::automata
