#include "host/report/run_data.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "host/scenario/loader.h"
#include "host/trace/parse.h"
#include "host/trace/write.h"
#include "host/util/error.h"

namespace couplet::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::optional<Json> read_optional_json(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    Json j = Json::parse(read_text(path));
    if (!j.is_object()) throw UserError(path.string() + ": expected a JSON object");
    return j;
  } catch (const Json::exception& e) {  // syntax, or a number out of range
    throw UserError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

void check_events(const scenario::Scenario& s, const std::vector<trace::Event>& events,
                  const std::string& where) {
  std::unordered_map<std::string, double> agents;  // id → time of its last event
  for (const auto& g : s.groups)
    for (const auto& a : g.agents) agents[a.id] = 0.0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const trace::Event& e = events[i];
    const std::string at = where + ":" + std::to_string(i + 1) + ": ";
    // The host's own lines (the first and the last) belong to no agent.
    if (e.agent.empty() &&
        (std::holds_alternative<trace::Run>(e.body) || std::holds_alternative<trace::End>(e.body)))
      continue;
    if (e.t < 0.0) throw UserError(at + "/t: expected a time in seconds (a number >= 0)");
    auto known = agents.find(e.agent);
    if (known == agents.end())
      throw UserError(at + "/agent: '" + e.agent + "' is not an agent of the scenario");
    if (e.t < known->second)
      throw UserError(at + "/t: " + std::to_string(e.t) +
                      " is before this agent's previous event (the trace is sorted by time)");
    known->second = e.t;
    const auto region = [&](const char* key, const std::string& id) {
      if (!s.workspace.find(id))
        throw UserError(at + "/" + key + ": expected a region id of the scenario's workspace");
    };
    std::visit(
        [&](const auto& b) {
          if constexpr (requires { b.region; }) region("region", b.region);
          if constexpr (requires { b.to; })
            if (b.to) region("to", *b.to);
        },
        e.body);
  }
}

RunData load_run(const std::string& rundir) {
  std::error_code ec;
  const fs::path dir(rundir);
  if (!fs::exists(dir, ec))
    throw UserError(rundir + ": no such run directory (expected the -o directory of couplet run)");
  if (!fs::is_directory(dir, ec))
    throw UserError(rundir + ": not a directory (expected a run directory)");
  RunData run;
  run.dir = rundir;
  const fs::path scenario_path = dir / "scenario.json";
  const fs::path trace_path = dir / "trace.jsonl";
  for (const auto& p : {scenario_path, trace_path})
    if (!fs::exists(p, ec))
      throw UserError(p.string() +
                      ": missing (a run directory holds scenario.json and trace.jsonl, written by "
                      "couplet run)");
  run.scenario = scenario::load_scenario(scenario_path.string());

  // A run killed while writing leaves a last line cut short: the report shows the rest.
  run.trace = trace::read_journal(trace_path.string()).events;
  if (run.trace.empty())
    throw UserError(trace_path.string() + ": no events (expected one JSON object per line)");
  check_events(run.scenario, run.trace, trace_path.string());
  run.verify = read_optional_json(dir / "verify.json");
  run.summary = read_optional_json(dir / "summary.json");
  return run;
}

}  // namespace couplet::report
