// `couplet bench plan SCENARIO`: per group the product build time, and per agent the median time
// to synthesize its initial plan (lasso search) from the loaded model, as the agent does at boot.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include "host/build/plan.h"
#include "host/cli/bench.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/measure.h"
#include "host/util/text.h"
#include "shared/image/reader.h"
#include "shared/model/model_store.h"
#include "shared/planner/lasso.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::cli {
namespace {

// The agent's own path: image → static model store → lasso (firmware capacities).
struct FirmwarePath {
  model::ModelStore<> store;
  planner::PlannerStorage<kMaxProductStates> work;
  planner::PlanBuffer<> plan;
};

int run_bench_plan(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "repeat", po::value<int>()->default_value(0),
      "plans per agent (0: enough for about 0.2 s per agent, at least 20)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args("couplet bench plan SCENARIO [--repeat N]",
                             "Times the initial plan synthesis of every agent (median over "
                             "repeated runs) and each group's product build.",
                             options, positional, args);
  if (!vm) return kExitOk;
  const auto s = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  const int repeat_opt = (*vm)["repeat"].as<int>();
  if (repeat_opt < 0) throw UserError("--repeat must be ≥ 0");

  // Product build per group, median of a few full pipeline runs.
  std::vector<std::vector<double>> build_ms(s.groups.size());
  build::BuildResult models;
  // Models too large for an agent are still planned on the host (no image).
  bool images = true;
  try {
    (void)build::build_models(s);
  } catch (const UserError& e) {
    std::cout << "note: " << e.what() << "; timing the host planner only\n";
    images = false;
  }
  {
    Progress progress("product builds", 5);
    for (int k = 0; k < 5; ++k) {
      models = build::build_models(s, images);
      for (std::size_t g = 0; g < s.groups.size(); ++g)
        build_ms[g].push_back(
            (models.groups[g].translate_seconds + models.groups[g].product_seconds) * 1e3);
      progress.step();
    }
  }
  std::cout << "scenario " << s.name << ": " << s.workspace.regions.size() << " regions, "
            << s.agent_count() << " agents\n\n";
  std::cout << "group          product states  edges   build median (translate+product+image)\n";
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    std::string name = s.groups[g].name;
    name.resize(std::max<std::size_t>(name.size(), 14), ' ');
    std::cout << name << " " << models.groups[g].product.state_count() << "\t\t"
              << models.groups[g].product.edge_count() << "\t"
              << format_number(median(build_ms[g]), 3) << " ms\n";
  }

  auto fw = std::make_unique<FirmwarePath>();
  build::HostPlanner host;
  std::vector<double> all_agents, all_host, all_exhaustive;
  bool any_image = false;
  std::cout << "\nagent          from image (firmware path)   host planner      host, exhaustive "
               "cycle searches\n";
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    const auto& gb = models.groups[g];
    bool have_image = !gb.image.empty();
    if (have_image) {
      auto view = image::ImageView::from_bytes(gb.image);
      have_image = view.ok() && fw->store.load(*view, static_cast<std::uint8_t>(g)) == Status::kOk;
    }
    host.load(gb.product);
    for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
      const std::uint32_t start = gb.product.starts[a];
      // Calibrate the repeat count on the host path.
      int repeat = repeat_opt;
      if (repeat == 0) {
        const auto p = host.plan(start, s.run.suffix_weight);
        repeat = std::clamp(static_cast<int>(0.2 / std::max(p.seconds, 1e-7)), 20, 20000);
      }
      // The exhaustive search is the slow one: at most about 0.2 s of it per agent.
      const auto slow = host.plan(start, s.run.suffix_weight, /*exhaustive=*/true);
      const int slow_repeat =
          std::clamp(static_cast<int>(0.2 / std::max(slow.seconds, 1e-7)), 5, repeat);
      std::vector<double> fw_us, host_us, exhaustive_us;
      for (int k = 0; k < repeat; ++k) {
        if (have_image) {
          const auto v = fw->store.view();
          const auto t0 = std::chrono::steady_clock::now();
          const Status st =
              planner::plan_lasso(v.graph, {start, v.accepting_states, s.run.suffix_weight},
                                  fw->work.workspace(), fw->plan);
          const auto t1 = std::chrono::steady_clock::now();
          if (st != Status::kOk) have_image = false;
          fw_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        }
        host_us.push_back(host.plan(start, s.run.suffix_weight).seconds * 1e6);
        if (k < slow_repeat)
          exhaustive_us.push_back(
              host.plan(start, s.run.suffix_weight, /*exhaustive=*/true).seconds * 1e6);
      }
      const auto fast = host.plan(start, s.run.suffix_weight);
      if (fast.found != slow.found || fast.prefix_cost != slow.prefix_cost ||
          fast.suffix_cost != slow.suffix_cost || fast.states != slow.states)
        throw UserError("agent " + s.groups[g].agents[a].id +
                        ": the bounded and the exhaustive lasso search disagree");
      std::string name = s.groups[g].agents[a].id;
      name.resize(std::max<std::size_t>(name.size(), 14), ' ');
      any_image = any_image || have_image;
      all_agents.push_back(have_image ? median(fw_us) : median(host_us));
      all_host.push_back(median(host_us));
      all_exhaustive.push_back(median(exhaustive_us));
      std::cout << name << " "
                << (have_image ? format_number(median(fw_us), 2) + " µs"
                               : std::string("n/a (no image)"))
                << "\t\t\t" << format_number(median(host_us), 2) << " µs\t  "
                << format_number(median(exhaustive_us), 2) << " µs\t    " << fast.cycle_searches
                << " / " << slow.cycle_searches << "  (" << repeat << " runs)\n";
    }
  }
  if (all_agents.empty()) {
    std::cout << "\nno agents\n";
    return kExitOk;
  }
  std::cout << "\nmedian per agent: " << format_number(median(all_agents), 2) << " µs"
            << (any_image ? "" : " (host planner: no agent holds these models)") << "\n";
  std::cout << "host planner, median per agent: " << format_number(median(all_host), 2)
            << " µs (worst "
            << format_number(*std::max_element(all_host.begin(), all_host.end()), 2)
            << " µs); exhaustive cycle search: " << format_number(median(all_exhaustive), 2)
            << " µs (worst "
            << format_number(*std::max_element(all_exhaustive.begin(), all_exhaustive.end()), 2)
            << " µs)\n";
  return kExitOk;
}

const bool bench_plan_registered = register_benchmark(
    {"plan", "initial plan synthesis per agent and product build per group", &run_bench_plan});

}  // namespace
}  // namespace couplet::cli
