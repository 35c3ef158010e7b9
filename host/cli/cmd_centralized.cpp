// `couplet centralized SCENARIO [--max-states N] [--json]`: the paper's centralized baseline, the
// joint product of all agents' models under true global labels, searched for an optimal joint
// lasso of `plan`'s kind (docs/design.md §3.12). It prints the joint state count first and
// refuses products above --max-states.
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/build/centralized.h"
#include "host/build/fts.h"
#include "host/build/plan.h"
#include "host/cli/command.h"
#include "host/util/error.h"

#include "host/build/task.h"
#include "host/scenario/loader.h"

namespace couplet::cli {

namespace {

constexpr const char* kUsage = "couplet centralized SCENARIO [--max-states N] [--json]";

std::uint64_t parse_count(const std::string& text) {
  bool digits = !text.empty() && text.size() <= 20;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  if (digits) {
    try {
      return std::stoull(text);
    } catch (const std::out_of_range&) {
    }
  }
  throw UserError("--max-states: expected a whole number of states (at most 2^64 - 1), got '" +
                  text + "'");
}

int run_centralized(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>(), "scenario file (JSON)")(
      "max-states", po::value<std::string>()->default_value("10000000"),
      "refuse when the joint product has more states than this")(
      "json", "print the result as one JSON object");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(kUsage,
                             "Builds the joint product of every agent's FTS and Büchi automaton "
                             "with the true global labels (no couple-edges) and searches it for an "
                             "optimal joint lasso: a prefix to a joint state where some agent is "
                             "accepting and a cycle back to it on which every agent is accepting, "
                             "minimising cost(prefix) + α·cost(cycle); for one agent, exactly "
                             "`couplet plan`'s objective. The baseline the decentralized planner "
                             "is compared against. Exit 1 when no joint lasso exists.",
                             options, positional, args);
  if (!vm) return kExitOk;
  if (!vm->count("scenario"))
    throw UserError(std::string("missing SCENARIO (usage: ") + kUsage + ")");
  build::CentralizedLimits limits;
  limits.max_states = parse_count((*vm)["max-states"].as<std::string>());
  const bool as_json = vm->count("json") > 0;

  const scenario::Scenario sc = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  for (const std::string& w : sc.warnings) std::cerr << "warning: " << w << "\n";
  std::vector<automata::Buchi> per_group;
  for (std::size_t g = 0; g < sc.groups.size(); ++g) {
    try {
      per_group.push_back(build::task_automaton(sc.groups[g]));
    } catch (const UserError& e) {
      throw UserError(sc.path + ": /groups/" + std::to_string(g) + "/task: " + e.what());
    }
  }

  // Every task's propositions must label some region before any figure is printed.
  for (std::size_t g = 0; g < sc.groups.size(); ++g)
    (void)build::build_fts(sc, g, per_group[g].props);

  const build::BigCount count = build::joint_state_count(sc, per_group);
  if (!as_json) {
    std::cout << "joint states: " << count.decimal << " ("
              << (count.magnitude() >= 6 ? "≈ " + count.approx() + ", " : std::string())
              << "order of magnitude 10^" << count.magnitude() << ", " << sc.agent_count()
              << " agents)" << std::endl;
  }
  if (count.exceeds(limits.max_states))
    throw UserError(sc.path + ": " + build::too_many_states_message(count, limits.max_states));
  const build::CentralizedResult result = build::solve_centralized(sc, per_group, limits);
  // Beside it, the decentralized initial plans (Lemma 2: they exist whenever a joint plan does).
  const auto models = build::build_models(sc, /*images=*/false);
  const auto plans = build::plan_agents(sc, models);
  double decentralized = 0.0;
  bool all_found = true;
  for (const auto& p : plans) {
    all_found = all_found && p.found;
    decentralized += p.prefix_cost + sc.run.suffix_weight * p.suffix_cost;
  }
  if (as_json) {
    auto j = build::to_json(result);
    nlohmann::json d = nlohmann::json::array();
    for (const auto& p : plans)
      d.push_back({{"agent", p.agent},
                   {"found", p.found},
                   {"prefix_cost", p.prefix_cost},
                   {"suffix_cost", p.suffix_cost},
                   {"couple_edges", p.couple_edges}});
    j["decentralized"] = {{"all_found", all_found}, {"cost", decentralized}, {"agents", d}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << build::format_text(result);
    std::cout << "decentralized initial plans: " << (all_found ? "all agents have one" : "MISSING")
              << ", summed cost " << decentralized
              << " (couple-edges assumed served; helpers' detours not included)\n";
  }
  if (!result.found)
    throw Infeasible(sc.path +
                     ": no joint lasso: no reachable joint cycle lets every agent visit an "
                     "accepting state of its task");
  return kExitOk;
}

const bool centralized_registered = register_command(
    {"centralized", "search the joint product of all agents (the centralized baseline)",
     &run_centralized});

}  // namespace

}  // namespace couplet::cli
