// `couplet check SCENARIO [--json] [--svg map.svg]`: loads a scenario, reports what it holds
// (workspace, groups, partial workspaces, task propositions, bordering between groups) and its
// warnings; --svg draws the workspace before any run (Fig. 1).
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/build/propositions.h"
#include "host/cli/command.h"
#include "host/report/report.h"
#include "host/scenario/analysis.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::cli {

namespace {

using json = nlohmann::ordered_json;  // keys in the order a reader expects
namespace sc = couplet::scenario;

constexpr std::size_t kExamplePairs = 4;  // bordering pairs shown per group pair in the text form

struct GroupFacts {
  sc::PartialWorkspaceSize size;
  std::vector<std::string> propositions;
  std::vector<std::string> local;
  std::vector<std::string> remote;
  std::vector<sc::RegionId> unreachable;
};

const std::string& rid(const sc::Scenario& s, sc::RegionId r) {
  return s.workspace.regions[r].id;
}

json to_json(const sc::Scenario& s, const std::vector<GroupFacts>& facts,
             const std::vector<sc::Bordering>& borders) {
  const sc::Workspace& ws = s.workspace;
  json out;
  out["name"] = s.name;
  out["path"] = s.path;
  out["description"] = s.description;
  out["regions"] = ws.regions.size();
  out["edges"] = ws.edges.size();
  json w;
  if (ws.connectivity != 0) {
    w["kind"] = "grid";
    w["map"] = ws.map_path;
    w["width"] = ws.grid_width;
    w["height"] = ws.grid_height;
    w["connectivity"] = ws.connectivity;
    w["cell_size"] = ws.cell_size;
  } else {
    w["kind"] = "explicit";
  }
  out["workspace"] = w;
  out["groups"] = json::array();
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    const sc::Group& g = s.groups[i];
    json agents = json::array();
    for (const auto& a : g.agents) agents.push_back({{"id", a.id}, {"start", rid(s, a.start)}});
    json unreachable = json::array();
    for (auto r : facts[i].unreachable) unreachable.push_back(rid(s, r));
    out["groups"].push_back({{"name", g.name},
                             {"regions", facts[i].size.regions},
                             {"edges", facts[i].size.edges},
                             {"agents", agents},
                             {"speed", g.speed},
                             {"importance", g.importance},
                             {"inherits", g.inherits},
                             {"task", g.task},
                             {"propositions", facts[i].propositions},
                             {"local", facts[i].local},
                             {"remote", facts[i].remote},
                             {"color", g.color},
                             {"unreachable", unreachable}});
  }
  out["agents"] = s.agent_count();
  out["bordering"] = json::array();
  for (const auto& b : borders) {
    json pairs = json::array();
    for (const auto& [u, v] : b.pairs) pairs.push_back({rid(s, u), rid(s, v)});
    json shared = json::array();
    for (auto r : b.shared) shared.push_back(rid(s, r));
    out["bordering"].push_back({{"a", s.groups[b.a].name},
                                {"b", s.groups[b.b].name},
                                {"pairs", pairs},
                                {"shared", shared}});
  }
  out["run"] = {{"horizon", s.run.horizon},
                {"ultimate_time", s.run.ultimate_time},
                {"suffix_weight", s.run.suffix_weight},
                {"help_weight", s.run.help_weight},
                {"tick", s.run.tick},
                {"self_loop_weight", s.run.self_loop_weight}};
  out["failures"] = s.failures.size();
  out["warnings"] = s.warnings;
  return out;
}

std::string list_or_none(const std::vector<std::string>& items) {
  return items.empty() ? std::string("none") : join(items, ", ");
}

void print_text(const sc::Scenario& s, const std::vector<GroupFacts>& facts,
                const std::vector<sc::Bordering>& borders) {
  const sc::Workspace& ws = s.workspace;
  std::cout << "scenario " << s.name << " (" << s.path << ")\n";
  std::cout << "workspace: " << ws.regions.size() << " regions, " << ws.edges.size() << " edges";
  if (ws.connectivity != 0) {
    std::cout << " (grid " << ws.map_path << ", " << ws.grid_width << "x" << ws.grid_height << ", "
              << ws.connectivity << "-connected, cell " << format_number(ws.cell_size) << " m)";
  }
  std::cout << "\n"
            << s.groups.size() << (s.groups.size() == 1 ? " group, " : " groups, ")
            << s.agent_count() << (s.agent_count() == 1 ? " agent\n" : " agents\n");
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    const sc::Group& g = s.groups[i];
    std::vector<std::string> agents;
    for (const auto& a : g.agents) agents.push_back(a.id + "@" + rid(s, a.start));
    std::cout << "\ngroup " << g.name << "\n"
              << "  partial workspace: " << facts[i].size.regions << " regions, "
              << facts[i].size.edges << " edges\n"
              << "  agents (" << g.agents.size() << "): " << join(agents, ", ") << "\n"
              << "  speed " << format_number(g.speed) << " m/s, importance " << g.importance
              << ", inherits: " << list_or_none(g.inherits) << "\n"
              << "  task: " << g.task << "\n"
              << "  propositions: local " << list_or_none(facts[i].local) << "; remote "
              << list_or_none(facts[i].remote) << "\n";
  }
  if (!borders.empty()) std::cout << "\nbordering\n";
  for (const auto& b : borders) {
    std::cout << "  " << s.groups[b.a].name << " / " << s.groups[b.b].name << ": " << b.pairs.size()
              << (b.pairs.size() == 1 ? " pair" : " pairs");
    if (!b.pairs.empty()) {
      std::vector<std::string> ex;
      for (std::size_t k = 0; k < b.pairs.size() && k < kExamplePairs; ++k) {
        ex.push_back(rid(s, b.pairs[k].first) + "-" + rid(s, b.pairs[k].second));
      }
      if (b.pairs.size() > kExamplePairs) ex.push_back("...");
      std::cout << " (" << join(ex, ", ") << ")";
    }
    std::cout << ", " << b.shared.size() << " shared";
    if (!b.shared.empty()) {
      std::vector<std::string> ex;
      for (std::size_t k = 0; k < b.shared.size() && k < kExamplePairs; ++k) {
        ex.push_back(rid(s, b.shared[k]));
      }
      if (b.shared.size() > kExamplePairs) ex.push_back("...");
      std::cout << " (" << join(ex, ", ") << ")";
    }
    std::cout << "\n";
  }
}

int run_check(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "json", "print the summary as JSON (keys: docs/scenario-format.md)")(
      "svg", po::value<std::string>(), "also draw the workspace and start positions to FILE (SVG)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args("couplet check SCENARIO [--json] [--svg map.svg]",
                             "Loads a scenario, checks it and prints a summary: workspace, groups "
                             "with their partial workspaces, agents and task propositions, and "
                             "where groups' partial workspaces border. Warnings go to stderr.",
                             options, positional, args);
  if (!vm) return kExitOk;
  const sc::Scenario s = sc::load_scenario((*vm)["scenario"].as<std::string>());
  // Semantics 3: every proposition local or remote, remote ones only positive (throws with the
  // formula column otherwise).
  const auto classes = build::classify_propositions(s);
  std::vector<GroupFacts> facts;
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    const auto& g = s.groups[i];
    std::vector<std::string> all = classes[i].local;
    all.insert(all.end(), classes[i].remote.begin(), classes[i].remote.end());
    std::sort(all.begin(), all.end());
    facts.push_back({sc::partial_workspace_size(s.workspace, g), all, classes[i].local,
                     classes[i].remote, sc::unreachable_regions(s.workspace, g)});
  }
  const auto borders = sc::bordering(s);
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  if (vm->count("svg")) report::write_scenario_svg(s, (*vm)["svg"].as<std::string>());
  if (vm->count("json")) {
    std::cout << to_json(s, facts, borders).dump(2, ' ', false, json::error_handler_t::replace)
              << "\n";
  } else {
    print_text(s, facts, borders);
    if (vm->count("svg")) std::cout << "\nmap: " << (*vm)["svg"].as<std::string>() << "\n";
  }
  return kExitOk;
}

const bool registered =
    register_command({"check", "load a scenario, check it and summarise it", &run_check});

}  // namespace

}  // namespace couplet::cli
