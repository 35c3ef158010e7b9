// `couplet verify RUNDIR [--bound S] [--json]`: replays RUNDIR/trace.jsonl against the scenario the
// run used, independent of the agents' own claims (docs/design.md §3.11), and writes
// RUNDIR/verify.json.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/build/task.h"
#include "host/cli/command.h"
#include "host/run/rundir.h"
#include "host/scenario/loader.h"
#include "host/trace/parse.h"
#include "host/trace/write.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "host/verify/verifier.h"

namespace couplet::cli {
namespace {

namespace fs = std::filesystem;

// Exit codes beyond kExitOk (verified), kExitInfeasible (violations), kExitUsage (refused) and
// kExitInternal (a bug).
constexpr int kExitPartial = 4;      // the run was killed: its trace has no end line
constexpr int kExitNotVerified = 5;  // the run ran no tick, or its boot failed

// The trace, read and validated once by host/trace; a last line cut short by a kill is left out.
trace::Journal read_events(const std::string& path) {
  if (!fs::exists(path))
    throw UserError(path + ": cannot read the trace (is this a run directory?)");
  return trace::read_journal(path);
}

// The trace must be of this scenario file: its `run` line holds the digest of the file's bytes.
void check_scenario(const std::vector<trace::Event>& events, const std::string& trace_path,
                    const std::string& scenario_path) {
  const trace::Run* run = events.empty() ? nullptr : std::get_if<trace::Run>(&events.front().body);
  if (run == nullptr)
    throw UserError(trace_path +
                    ": no `run` line first, so nothing says which scenario it was recorded "
                    "from (not a trace of couplet run, or of an older one); not verified");
  if (!run->digest)
    throw UserError(trace_path + ": its `run` line names no scenario digest; not verified");
  const std::string digest = run::file_digest(scenario_path);
  if (digest != *run->digest)
    throw UserError(scenario_path + " is not the scenario " + trace_path +
                    " was recorded from (its digest " + digest + ", the trace's " + *run->digest +
                    "); not verified");
}

int exit_code(const verify::Report& report) {
  if (report.verdict == "ok") return kExitOk;
  if (report.verdict == "partial") return kExitPartial;
  if (report.verdict == "not_verified") return kExitNotVerified;
  return kExitInfeasible;
}

int run_verify(const Args& args) {
  po::options_description options("options");
  options.add_options()("rundir", po::value<std::string>()->required(), "run directory")(
      "scenario", po::value<std::string>(),
      "the scenario the run used (default: RUNDIR/scenario.json)")(
      "bound", po::value<double>(),
      "seconds a requester may wait, a helper stay locked for a failed requester, or a failed "
      "agent's task stay unheld (default: 2 x run.ultimate_time)")("json",
                                                                   "print the report as JSON");
  po::positional_options_description positional;
  positional.add("rundir", 1);
  const auto vm = parse_args(
      "couplet verify RUNDIR [--scenario FILE] [--bound S] [--json]",
      "Checks that every agent's executed sequence of product states in RUNDIR/trace.jsonl is a "
      "run of its true product (no couple-edges) on the actual global labels: each transition's "
      "guard must hold at every instant of the stay in the region it leaves. A run is split at "
      "model switches (inheritance and return bridges, checked themselves) and restarts. "
      "Violations (time, agent, what was required, what held) are attributed to an injected "
      "failure or to the protocol; also reported: each failure with its warning, inheritance, "
      "repair and return, progress per task across whoever ran it, accepting visits, waiting "
      "and locked time, requests and messages; and what the run lost (`loss` and `dropped` "
      "lines: a degraded run). Writes RUNDIR/verify.json. The trace's `run` line must hold the "
      "digest of the scenario file (else exit 2). Exit 1 on any protocol violation, 4 for a "
      "partial trace (the run was killed: no `end` line), 5 for a run that is not verified "
      "(no tick ran, or an agent never booted).",
      options, positional, args);
  if (!vm) return kExitOk;
  const fs::path rundir = (*vm)["rundir"].as<std::string>();
  if (!fs::is_directory(rundir)) throw UserError(rundir.string() + ": not a run directory");
  const std::string scenario_path = vm->count("scenario") ? (*vm)["scenario"].as<std::string>()
                                                          : (rundir / "scenario.json").string();
  verify::Options opts;
  if (vm->count("bound")) {
    opts.bound = (*vm)["bound"].as<double>();
    if (!(*opts.bound > 0.0) || !std::isfinite(*opts.bound))
      throw UserError("--bound: expected a positive number of seconds, got " +
                      format_number(*opts.bound));
  }
  const auto s = scenario::load_scenario(scenario_path);
  std::vector<automata::Buchi> nbas;
  for (const auto& g : s.groups) nbas.push_back(build::task_automaton(g));
  const std::string trace_path = (rundir / "trace.jsonl").string();
  const trace::Journal journal = read_events(trace_path);
  check_scenario(journal.events, trace_path, scenario_path);
  verify::Report report = verify::verify_trace(s, nbas, journal.events, opts);
  if (journal.torn) report.notes.push_back("the trace's last line was cut short; left out");
  run::write_file_atomically((rundir / "verify.json").string(),
                             run::json_text(verify::to_json(report), 2) + "\n");
  if (vm->count("json"))
    std::cout << run::json_text(verify::to_json(report), 2) << "\n";
  else
    std::cout << verify::to_text(report);
  return exit_code(report);
}

const bool verify_registered = register_command(
    {"verify", "check a recorded run against every agent's true product", &run_verify});

}  // namespace
}  // namespace couplet::cli
