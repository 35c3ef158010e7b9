// `couplet run SCENARIO -o RUNDIR`: builds and deploys the scenario into RUNDIR/agents, runs every
// agent as its own process on loopback (host/run), injecting the failure schedule (the scenario's,
// --fail / --repair, --chaos), verifies the recorded trace against the true products
// (host/verify) and prints both summaries.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "host/build/pipeline.h"
#include "host/cli/command.h"
#include "host/deploy/deploy.h"
#include "host/deploy/inventory.h"
#include "host/report/report.h"
#include "host/run/run.h"
#include "host/run/rundir.h"
#include "host/run/schedule.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "host/verify/verifier.h"

namespace couplet::cli {
namespace {

// The scenario as run, loadable from inside the run directory: a grid map's relative path is
// made absolute, and `failures` is the whole schedule of the run.
void write_scenario_copy(const std::string& from, const std::string& to,
                         const std::vector<scenario::Failure>& failures) {
  std::ifstream in(from);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw UserError(from + ": cannot read the scenario again");
  // Files the scenario names relative to itself must still be found from the run directory.
  const auto absolute = [&](nlohmann::ordered_json& v, const char* key) {
    if (!v.is_object() || !v.contains(key) || !v[key].is_string()) return;
    const std::filesystem::path file = v[key].get<std::string>();
    if (file.is_relative())
      v[key] = std::filesystem::absolute(std::filesystem::path(from).parent_path() / file)
                   .lexically_normal()
                   .string();
  };
  if (j.contains("workspace")) absolute(j["workspace"], "map");
  if (j.contains("groups") && j["groups"].is_array())
    for (auto& g : j["groups"]) absolute(g, "task_hoa");
  if (failures.empty())
    j.erase("failures");
  else
    j["failures"] = run::failures_json(failures);
  run::write_file_atomically(to, run::json_text(j, 2) + "\n");
}

int run_run(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "output,o", po::value<std::string>()->required(), "run directory")(
      "ticks", po::value<long long>(), "lockstep ticks to run (default 100)")(
      "duration", po::value<double>(), "simulated seconds to run (instead of --ticks)")(
      "clock", po::value<std::string>()->default_value("lockstep"), "lockstep | realtime")(
      "seed", po::value<unsigned long long>()->default_value(0), "seed handed to the agents")(
      "scale", po::value<double>()->default_value(1.0),
      "realtime: simulated seconds per wall second")("quiet,q", "no progress line")(
      "json", "print the run and verification summaries as JSON")(
      "no-report", "do not write RUNDIR/report.html")(
      "fail", po::value<std::vector<std::string>>()->composing(),
      "ID@T[:break|crash]: agent ID fails at T seconds (default break); repeatable")(
      "repair", po::value<std::vector<std::string>>()->composing(),
      "ID@T: repairs agent ID's latest failure before T that has no repair yet; repeatable")(
      "chaos", po::value<unsigned long long>(),
      "SEED: random failures of random agents, each repaired 20-120 s later (or at the end)")(
      "chaos-events", po::value<long long>(),
      "N: how many failures --chaos injects (default one per started minute of the run)")(
      "trace-bound", po::value<long long>(),
      "N: trace events the host takes from one agent in one tick (default 1024); the rest are "
      "lost, each tick's count in a `loss` line")(
      "inventory", po::value<std::string>(),
      "FLEET.json: the agents and the host listen on the inventory's endpoints instead of fresh "
      "127.0.0.1 ports; all must be loopback addresses (127.0.0.0/8 or [::1]) "
      "(docs/inventory.md)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(
      "couplet run SCENARIO -o RUNDIR [--ticks N | --duration S] [--clock lockstep|realtime] "
      "[--seed N] [--scale X] [--no-report] [--fail ID@T[:break|crash]]... [--repair ID@T]... "
      "[--chaos SEED [--chaos-events N]] [--inventory FLEET.json]",
      "Deploys the scenario into RUNDIR/agents, starts every agent as its own process on "
      "loopback, keeps time (lockstep) or lets the agents run on their own clocks (realtime), "
      "records RUNDIR/trace.jsonl and RUNDIR/summary.json, stops the agents, and verifies the "
      "run (RUNDIR/verify.json). Exit 1 if an agent failed or the run violated a task.\n\n"
      "Failures: the scenario's `failures`, every --fail and --repair and the --chaos schedule "
      "are merged and written into RUNDIR/scenario.json. A failure or repair at T seconds "
      "happens before tick ceil(T / tick). A break stops the agent (it stays connected); a "
      "crash kills its process, and its repair restarts the binary where the robot stood. "
      "--chaos SEED picks breaks and crashes of any agents at times spread over the run, the "
      "same for the same seed, with at most one agent per group and at most agents/4 agents "
      "down at once. An injected crash is not a run error.",
      options, positional, args);
  if (!vm) return kExitOk;

  const std::string path = (*vm)["scenario"].as<std::string>();
  const std::string rundir = (*vm)["output"].as<std::string>();
  run::RunOptions o;
  o.rundir = rundir;
  o.quiet = vm->count("quiet") > 0 || vm->count("json") > 0;
  o.seed = (*vm)["seed"].as<unsigned long long>();
  o.scale = (*vm)["scale"].as<double>();
  const std::string clock = (*vm)["clock"].as<std::string>();
  if (clock == "lockstep")
    o.clock = wire::ClockMode::kLockstep;
  else if (clock == "realtime")
    o.clock = wire::ClockMode::kRealtime;
  else
    throw UserError("--clock must be lockstep or realtime, not '" + clock + "'");
  if (vm->count("ticks") && vm->count("duration"))
    throw UserError("give --ticks or --duration, not both");
  if (vm->count("ticks")) {
    const long long n = (*vm)["ticks"].as<long long>();
    if (n < 1 || n > 100000000) throw UserError("--ticks must be between 1 and 100000000");
    o.ticks = static_cast<std::uint32_t>(n);
  }
  if (vm->count("duration")) {
    const double d = (*vm)["duration"].as<double>();
    if (!(d > 0.0) || d > 1e8) throw UserError("--duration must be a positive number of seconds");
    o.duration = d;
  }
  if (!(o.scale > 0.0) || o.scale > 1e6) throw UserError("--scale must be positive");
  if (vm->count("trace-bound")) {
    const long long n = (*vm)["trace-bound"].as<long long>();
    if (n < 1 || n > 1000000) throw UserError("--trace-bound must be between 1 and 1000000");
    o.trace_bound = static_cast<std::uint32_t>(n);
  }

  run::ScheduleInput schedule;
  if (vm->count("fail"))
    for (const auto& f : (*vm)["fail"].as<std::vector<std::string>>())
      schedule.fails.push_back(run::parse_fail_flag(f));
  if (vm->count("repair"))
    for (const auto& f : (*vm)["repair"].as<std::vector<std::string>>())
      schedule.repairs.push_back(run::parse_repair_flag(f));
  if (vm->count("chaos-events") && !vm->count("chaos"))
    throw UserError("--chaos-events needs --chaos SEED");
  if (vm->count("chaos")) {
    run::ChaosOptions chaos;
    chaos.seed = (*vm)["chaos"].as<unsigned long long>();
    if (vm->count("chaos-events")) {
      const long long n = (*vm)["chaos-events"].as<long long>();
      if (n < 1 || n > 1000000) throw UserError("--chaos-events must be between 1 and 1000000");
      chaos.events = static_cast<std::size_t>(n);
    }
    schedule.chaos = chaos;
  }

  scenario::Scenario s = scenario::load_scenario(path);
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  deploy::DeployOptions deploy_options;
  if (vm->count("inventory")) {
    const auto inv = deploy::load_inventory((*vm)["inventory"].as<std::string>(), s);
    deploy::require_loopback(inv);
    for (const auto& e : inv.agents) {
      deploy_options.hosts.push_back(e.host);
      deploy_options.ports.push_back(e.port);
    }
    deploy_options.control_host = inv.control.host;
    deploy_options.control_port = inv.control.port;
    o.assign_ports = false;  // the inventory's endpoints, as deployed
  }
  s.failures = run::merge_schedule(s, schedule, run::run_span(s, o));
  const auto models = build::build_models(s);
  std::error_code ec;
  std::filesystem::create_directories(rundir, ec);
  if (ec) throw UserError(rundir + ": cannot create the run directory: " + ec.message());
  const std::string previous = run::set_aside_previous(rundir, run::run_entries());
  if (!previous.empty())
    std::cerr << "couplet run: the earlier run's files in " << rundir << " were moved to "
              << previous << "\n";
  const std::string scenario_copy = (std::filesystem::path(rundir) / "scenario.json").string();
  write_scenario_copy(path, scenario_copy, s.failures);
  o.scenario_digest = run::file_digest(scenario_copy);
  // Without an inventory the run patches in fresh loopback ports, so these are placeholders.
  const auto dep = deploy::deploy_scenario(
      s, models, (std::filesystem::path(rundir) / "agents").string(), deploy_options);

  std::vector<image::ModelData> data;
  std::vector<automata::Buchi> nbas;
  for (const auto& g : models.groups) {
    data.push_back(g.data);
    nbas.push_back(g.nba);
  }
  const run::RunResult r = run::run_deployment(s, data, dep.agents, o);
  const verify::Report report = verify::verify_trace(s, nbas, r.events);
  run::write_file_atomically((std::filesystem::path(rundir) / "verify.json").string(),
                             run::json_text(verify::to_json(report), 2) + "\n");

  // The run and its verification stand without the page: a report that cannot be written is a
  // warning, not a reason to lose the summary below.
  std::string report_path, report_error;
  if (!vm->count("no-report")) {
    report_path = (std::filesystem::path(rundir) / "report.html").string();
    try {
      report::write_report(rundir, report_path);
    } catch (const UserError& e) {
      report_error = e.what();
      report_path.clear();
    }
  }

  if (vm->count("json")) {
    nlohmann::json out;
    out["run"] = run::summary_json(s, r);
    out["verify"] = verify::to_json(report);
    std::cout << run::json_text(out, 2) << "\n";
  } else {
    std::cout << "run: " << (r.ok ? "ok" : "FAILED") << ", " << r.clock << ", " << r.ticks
              << " ticks (" << format_number(r.sim_seconds, 1) << " s simulated) in "
              << format_number(r.wall_seconds, 2) << " s wall, " << r.agents.size() << " agents";
    if (r.clock == "lockstep")
      std::cout << ", " << format_number(r.tick_wall_ms_mean, 3) << " ms per tick";
    std::cout << "\n";
    for (const auto& e : r.errors) std::cout << "  error: " << e << "\n";
    if (r.degraded) {
      std::cout << "  degraded: ";
      std::string sep;
      for (const auto& [what, n] : r.lost) {
        std::cout << sep << n << " lost (" << what << ")";
        sep = ", ";
      }
      std::cout << (r.lost.empty() ? "frames dropped" : "") << "; see the `loss` and `dropped` "
                << "lines of the trace\n";
    }
    std::cout << verify::to_text(report);
    std::cout << "trace: " << r.trace_path << "\nsummary: " << r.summary_path << "\n";
    if (!report_path.empty()) std::cout << "report: " << report_path << "\n";
  }
  for (const auto& e : r.errors) std::cerr << "couplet run: " << e << "\n";
  if (!report_error.empty())
    std::cerr << "couplet run: warning: no report written: " << report_error << "\n";
  return r.ok && report.ok ? kExitOk : kExitInfeasible;
}

const bool run_registered = register_command(
    {"run", "deploy, run every agent as a process, record and verify the trace", &run_run});

}  // namespace
}  // namespace couplet::cli
