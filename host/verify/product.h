// The product checks: each agent's segments against their true products (no couple-edges) on the
// global label: where a segment starts, each step (a workspace edge and an automaton transition),
// each bridge into another model, and each transition's guard over the whole stay it covers.
#pragma once

#include <cstddef>
#include <vector>

#include "host/scenario/scenario.h"
#include "host/verify/labels.h"
#include "host/verify/replay.h"
#include "host/verify/report.h"

namespace couplet::verify {

// An accepting state reached at t by `runner` while running `task`'s owner's model.
struct Visit {
  double t;
  std::size_t runner;
  std::size_t task;
};

struct ProductInput {
  const scenario::Scenario& scenario;
  const Propositions& props;
  const GlobalLabel& label;
  double bound;  // how long before a violation a serving helper's failure still explains it
};

// Checks every agent's run; counts transitions and accepting visits into the report's agents and
// returns the visits in the order found.
[[nodiscard]] std::vector<Visit> check_products(const ProductInput& in, Replay& replay,
                                                Report& report);

}  // namespace couplet::verify
