// The host's build pipeline (docs/design.md §2): for each group, the NBA of its task, its FTS,
// its product C_n with couple-edges (Algorithm 1) and its model image; shared by `couplet build`,
// `couplet plan`, `couplet deploy` and `couplet run`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/automata/buchi.h"
#include "host/build/fts.h"
#include "host/build/product.h"
#include "host/build/propositions.h"
#include "host/image/model_data.h"
#include "host/scenario/scenario.h"

namespace couplet::build {

struct GroupBuild {
  automata::Buchi nba;
  Fts fts;
  Product product;
  image::ModelData data;
  std::vector<std::uint8_t> image;
  double translate_seconds = 0.0;
  double product_seconds = 0.0;  // FTS, product and image
};

struct BuildResult {
  std::vector<std::string> global_props;  // the deployment's proposition table
  std::vector<TaskPropositions> propositions;
  std::vector<GroupBuild> groups;
};

// Throws UserError for a task that does not parse or classify, or a model over the firmware's
// capacities (naming the limit and the size needed).
// With `images` false only the automata, FTSs and products are built (no firmware capacity
// check): host-side planning and benchmarks on models larger than an agent holds.
[[nodiscard]] BuildResult build_models(const scenario::Scenario& scenario, bool images = true);

// Bit g set when group g's partial workspace has a region labelled `prop` (who can provide it).
[[nodiscard]] std::uint64_t provider_groups(const scenario::Scenario& scenario,
                                            const std::string& prop);

}  // namespace couplet::build
