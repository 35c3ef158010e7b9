#include "host/report/run_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "host/scenario/loader.h"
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
  } catch (const Json::parse_error& e) {
    throw UserError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

void check_events(const scenario::Scenario& s, const std::vector<Json>& events,
                  const std::string& where) {
  std::unordered_map<std::string, double> agents;  // id → time of its last event
  for (const auto& g : s.groups)
    for (const auto& a : g.agents) agents[a.id] = 0.0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Json& e = events[i];
    const std::string at = where + ":" + std::to_string(i + 1) + ": ";
    if (!e.is_object()) throw UserError(at + "expected a JSON object (one event per line)");
    const auto t = e.find("t");
    if (t == e.end() || !t->is_number() || !std::isfinite(t->get<double>()) ||
        t->get<double>() < 0.0)
      throw UserError(at + "/t: expected a time in seconds (a number >= 0)");
    const auto ev = e.find("event");
    if (ev == e.end() || !ev->is_string()) throw UserError(at + "/event: expected a string");
    const auto ag = e.find("agent");
    if (ag != e.end()) {
      if (!ag->is_string()) throw UserError(at + "/agent: expected an agent id (a string)");
      auto known = agents.find(ag->get<std::string>());
      if (known == agents.end())
        throw UserError(at + "/agent: '" + ag->get<std::string>() +
                        "' is not an agent of the scenario");
      const double time = t->get<double>();
      if (time < known->second)
        throw UserError(at + "/t: " + std::to_string(time) +
                        " is before this agent's previous event (the trace is sorted by time)");
      known->second = time;
    }
    // Fields the report and the verifier read with a type in mind.
    struct Typed {
      const char* key;
      bool (*ok)(const Json&);
      const char* expected;
      const char* event = nullptr;  // only in this event (nullptr: any)
    };
    static const Typed kTyped[] = {
        {"request", [](const Json& v) { return v.is_number(); }, "a request id (a number)"},
        {"resend", [](const Json& v) { return v.is_number(); }, "a count (a number)"},
        {"q", [](const Json& v) { return v.is_number_integer(); }, "a Büchi state (an integer)"},
        {"state", [](const Json& v) { return v.is_number_integer(); }, "a state (an integer)"},
        {"accepting", [](const Json& v) { return v.is_boolean(); }, "true or false"},
        {"mode", [](const Json& v) { return v.is_string(); }, "a mode name (a string)"},
        {"prop", [](const Json& v) { return v.is_string(); }, "a proposition (a string)"},
        {"requester", [](const Json& v) { return v.is_string(); }, "an agent id (a string)"},
        {"helper", [](const Json& v) { return v.is_string(); }, "an agent id (a string)"},
        {"failed", [](const Json& v) { return v.is_string(); }, "an agent id (a string)"},
        // `stats` counts messages by type; a `warning` says whether this agent broadcast it.
        {"sent", [](const Json& v) { return v.is_object(); }, "counts by message type (an object)",
         "stats"},
        {"sent", [](const Json& v) { return v.is_boolean(); }, "true or false", "warning"},
        {"restart", [](const Json& v) { return v.is_boolean(); }, "true or false"},
    };
    for (const auto& typed : kTyped) {
      if (typed.event != nullptr && *ev != typed.event) continue;
      const auto f = e.find(typed.key);
      if (f != e.end() && !typed.ok(*f))
        throw UserError(at + "/" + typed.key + ": expected " + typed.expected);
    }
    for (const char* key : {"region", "to"}) {
      const auto r = e.find(key);
      if (r == e.end() || r->is_array()) continue;  // `to` of a request is a list of agents
      if (!r->is_string() || !s.workspace.find(r->get<std::string>()))
        throw UserError(at + "/" + key + ": expected a region id of the scenario's workspace");
    }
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

  std::istringstream lines(read_text(trace_path));
  std::string line;
  std::size_t n = 0;
  while (std::getline(lines, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      run.events.emplace_back();  // keeps line numbers; refused below
      continue;
    }
    try {
      run.events.push_back(Json::parse(line));
    } catch (const Json::parse_error& e) {
      throw UserError(trace_path.string() + ":" + std::to_string(n) + ": not valid JSON (" +
                      e.what() + ")");
    }
  }
  if (run.events.empty())
    throw UserError(trace_path.string() + ": no events (expected one JSON object per line)");
  check_events(run.scenario, run.events, trace_path.string());
  run.verify = read_optional_json(dir / "verify.json");
  run.summary = read_optional_json(dir / "summary.json");
  return run;
}

}  // namespace couplet::report
