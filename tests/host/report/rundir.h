// Test fixture: a run directory like `couplet run -o DIR` writes (scenario.json, trace.jsonl,
// verify.json, summary.json), from the in-process simulator of tests/support/sim.h, with every
// agent trace converted by the host's trace mapping (docs/protocol.md) so the report sees the
// fields a real run records (depart.to, elected.requester, replied.helper, stats...).
#pragma once

#include <climits>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/scenario/loader.h"
#include "host/verify/verifier.h"
#include "tests/support/sim.h"

namespace couplet::testing {

struct RunFixture {
  std::vector<nlohmann::json> events;
  nlohmann::json verify;
  double duration = 0.0;
};

namespace detail {

inline std::vector<std::string> prop_names(const build::BuildResult& m, PropSet set) {
  std::vector<std::string> out;
  for (std::size_t b = 0; b < m.global_props.size(); ++b)
    if ((set >> b) & 1u) out.push_back(m.global_props[b]);
  return out;
}

inline nlohmann::json convert(const scenario::Scenario& s, const build::BuildResult& m,
                              std::size_t group, const std::string& agent,
                              const std::vector<std::string>& ids, std::uint32_t tick,
                              const wire::Trace& tr) {
  using nlohmann::json;
  const auto& product = m.groups[group].product;
  json e{{"tick", tick},
         {"t", tick * s.run.tick},
         {"agent", agent},
         {"region", s.workspace.regions[tr.region].id},
         {"state", tr.product_state}};
  const auto other = [&]() { return tr.other && *tr.other < ids.size() ? ids[*tr.other] : ""; };
  const auto props = prop_names(m, tr.props);
  const std::string prop = props.empty() ? "" : props.front();
  const std::uint32_t q = product.states[tr.product_state].buchi;
  switch (tr.event) {
    case wire::TraceEvent::kBoot:
      e["event"] = "boot";
      e["q"] = q;
      e["mode"] = "normal";
      e["model"] = s.groups[group].name;
      break;
    case wire::TraceEvent::kPlan:
      e["event"] = "plan";
      e["gamma"] = tr.request_id.value_or(0);
      e["length"] = tr.value;
      break;
    case wire::TraceEvent::kArrive:
      e["event"] = "arrive";
      e["q"] = q;
      e["accepting"] = tr.value == 1;
      break;
    case wire::TraceEvent::kDepart:
      e["event"] = "depart";
      e["to"] = s.workspace.regions[tr.other.value_or(tr.region)].id;
      e["next"] = tr.request_id.value_or(0);
      break;
    case wire::TraceEvent::kAccept:
      e["event"] = "accept";
      break;
    case wire::TraceEvent::kRequestSent:
    case wire::TraceEvent::kRequestResent:
      e["event"] = "request";
      e["request"] = tr.request_id.value_or(0);
      e["props"] = props;
      e["te"] = tr.value / 1000.0;
      e["resend"] = tr.event == wire::TraceEvent::kRequestResent ? 1 : 0;
      break;
    case wire::TraceEvent::kBidSent:
      e["event"] = "bid";
      e["requester"] = other();
      e["request"] = tr.request_id.value_or(0);
      e["prop"] = prop;
      if (tr.value == INT32_MAX)
        e["cost"] = nullptr;
      else
        e["cost"] = tr.value / 1000.0;
      break;
    case wire::TraceEvent::kElected:
      e["event"] = "elected";
      e["requester"] = other();
      e["request"] = tr.request_id.value_or(0);
      e["prop"] = prop;
      e["cost"] = tr.value / 1000.0;
      break;
    case wire::TraceEvent::kReplySent:
      e["event"] = "reply";
      e["requester"] = other();
      e["request"] = tr.request_id.value_or(0);
      e["prop"] = prop;
      break;
    case wire::TraceEvent::kReplyReceived:
      e["event"] = "replied";
      e["helper"] = other();
      e["request"] = tr.request_id.value_or(0);
      e["prop"] = prop;
      break;
    case wire::TraceEvent::kWaitBegin:
      e["event"] = "wait";
      e["reason"] = tr.value == 1 ? "locked" : "replies";
      break;
    case wire::TraceEvent::kWaitEnd:
      e["event"] = "wait_end";
      break;
    case wire::TraceEvent::kConfirmSent:
      e["event"] = "confirm";
      e["request"] = tr.request_id.value_or(0);
      e["props"] = props;
      break;
    case wire::TraceEvent::kConfirmReceived:
      e["event"] = "confirmed";
      e["requester"] = other();
      e["request"] = tr.request_id.value_or(0);
      break;
    case wire::TraceEvent::kUnlock:
      e["event"] = "unlock";
      e["reason"] = "confirmed";
      break;
    case wire::TraceEvent::kMode: {
      static const char* names[] = {"normal", "requesting", "locked", "broken"};
      e["event"] = "mode";
      e["mode"] = names[std::clamp(tr.value, 0, 3)];
      break;
    }
    default:
      e["event"] = wire::to_string(tr.event);
  }
  return e;
}

}  // namespace detail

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
  std::vector<std::size_t> group_of;
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (const auto& a : s.groups[g].agents) {
      ids.push_back(a.id);
      group_of.push_back(g);
    }
  RunFixture out;
  auto take = [&](std::uint32_t tick) {
    for (std::size_t i = 0; i < sim.size(); ++i)
      for (const wire::Trace& tr : sim.agent(i).traces())
        out.events.push_back(detail::convert(s, m, group_of[i], ids[i], ids, tick, tr));
  };
  take(0);  // the boot traces are still held after construction
  sim.after_tick = take;
  sim.run(ticks);
  json messages = json::object();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const auto& st = sim.agent(i).stats();
    json sent{{"request", st.sent_request + st.resent_request},
              {"bid", st.sent_bid},
              {"reply", st.sent_reply},
              {"confirm", st.sent_confirm}};
    for (const auto& [k, v] : sent.items()) messages[k] = messages.value(k, 0) + v.get<int>();
    out.events.push_back({{"tick", ticks},
                          {"t", ticks * s.run.tick},
                          {"agent", ids[i]},
                          {"event", "stats"},
                          {"sent", sent},
                          {"received", {{"all", st.received}}},
                          {"dropped", json::object()},
                          {"resent", st.resent_request}});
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
