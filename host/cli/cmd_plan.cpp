// `couplet plan SCENARIO [--json] [--agent ID] [--dot]`: every agent's initial lasso plan
// (prefix ⊕ suffix with `req` marks, Sec. IV-B), computed by the same planner the agents run.
#include <iostream>

#include <nlohmann/json.hpp>

#include "host/build/plan.h"
#include "host/cli/command.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::cli {
namespace {

using json = nlohmann::ordered_json;

struct Names {
  const scenario::Scenario& s;
  const build::BuildResult& m;
  [[nodiscard]] std::string region(std::size_t g, std::uint32_t state) const {
    const auto& gb = m.groups[g];
    return s.workspace.regions[gb.fts.regions[gb.product.states[state].region]].id;
  }
  [[nodiscard]] std::uint32_t q(std::size_t g, std::uint32_t state) const {
    return m.groups[g].product.states[state].buchi;
  }
  [[nodiscard]] std::vector<std::string> req(std::size_t g, std::uint8_t r) const {
    std::vector<std::string> out;
    if (r == planner::kNoRequirement) return out;
    const auto& gb = m.groups[g];
    const PropSet set = gb.product.requirements[r];
    for (std::size_t b = 0; b < gb.nba.props.size(); ++b)
      if ((set >> b) & 1u) out.push_back(gb.nba.props[b]);
    return out;
  }
  [[nodiscard]] std::string step(std::size_t g, const build::AgentPlan& p, std::size_t i) const {
    std::string text = region(g, p.states[i]);
    const auto r = req(g, p.req[i]);
    if (!r.empty()) text += "[req " + join(r, ",") + "]";
    return text;
  }
};

json plan_json(const Names& n, const build::AgentPlan& p) {
  json j{{"agent", p.agent}, {"group", n.s.groups[p.group].name}, {"found", p.found}};
  if (!p.found) {
    j["why"] = p.why;
    return j;
  }
  json states = json::array();
  for (std::size_t i = 0; i < p.states.size(); ++i) {
    json st{{"state", p.states[i]},
            {"region", n.region(p.group, p.states[i])},
            {"q", n.q(p.group, p.states[i])}};
    const auto r = n.req(p.group, p.req[i]);
    if (!r.empty()) st["req"] = r;
    states.push_back(st);
  }
  j["plan"] = states;
  j["gamma"] = p.gamma;
  j["prefix"] = {{"length", p.gamma}, {"cost", p.prefix_cost}};
  j["suffix"] = {{"length", p.states.size() - p.gamma}, {"cost", p.suffix_cost}};
  j["total_cost"] = p.prefix_cost + n.s.run.suffix_weight * p.suffix_cost;
  j["couple_edges"] = p.couple_edges;
  j["plan_ms"] = p.seconds * 1e3;
  return j;
}

void print_dot(const Names& n, const std::vector<build::AgentPlan>& plans) {
  std::cout << "digraph plans {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
  for (const auto& p : plans) {
    if (!p.found) continue;
    std::cout << "  subgraph \"cluster_" << p.agent << "\" {\n    label=\"" << p.agent << " ("
              << n.s.groups[p.group].name << ")\";\n";
    for (std::size_t i = 0; i < p.states.size(); ++i) {
      std::cout << "    \"" << p.agent << "_" << i << "\" [label=\""
                << n.region(p.group, p.states[i]) << "\\nq" << n.q(p.group, p.states[i]) << "\""
                << (i == p.gamma ? ", peripheries=2" : "") << "];\n";
    }
    for (std::size_t i = 0; i < p.states.size(); ++i) {
      const std::size_t j = i + 1 < p.states.size() ? i + 1 : p.gamma;
      const auto r = n.req(p.group, p.req[i]);
      std::cout << "    \"" << p.agent << "_" << i << "\" -> \"" << p.agent << "_" << j
                << "\" [color=" << (i < p.gamma ? "blue" : "red");
      if (!r.empty()) std::cout << ", style=dashed, label=\"req " << join(r, ",") << "\"";
      std::cout << "];\n";
    }
    std::cout << "  }\n";
  }
  std::cout << "}\n";
}

int run_plan(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "agent", po::value<std::string>()->default_value(""), "plan only this agent")(
      "json", "print the plans as JSON")("dot", "print the plans as a Graphviz digraph");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(
      "couplet plan SCENARIO [--json] [--agent ID] [--dot]",
      "Builds every group's product model and prints each agent's initial plan: the prefix to an "
      "accepting state and the suffix cycle, minimising cost(prefix) + α·cost(suffix), as region "
      "names where [req ...] marks the source of a couple-edge. Exit 1 when some agent has no "
      "plan.",
      options, positional, args);
  if (!vm) return kExitOk;
  const auto s = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  // The host plans any model the loader accepts; only images are bound by the firmware.
  const auto models = build::build_models(s, /*images=*/false);
  const auto plans = build::plan_agents(s, models, (*vm)["agent"].as<std::string>());
  const Names n{s, models};
  bool all = true;
  for (const auto& p : plans) all = all && p.found;
  if (vm->count("dot")) {
    print_dot(n, plans);
  } else if (vm->count("json")) {
    json out = json::array();
    for (const auto& p : plans) out.push_back(plan_json(n, p));
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& p : plans) {
      std::cout << p.agent << " (" << s.groups[p.group].name << ")";
      if (!p.found) {
        std::cout << ": no plan: " << p.why << "\n";
        continue;
      }
      std::cout << ": prefix " << p.gamma << " states, cost " << format_number(p.prefix_cost, 2)
                << " m; suffix " << p.states.size() - p.gamma << " states, cost "
                << format_number(p.suffix_cost, 2) << " m; " << p.couple_edges
                << (p.couple_edges == 1 ? " couple-edge; " : " couple-edges; ")
                << format_number(p.seconds * 1e3, 3) << " ms\n";
      std::vector<std::string> prefix, suffix;
      for (std::size_t i = 0; i < p.states.size(); ++i)
        (i < p.gamma ? prefix : suffix).push_back(n.step(p.group, p, i));
      std::cout << "  prefix: " << (prefix.empty() ? "(starts accepting)" : join(prefix, " → "))
                << "\n  suffix: " << join(suffix, " → ") << " → (" << suffix.front() << ")\n";
    }
  }
  if (!all) {
    for (const auto& p : plans)
      if (!p.found)
        std::cerr << "couplet plan: agent " << p.agent << " has no plan: " << p.why << "\n";
    return kExitInfeasible;
  }
  return kExitOk;
}

const bool plan_registered =
    register_command({"plan", "print every agent's initial lasso plan", &run_plan});

}  // namespace
}  // namespace couplet::cli
