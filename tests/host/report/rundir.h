// Test fixture: a run directory like `couplet run -o DIR` writes (scenario.json, trace.jsonl,
// verify.json, summary.json), from the in-process simulator of tests/support/sim.h, whose agent
// traces go through the host's own converter, so the report reads what a real run records.
#pragma once

#include <climits>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/scenario/loader.h"
#include "host/trace/write.h"
#include "host/verify/verifier.h"
#include "tests/support/sim.h"

namespace couplet::testing {

struct RunFixture {
  std::vector<nlohmann::json> events;
  nlohmann::json verify;
  double duration = 0.0;
};

// Simulates `config` (a path) for `ticks` lockstep ticks and writes the run directory `dir`
// (created; files replaced). A relative grid map path is made absolute in the copied scenario.
inline RunFixture write_rundir(const std::string& config, std::uint32_t ticks,
                               const std::string& dir, bool with_verify = true) {
  namespace fs = std::filesystem;
  using nlohmann::json;
  const scenario::Scenario s = scenario::load_scenario(config);
  const build::BuildResult m = build::build_models(s);
  Sim sim(s, m);
  std::vector<std::string> ids;
  for (const auto& g : s.groups)
    for (const auto& a : g.agents) ids.push_back(a.id);
  RunFixture out;
  sim.run(ticks);
  out.events = sim.events();
  json messages = json::object();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const auto& st = sim.agent(i).stats();
    json sent{{"request", st.sent_request + st.resent_request},
              {"bid", st.sent_bid},
              {"reply", st.sent_reply},
              {"confirm", st.sent_confirm}};
    for (const auto& [k, v] : sent.items()) messages[k] = messages.value(k, 0) + v.get<int>();
    trace::Stats stats;
    for (const auto& [k, v] : sent.items()) stats.sent[k] = v.get<std::uint64_t>();
    stats.received["all"] = st.received;
    stats.resent = st.resent_request;
    const trace::Event e{ticks, ticks * s.run.tick, ids[i], stats};
    out.events.push_back(json::parse(trace::to_line(e)));
  }
  out.duration = ticks * s.run.tick;

  fs::create_directories(dir);
  {
    std::ifstream in(config);
    json scenario_json = json::parse(in);
    auto& ws = scenario_json["workspace"];
    if (ws.contains("map") && ws["map"].is_string() &&
        fs::path(ws["map"].get<std::string>()).is_relative())
      ws["map"] = fs::absolute(fs::path(config).parent_path() / ws["map"].get<std::string>())
                      .lexically_normal()
                      .string();
    std::ofstream(fs::path(dir) / "scenario.json") << scenario_json.dump(2) << "\n";
  }
  {
    std::ofstream trace(fs::path(dir) / "trace.jsonl");
    for (const auto& e : out.events) trace << e.dump() << "\n";
  }
  std::vector<automata::Buchi> nbas;
  for (const auto& g : m.groups) nbas.push_back(g.nba);
  const verify::Report report = verify::verify_trace(s, nbas, out.events);
  out.verify = verify::to_json(report);
  fs::remove(fs::path(dir) / "verify.json");
  if (with_verify) std::ofstream(fs::path(dir) / "verify.json") << out.verify.dump(2) << "\n";
  json agents = json::array();
  for (const auto& a : report.agents)
    agents.push_back(
        {{"id", a.id}, {"group", a.group}, {"deliveries", a.accepting_visits}, {"exit", "ok"}});
  std::ofstream(fs::path(dir) / "summary.json")
      << json{{"scenario", s.name},  {"ticks", ticks},   {"duration", out.duration},
              {"clock", "lockstep"}, {"agents", agents}, {"wall_seconds", 0.0},
              {"messages", messages}}
             .dump(2)
      << "\n";
  return out;
}

}  // namespace couplet::testing
