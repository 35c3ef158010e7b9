// `couplet bench union SCENARIO`: for every (inheritor group, inherited group) pair that
// `inherits` allows, the union model's size (Algorithm 4) and, per candidate agent, the median
// time to build the union model from the two images and plan the inheritance from its start, as
// a candidate does on a Warning (Sec. VI); plus the return plan from the inherited suffix.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "host/build/pipeline.h"
#include "host/build/product.h"
#include "host/cli/bench.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/measure.h"
#include "host/util/text.h"
#include "shared/image/reader.h"
#include "shared/model/union_model.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::cli {
namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// The candidate's storage, at the firmware's union capacities (one block on the host).
struct Candidate {
  model::UnionStore<> store;
  planner::PlannerStorage<model::kMaxUnionStates> work;
  planner::PlanBuffer<> plan;
  planner::PlanBuffer<> back;
};

int run_bench_union(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "repeat", po::value<int>()->default_value(0),
      "timed runs per agent (0: enough for about 0.1 s per agent, at least 20)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args("couplet bench union SCENARIO [--repeat N]",
                             "For every group pair that `inherits` allows, prints the union model "
                             "size and the median time for each candidate agent to build it and "
                             "plan the inheritance from its start (Algorithm 4).",
                             options, positional, args);
  if (!vm) return kExitOk;
  const std::string path = (*vm)["scenario"].as<std::string>();
  const int repeat_opt = (*vm)["repeat"].as<int>();
  if (repeat_opt < 0) throw UserError("--repeat must be ≥ 0");
  const auto s = scenario::load_scenario(path);
  const build::BuildResult models = build::build_models(s);
  std::vector<image::ImageView> images;
  for (std::size_t g = 0; g < models.groups.size(); ++g) {
    auto v = image::ImageView::from_bytes(models.groups[g].image);
    if (!v.ok())
      throw UserError(path + ": group '" + s.groups[g].name +
                      "': model image does not validate: " + to_string(v.status()));
    images.push_back(*v);
  }
  model::UnionOptions union_options;
  union_options.couple_weight = static_cast<float>(s.run.couple_weight + build::kCoupleEdgeCost);
  const double alpha = s.run.suffix_weight;

  struct Pair {
    std::size_t own;
    std::size_t inherited;
  };
  std::vector<Pair> pairs;
  for (std::size_t j = 0; j < s.groups.size(); ++j)
    for (const std::string& name : s.groups[j].inherits)
      for (std::size_t i = 0; i < s.groups.size(); ++i)
        if (s.groups[i].name == name) pairs.push_back({j, i});

  std::cout << "scenario " << s.name << ": " << s.workspace.regions.size() << " regions, "
            << s.agent_count() << " agents; union capacity " << model::kMaxUnionStates
            << " states, " << model::kMaxUnionEdges << " edges ("
            << (model::UnionStore<>::bytes() + 512) / 1024 << " KiB)\n";
  if (pairs.empty()) {
    std::cout << "no group may inherit another group's task (`inherits` is empty)\n";
    return kExitOk;
  }

  auto c = std::make_unique<Candidate>();
  const planner::PlannerWorkspace ws = c->work.workspace();
  std::vector<double> all_totals;
  bool any_failed = false;
  for (const Pair& p : pairs) {
    const auto& own_group = s.groups[p.own];
    std::cout << "\n" << own_group.name << " inherits " << s.groups[p.inherited].name << "\n";
    const Status built = c->store.build(images[p.own], images[p.inherited], union_options);
    const model::UnionStats st = c->store.stats();
    std::cout << "  union model: " << st.states << " states (" << st.own_states << " + "
              << st.inherited_states << "), " << st.edges << " edges (" << st.own_edges << " + "
              << st.inherited_edges << " + " << st.bridges() << " bridges: " << st.bridges_in
              << " in, " << st.bridges_out << " out, " << st.couple_bridges << " coupled), "
              << st.links << " bridge links, " << st.border_pairs_in << " + " << st.border_pairs_out
              << " bordered pairs\n";
    if (built != Status::kOk) {
      std::cout << "  cannot build: " << to_string(built) << "\n";
      any_failed = true;
      continue;
    }
    std::cout << "  " << pad("agent", 8) << pad("start", 9) << pad("bid", 10)
              << pad("prefix+suffix", 15) << pad("build", 11) << pad("plan", 11)
              << pad("build+plan", 13) << pad("return", 11) << "runs\n";
    for (std::size_t a = 0; a < own_group.agents.size(); ++a) {
      const std::uint32_t start = images[p.own].start_state(static_cast<std::uint32_t>(a));
      std::vector<double> build_us, plan_us, total_us, return_us;
      Result<model::UnionPlan> r = Status::kNotFound;
      int repeat = repeat_opt;
      for (int k = 0; repeat == 0 || k < repeat; ++k) {
        const auto t0 = Clock::now();
        const Status b = c->store.build(images[p.own], images[p.inherited], union_options);
        const auto t1 = Clock::now();
        r = model::plan_inheritance(c->store.model(), start, alpha, ws, c->plan);
        const auto t2 = Clock::now();
        if (b != Status::kOk || !r.ok()) break;
        const auto back = model::plan_return(c->store.model(), r->accepting, alpha, ws, c->back);
        const auto t3 = Clock::now();
        if (!back.ok()) break;
        build_us.push_back(micros(t0, t1));
        plan_us.push_back(micros(t1, t2));
        total_us.push_back(micros(t0, t2));
        return_us.push_back(micros(t2, t3));
        if (repeat == 0)  // calibrate on the first run
          repeat = std::clamp(static_cast<int>(1e5 / std::max(micros(t0, t3), 0.1)), 20, 20000);
      }
      const std::string start_region = s.workspace.regions[own_group.agents[a].start].id;
      std::cout << "  " << pad(own_group.agents[a].id, 8) << pad(start_region, 9);
      if (!r.ok() || total_us.empty()) {
        std::cout << "no inheritance plan: " << to_string(r.status()) << "\n";
        any_failed = true;
        continue;
      }
      const double total = median(total_us);
      all_totals.push_back(total);
      std::ostringstream lengths;
      lengths << c->plan.gamma() << "+" << c->plan.suffix_length();
      std::cout << pad(format_number(r->cost, 5), 10) << pad(lengths.str(), 15)
                << pad(format_number(median(build_us), 3) + " µs", 12)
                << pad(format_number(median(plan_us), 3) + " µs", 12)
                << pad(format_number(total, 3) + " µs", 14)
                << pad(format_number(median(return_us), 3) + " µs", 12) << total_us.size() << "\n";
    }
  }
  if (!all_totals.empty()) {
    std::cout << "\nbuild + inheritance plan per candidate: median "
              << format_number(median(all_totals), 3) << " µs, max "
              << format_number(*std::max_element(all_totals.begin(), all_totals.end()), 3)
              << " µs over " << all_totals.size() << " candidates (target: under 200 µs)\n";
  }
  return any_failed ? kExitInfeasible : kExitOk;
}

const bool bench_union_registered = register_benchmark(
    {"union", "union model size and inheritance planning time per candidate", &run_bench_union});

}  // namespace
}  // namespace couplet::cli
