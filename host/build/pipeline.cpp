#include "host/build/pipeline.h"

#include <algorithm>
#include <chrono>

#include "host/build/task.h"
#include "host/image/image_writer.h"
#include "host/util/measure.h"

namespace couplet::build {
namespace {

// A helper must know where it can provide a proposition its own task never mentions (a belt
// agent's switch `o`): add every deployment proposition that labels a region of the partial
// workspace to the image's local propositions. Büchi guards keep their bits, since the new ones
// come after the task's.
void add_provided_labels(const scenario::Scenario& s, const std::vector<std::string>& global_props,
                         image::ModelData& m) {
  for (auto& region : m.regions) {
    for (const std::string& label : s.workspace.regions[region.global_id].labels) {
      auto g = std::lower_bound(global_props.begin(), global_props.end(), label);
      if (g == global_props.end() || *g != label) continue;
      auto it = std::find(m.props.begin(), m.props.end(), label);
      std::size_t bit = static_cast<std::size_t>(it - m.props.begin());
      if (it == m.props.end()) {
        m.props.push_back(label);
        m.prop_global.push_back(static_cast<std::uint8_t>(g - global_props.begin()));
      }
      if ((m.remote >> bit) & 1u) continue;  // cannot happen: it labels this region
      region.labels |= PropSet{1} << bit;
    }
  }
}

}  // namespace

std::uint64_t provider_groups(const scenario::Scenario& s, const std::string& prop) {
  std::uint64_t mask = 0;
  for (std::size_t g = 0; g < s.groups.size() && g < 64; ++g)
    for (scenario::RegionId r : s.groups[g].regions) {
      const auto& labels = s.workspace.regions[r].labels;
      if (std::find(labels.begin(), labels.end(), prop) != labels.end()) {
        mask |= std::uint64_t{1} << g;
        break;
      }
    }
  return mask;
}

BuildResult build_models(const scenario::Scenario& s, bool images) {
  BuildResult out;
  out.propositions = classify_propositions(s);
  out.groups.resize(s.groups.size());
  std::vector<automata::Buchi> nbas;
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    const auto t0 = std::chrono::steady_clock::now();
    out.groups[g].nba = task_automaton(s.groups[g]);
    out.groups[g].translate_seconds = seconds_since(t0);
    nbas.push_back(out.groups[g].nba);
  }
  out.global_props = global_propositions(nbas);
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    GroupBuild& gb = out.groups[g];
    const auto t0 = std::chrono::steady_clock::now();
    gb.fts = build_fts(s, g, gb.nba.props);
    gb.product = build_product(gb.fts, gb.nba);
    if (!images) {
      gb.product_seconds = seconds_since(t0);
      continue;
    }
    gb.data = to_model_data(s, g, gb.nba, gb.product, out.global_props);
    gb.data.workspace_regions = static_cast<std::uint32_t>(s.workspace.regions.size());
    add_provided_labels(s, out.global_props, gb.data);
    gb.image = image::write_image(gb.data);
    gb.product_seconds = seconds_since(t0);
  }
  return out;
}

}  // namespace couplet::build
