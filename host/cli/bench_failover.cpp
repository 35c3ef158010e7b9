// `couplet bench failover [SCENARIO]`: the mission as real processes in lockstep with one
// injected crash per run (every agent whose task another group may inherit, at a few times),
// read back from the trace: how long until the Warning, the inheritance, the inheritor's first
// move and its entry into the task (Sec. VI), and after the repair until it is back in its own;
// medians over the runs. Also the candidates' union build + inheritance plan time (Algorithm 4).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "host/build/pipeline.h"
#include "host/build/product.h"
#include "host/cli/bench.h"
#include "host/deploy/deploy.h"
#include "host/run/run.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/measure.h"
#include "host/util/text.h"
#include "shared/image/reader.h"
#include "shared/model/union_model.h"
#include "shared/planner/storage.h"

namespace couplet::cli {
namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;

std::string cell(const std::optional<double>& v, int digits = 2) {
  return v ? format_number(*v, digits) : std::string("-");
}

std::vector<double> parse_times(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !(v > 0.0) || v > 1e6)
      throw UserError("--at '" + text +
                      "': expected comma-separated positive seconds, e.g. 60,150");
    out.push_back(v);
  }
  if (out.empty()) throw UserError("--at: expected at least one time");
  return out;
}

// What one crash run shows, in simulated seconds after the crash (unset: did not happen).
struct Failover {
  std::string agent;
  double crash = 0.0;
  std::optional<double> warning, inherit, depart, entered, back;
  std::string heir;
  std::optional<double> cost;
};

Failover read_failover(const std::vector<Json>& events, const std::string& agent,
                       const std::string& group, std::optional<double> repair_at) {
  Failover f;
  f.agent = agent;
  std::size_t i = 0;
  for (; i < events.size(); ++i)
    if (events[i].value("event", "") == "crash" && events[i].value("agent", "") == agent) break;
  if (i == events.size()) return f;
  f.crash = events[i].value("t", 0.0);
  bool inherited = false;
  for (++i; i < events.size(); ++i) {
    const Json& e = events[i];
    const std::string ev = e.value("event", "");
    const std::string who = e.value("agent", "");
    const double dt = e.value("t", 0.0) - f.crash;
    if (ev == "warning" && !f.warning && e.value("failed", "") == agent && e.value("sent", false))
      f.warning = dt;
    if (ev == "inherit" && !inherited && e.value("task", "") == agent) {
      inherited = true;
      f.inherit = dt;
      f.heir = who;
      if (e["cost"].is_number()) f.cost = e["cost"].get<double>();
      continue;
    }
    if (!inherited || who != f.heir) continue;
    if (ev == "depart" && !f.depart) f.depart = dt;
    if (ev == "model" && !f.entered && e.value("model", "") == group) f.entered = dt;
    if (ev == "model" && f.entered && repair_at && !f.back && e.value("model", "") != group)
      f.back = e.value("t", 0.0) - *repair_at;
  }
  return f;
}

// Median union build + inheritance plan over every candidate of every allowed pair, from each
// candidate's start state (as `couplet bench union` measures it, fewer repetitions).
std::optional<double> union_plan_micros(const scenario::Scenario& s,
                                        const build::BuildResult& models) {
  struct Candidate {
    model::UnionStore<> store;
    planner::PlannerStorage<model::kMaxUnionStates> work;
    planner::PlanBuffer<> plan;
  };
  std::vector<image::ImageView> images;
  for (const auto& g : models.groups) {
    auto v = image::ImageView::from_bytes(g.image);
    if (!v.ok()) return std::nullopt;
    images.push_back(*v);
  }
  model::UnionOptions options;
  options.couple_weight = static_cast<float>(s.run.couple_weight + build::kCoupleEdgeCost);
  auto c = std::make_unique<Candidate>();
  const planner::PlannerWorkspace ws = c->work.workspace();
  std::vector<double> totals;
  for (std::size_t own = 0; own < s.groups.size(); ++own)
    for (const std::string& name : s.groups[own].inherits)
      for (std::size_t inherited = 0; inherited < s.groups.size(); ++inherited) {
        if (s.groups[inherited].name != name) continue;
        for (std::size_t a = 0; a < s.groups[own].agents.size(); ++a) {
          const std::uint32_t start = images[own].start_state(static_cast<std::uint32_t>(a));
          std::vector<double> runs;
          for (int k = 0; k < 21; ++k) {
            const auto t0 = Clock::now();
            if (c->store.build(images[own], images[inherited], options) != Status::kOk) break;
            const auto r =
                model::plan_inheritance(c->store.model(), start, s.run.suffix_weight, ws, c->plan);
            const auto t1 = Clock::now();
            if (!r.ok()) break;
            runs.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
          }
          if (!runs.empty()) totals.push_back(median(runs));
        }
      }
  if (totals.empty()) return std::nullopt;
  return median(totals);
}

int run_bench_failover(const Args& args) {
  po::options_description options("options");
  options.add_options()(
      "scenario", po::value<std::string>()->default_value("configs/warehouse.json"),
      "scenario JSON file")("at", po::value<std::string>()->default_value("60,120,200"),
                            "crash times in seconds, comma-separated; one run per agent and time")(
      "after", po::value<double>()->default_value(120.0),
      "seconds each run goes on after the crash")(
      "repair-after", po::value<double>()->default_value(60.0),
      "seconds from the crash to the restart (0: no repair)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(
      "couplet bench failover [SCENARIO] [--at T1,T2] [--after S] [--repair-after S]",
      "Crashes, one per run, every agent whose task another group may inherit, at each time of "
      "--at, and restarts it --repair-after seconds later; runs the agents as processes in "
      "lockstep and prints, per run and as medians, the simulated time from the crash to the "
      "Warning, to the inheritance, to the inheritor's first move after it and to its entry "
      "into the task (`model`), and from the repair until the inheritor is back in its own "
      "task; and the candidates' union build + inheritance plan time.",
      options, positional, args);
  if (!vm) return kExitOk;
  const auto times = parse_times((*vm)["at"].as<std::string>());
  const double after = (*vm)["after"].as<double>();
  const double repair_after = (*vm)["repair-after"].as<double>();
  if (!(after > 0.0) || after > 1e6)
    throw UserError("--after must be a positive number of seconds");
  if (!(repair_after >= 0.0) || (repair_after > 0.0 && repair_after >= after))
    throw UserError("--repair-after must be 0 (no repair) or less than --after");

  const scenario::Scenario base = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  std::vector<std::pair<std::string, std::string>> victims;  // (agent, group)
  for (const auto& g : base.groups) {
    const bool inheritable =
        std::any_of(base.groups.begin(), base.groups.end(), [&](const auto& o) {
          return std::find(o.inherits.begin(), o.inherits.end(), g.name) != o.inherits.end();
        });
    if (inheritable)
      for (const auto& a : g.agents) victims.emplace_back(a.id, g.name);
  }
  if (victims.empty()) {
    std::cout << "no group may inherit another group's task (`inherits` is empty)\n";
    return kExitOk;
  }
  const auto models = build::build_models(base);
  std::vector<image::ModelData> data;
  for (const auto& g : models.groups) data.push_back(g.data);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-bench-failover-" + std::to_string(::getpid()));
  const auto dep = deploy::deploy_scenario(base, models, (dir / "agents").string(), {});

  std::vector<Failover> runs;
  const std::size_t total = victims.size() * times.size();
  for (const double at : times)
    for (const auto& [agent, group] : victims) {
      scenario::Scenario s = base;
      scenario::Failure f;
      f.agent = agent;
      f.at = at;
      f.kind = scenario::FailureKind::kCrash;
      if (repair_after > 0.0) f.repair_at = at + repair_after;
      s.failures = {f};
      run::RunOptions o;
      o.duration = at + after;
      o.rundir = (dir / ("run" + std::to_string(runs.size()))).string();
      o.quiet = true;
      const auto r = run::run_deployment(s, data, dep.agents, o);
      if (!r.ok) {
        std::filesystem::remove_all(dir);
        throw Infeasible("bench failover: the run with a crash of " + agent + " at " +
                         format_number(at) +
                         " s failed: " + (r.errors.empty() ? std::string("?") : r.errors.front()));
      }
      runs.push_back(read_failover(r.events, agent, group, f.repair_at));
      std::cerr << "run " << runs.size() << "/" << total << ": crash of " << agent << " at "
                << format_number(at) << " s\n";
    }
  std::filesystem::remove_all(dir);

  std::cout << "scenario " << base.name << ": " << base.agent_count() << " agent processes, "
            << runs.size() << " runs with one crash each (tick " << format_number(base.run.tick)
            << " s; times in simulated seconds after the crash"
            << (repair_after > 0.0 ? ", back: after the repair" : "") << ")\n";
  std::cout << pad("agent", 8) << pad("crash", 8) << pad("warning", 9) << pad("inherit", 9)
            << pad("heir", 8) << pad("cost", 10) << pad("moves", 8) << pad("in task", 9)
            << "back\n";
  std::vector<double> warning, inherit, depart, entered, back, warning_to_inherit;
  std::size_t missed = 0;
  for (const Failover& f : runs) {
    std::cout << pad(f.agent, 8) << pad(format_number(f.crash, 2), 8) << pad(cell(f.warning), 9)
              << pad(cell(f.inherit), 9) << pad(f.heir.empty() ? "-" : f.heir, 8)
              << pad(cell(f.cost, 3), 10) << pad(cell(f.depart), 8) << pad(cell(f.entered), 9)
              << cell(f.back) << "\n";
    if (f.warning) warning.push_back(*f.warning);
    if (f.inherit) inherit.push_back(*f.inherit);
    if (f.warning && f.inherit) warning_to_inherit.push_back(*f.inherit - *f.warning);
    if (f.depart) depart.push_back(*f.depart);
    if (f.entered) entered.push_back(*f.entered);
    if (f.back) back.push_back(*f.back);
    missed += f.entered ? 0 : 1;
  }
  const auto line = [&](const char* what, const std::vector<double>& v) {
    std::cout << pad(what, 44) << (v.empty() ? "-" : format_number(median(v), 2) + " s") << " ("
              << v.size() << " of " << runs.size() << " runs)\n";
  };
  std::cout << "\nmedians\n";
  line("crash -> Warning", warning);
  line("Warning -> inheritance (election won)", warning_to_inherit);
  line("crash -> inheritance", inherit);
  line("crash -> inheritor's first move after it", depart);
  line("crash -> inheritor in the task (`model`)", entered);
  if (repair_after > 0.0) line("repair -> inheritor back in its own task", back);
  if (const auto us = union_plan_micros(base, models))
    std::cout << pad("union build + inheritance plan (wall)", 44) << format_number(*us, 1)
              << " µs per candidate\n";
  if (missed > 0)
    std::cout << missed << " runs without an inheritor in the task by the end of the run\n";
  return kExitOk;
}

const bool bench_failover_registered = register_benchmark(
    {"failover", "crash → Warning → inheritance → inheritor in the task, as agent processes",
     &run_bench_failover});

}  // namespace
}  // namespace couplet::cli
