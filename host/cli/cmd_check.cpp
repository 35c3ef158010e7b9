// `couplet check SCENARIO [--json [--graph]] [--svg map.svg]`: loads a scenario, reports what it
// holds (workspace, groups, partial workspaces, task propositions, bordering between groups) and
// its warnings; --graph adds the region graph and each group's distances, so scripts need no
// loader of their own; --svg draws the workspace before any run (Fig. 1).
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/build/fts.h"
#include "host/build/propositions.h"
#include "host/cli/command.h"
#include "host/ltl/formula.h"
#include "host/ltl/parser.h"
#include "host/report/report.h"
#include "host/scenario/analysis.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "shared/planner/dijkstra.h"
#include "shared/planner/graph.h"
#include "shared/planner/storage.h"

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
  // --graph only:
  std::vector<std::string> avoids;  // forbidden_propositions() of the task
  json distances;                   // distances_json()
};

const std::string& rid(const sc::Scenario& s, sc::RegionId r) {
  return s.workspace.regions[r].id;
}

// The propositions a task forbids for good: p for every top-level conjunct G !p, or G of a
// conjunction holding !p. No agent of the group ever stands where they hold.
std::vector<std::string> forbidden_propositions(const std::string& task) {
  ltl::Arena arena;
  const ltl::ParseResult parsed = ltl::parse(task, arena);
  std::vector<std::string> out;
  if (!parsed.ok()) return out;  // classify_propositions() has refused it already
  const auto add_negated = [&](ltl::Formula f) {
    if (f.is(ltl::Op::kNot) && f[0].is(ltl::Op::kAp)) out.push_back(f[0].name());
  };
  const auto add_globally = [&](ltl::Formula f) {
    if (!f.is(ltl::Op::kGlobally)) return;
    const ltl::Formula body = f[0];
    if (!body.is(ltl::Op::kAnd)) return add_negated(body);
    for (std::size_t i = 0; i < body.arity(); ++i) add_negated(body[i]);
  };
  const ltl::Formula root = parsed.formula;
  if (!root.is(ltl::Op::kAnd)) {
    add_globally(root);
  } else {
    for (std::size_t i = 0; i < root.arity(); ++i) add_globally(root[i]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Shortest distances (metres) inside group g's partial workspace without the regions its task
// forbids: from every labelled region and every agent start there to every region it reaches,
// as {from: {to: metres}}. The planner's own Dijkstra over the group's FTS.
json distances_json(const sc::Scenario& s, std::size_t g, const std::vector<std::string>& props,
                    const std::vector<std::string>& avoids) {
  const build::Fts fts = build::build_fts(s, g, props);
  PropSet forbidden = 0;
  for (std::size_t i = 0; i < props.size(); ++i) {
    if (std::find(avoids.begin(), avoids.end(), props[i]) != avoids.end())
      forbidden |= PropSet{1} << i;
  }
  std::vector<std::uint32_t> local(fts.region_count(), planner::kNoState);  // FTS → graph index
  std::vector<std::uint32_t> kept;                                          // graph → FTS index
  for (std::uint32_t i = 0; i < fts.region_count(); ++i) {
    if ((fts.labels[i] & forbidden) != 0) continue;
    local[i] = static_cast<std::uint32_t>(kept.size());
    kept.push_back(i);
  }
  std::vector<std::uint32_t> offsets{0};
  std::vector<planner::StateId> targets;
  std::vector<float> weights;
  for (std::uint32_t i : kept) {
    for (const build::FtsEdge& e : fts.out[i]) {
      if (local[e.to] == planner::kNoState) continue;
      targets.push_back(local[e.to]);
      weights.push_back(static_cast<float>(e.weight));
    }
    offsets.push_back(static_cast<std::uint32_t>(targets.size()));
  }
  const std::vector<std::uint8_t> requirement(targets.size(), planner::kNoRequirement);
  const auto n = static_cast<std::uint32_t>(kept.size());
  const planner::GraphView view{n, offsets, targets, weights, requirement};
  std::vector<double> dist(n);
  std::vector<planner::StateId> prev(n);
  std::vector<std::uint32_t> heap(n), position(n);
  std::vector<std::uint8_t> flags(n);
  const planner::SearchSpace space{dist, prev, heap, position, flags};
  const auto& starts = s.groups[g].agents;
  json out = json::object();
  for (std::uint32_t v = 0; v < n; ++v) {
    const sc::RegionId region = fts.regions[kept[v]];
    const bool start = std::any_of(starts.begin(), starts.end(),
                                   [&](const sc::Agent& a) { return a.start == region; });
    if (s.workspace.regions[region].labels.empty() && !start) continue;
    if (!planner::dijkstra(view, v, space).ok())
      throw std::logic_error("check: distance search failed in group " + s.groups[g].name);
    json row = json::object();
    for (std::uint32_t w = 0; w < n; ++w) {
      if (space.reached(w)) row[rid(s, fts.regions[kept[w]])] = dist[w];
    }
    out[rid(s, region)] = std::move(row);
  }
  return out;
}

// Every region (id, position, labels, tags) and every edge, as the loader resolved them.
json graph_json(const sc::Workspace& ws) {
  json regions = json::array();
  for (const auto& r : ws.regions) {
    regions.push_back(
        {{"id", r.id}, {"pos", {r.pos.x(), r.pos.y()}}, {"labels", r.labels}, {"tags", r.tags}});
  }
  json edges = json::array();
  for (const auto& e : ws.edges) {
    edges.push_back({{"from", ws.regions[e.from].id},
                     {"to", ws.regions[e.to].id},
                     {"weight", e.weight},
                     {"directed", e.directed}});
  }
  return {{"regions", regions}, {"edges", edges}};
}

json to_json(const sc::Scenario& s, const std::vector<GroupFacts>& facts,
             const std::vector<sc::Bordering>& borders, bool graph) {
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
    w["origin"] = {ws.grid_origin.x(), ws.grid_origin.y()};
  } else if (!ws.map_path.empty()) {
    w["kind"] = "nav_graph";
    w["map"] = ws.map_path;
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
    if (!g.task_hoa.empty()) out["groups"].back()["task_hoa"] = g.task_hoa;
    if (graph) {
      json members = json::array();
      for (auto r : g.regions) members.push_back(rid(s, r));
      out["groups"].back()["members"] = members;
      out["groups"].back()["avoids"] = facts[i].avoids;
      out["groups"].back()["distances"] = facts[i].distances;
    }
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
  if (graph) out["graph"] = graph_json(ws);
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
  } else if (!ws.map_path.empty()) {
    std::cout << " (nav graph " << ws.map_path << ")";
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
              << "  task: " << (g.task_hoa.empty() ? g.task : "HOA file " + g.task_hoa) << "\n"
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
      "graph",
      "with --json: also every region and edge and, per group, its regions, the propositions its "
      "task forbids for good and the distances from its labelled regions and starts")(
      "svg", po::value<std::string>(), "also draw the workspace and start positions to FILE (SVG)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args("couplet check SCENARIO [--json [--graph]] [--svg map.svg]",
                             "Loads a scenario, checks it and prints a summary: workspace, groups "
                             "with their partial workspaces, agents and task propositions, and "
                             "where groups' partial workspaces border. Warnings go to stderr.",
                             options, positional, args);
  if (!vm) return kExitOk;
  const bool graph = vm->count("graph") != 0;
  if (graph && !vm->count("json")) throw UserError("check: --graph needs --json");
  const sc::Scenario s = sc::load_scenario((*vm)["scenario"].as<std::string>());
  // docs/design.md §3.3: every proposition local or remote, remote ones only positive (throws with
  // the formula column otherwise).
  const auto classes = build::classify_propositions(s);
  std::vector<GroupFacts> facts;
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    const auto& g = s.groups[i];
    std::vector<std::string> all = classes[i].local;
    all.insert(all.end(), classes[i].remote.begin(), classes[i].remote.end());
    std::sort(all.begin(), all.end());
    facts.push_back({sc::partial_workspace_size(s.workspace, g),
                     all,
                     classes[i].local,
                     classes[i].remote,
                     sc::unreachable_regions(s.workspace, g),
                     {},
                     {}});
    if (graph) {
      facts.back().avoids = forbidden_propositions(g.task);
      facts.back().distances = distances_json(s, i, all, facts.back().avoids);
    }
  }
  const auto borders = sc::bordering(s);
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  if (vm->count("svg")) report::write_scenario_svg(s, (*vm)["svg"].as<std::string>());
  if (vm->count("json")) {
    std::cout
        << to_json(s, facts, borders, graph).dump(2, ' ', false, json::error_handler_t::replace)
        << "\n";
  } else {
    print_text(s, facts, borders);
    if (vm->count("svg")) std::cout << "\nmap: " << (*vm)["svg"].as<std::string>() << "\n";
  }
  return kExitOk;
}

const bool check_registered =
    register_command({"check", "load a scenario, check it and summarise it", &run_check});

}  // namespace

}  // namespace couplet::cli
