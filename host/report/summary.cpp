#include "host/report/summary.h"

#include <filesystem>

#include "host/build/pipeline.h"
#include "host/util/error.h"

namespace couplet::report {
namespace {

using Json = nlohmann::json;

// verify::to_json read back; a field of the wrong type is the file's error, not ours.
verify::Report report_from_json(const Json& j) {
  verify::Report r;
  r.ok = j.value("ok", true);
  r.duration = j.value("duration", 0.0);
  for (const auto& v : j.value("violations", Json::array())) {
    verify::Violation x;
    x.t = v.value("t", 0.0);
    x.agent = v.value("agent", "");
    x.kind = v.value("kind", "");
    x.from = v.value("from", "");
    x.to = v.value("to", "");
    x.required = v.value("required", "");
    x.held = v.value("held", "");
    x.cause = v.value("cause", "");
    r.violations.push_back(std::move(x));
  }
  for (const auto& a : j.value("agents", Json::array())) {
    verify::AgentReport x;
    x.id = a.value("id", "");
    x.group = a.value("group", "");
    x.transitions = a.value("transitions", std::size_t{0});
    x.accepting_visits = a.value("accepting_visits", std::size_t{0});
    x.waiting_time = a.value("waiting_time", 0.0);
    x.locked_time = a.value("locked_time", 0.0);
    x.requests_sent = a.value("requests_sent", std::size_t{0});
    x.requests_resent = a.value("requests_resent", std::size_t{0});
    x.requests_answered = a.value("requests_answered", std::size_t{0});
    x.requests_open = a.value("requests_open", std::size_t{0});
    x.sent = a.value("sent", std::map<std::string, std::size_t>{});
    r.agents.push_back(std::move(x));
  }
  r.messages = j.value("messages", std::map<std::string, std::size_t>{});
  r.locked_at_end = j.value("locked_at_end", std::size_t{0});
  r.notes = j.value("notes", std::vector<std::string>{});
  return r;
}

}  // namespace

Summary summarize(const RunData& run) {
  namespace fs = std::filesystem;
  Summary out;
  if (run.verify) {
    try {
      out.verification = report_from_json(*run.verify);
    } catch (const Json::exception& e) {
      throw UserError((fs::path(run.dir) / "verify.json").string() +
                      ": not what couplet verify writes (" + e.what() + ")");
    }
    out.from_file = true;
  } else {
    // The same NBAs the agents' images hold: the build pipeline's translation.
    const build::BuildResult models = build::build_models(run.scenario, false);
    std::vector<automata::Buchi> nbas;
    for (const auto& g : models.groups) nbas.push_back(g.nba);
    out.verification = verify::verify_trace(run.scenario, nbas, run.events);
  }
  if (run.summary) {
    try {
      const Json& j = *run.summary;
      out.clock = j.value("clock", "");
      if (j.contains("wall_seconds") && j["wall_seconds"].is_number())
        out.wall_seconds = j["wall_seconds"].get<double>();
      if (j.contains("ticks") && j["ticks"].is_number_integer())
        out.ticks = j["ticks"].get<long long>();
      for (const auto& a : j.value("agents", Json::array()))
        if (a.contains("id") && a.contains("exit"))
          out.exits[a.at("id").get<std::string>()] = a.at("exit").get<std::string>();
    } catch (const Json::exception& e) {
      throw UserError((fs::path(run.dir) / "summary.json").string() +
                      ": not what couplet run writes (" + e.what() + ")");
    }
  }
  return out;
}

}  // namespace couplet::report
