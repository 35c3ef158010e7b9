// Test helper: hand-written trace lines name only what a test is about; this fills every other
// field the format requires with a neutral value (an empty string, 0, false, an enum's first
// value, null; `region` the region the agent last stood in) and reads them as typed events.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/scenario/scenario.h"
#include "host/trace/describe.h"
#include "host/trace/parse.h"

namespace couplet::testing {

inline nlohmann::json neutral(const trace::FieldInfo& f) {
  if (f.presence == trace::Presence::kNullable) return nullptr;
  if (f.type == "string") return "";
  if (f.type == "integer") return 0;
  if (f.type == "number") return 0.0;
  if (f.type == "boolean") return false;
  if (f.type == "string[]") return nlohmann::json::array();
  if (f.type == "counts") return nlohmann::json::object();
  for (const auto& e : trace::enums())
    if (e.name == f.type) return e.values.front();
  return nullptr;
}

inline std::vector<nlohmann::json> complete_json(const scenario::Scenario& s,
                                                 std::vector<nlohmann::json> lines) {
  std::map<std::string, std::string> at;  // agent → region it last stood in
  for (const auto& g : s.groups)
    for (const auto& a : g.agents) at[a.id] = s.workspace.regions[a.start].id;
  const auto described = trace::events();
  for (auto& j : lines) {
    if (!j.contains("tick")) j["tick"] = static_cast<long long>(j.value("t", 0.0) / s.run.tick);
    const std::string agent = j.value("agent", "");
    for (const auto& e : described) {
      if (e.name != j.value("event", "")) continue;
      for (const auto& f : e.fields) {
        if (j.contains(f.name) || f.presence == trace::Presence::kOptional) continue;
        j[f.name] = f.name == "region" ? nlohmann::json(at[agent]) : neutral(f);
      }
    }
    if (j.contains("region") && j["region"].is_string() && j.value("event", "") != "depart")
      at[agent] = j["region"].get<std::string>();
  }
  return lines;
}

inline std::vector<trace::Event> complete(const scenario::Scenario& s,
                                          const std::vector<nlohmann::json>& lines) {
  std::vector<trace::Event> out;
  const auto full = complete_json(s, lines);
  for (std::size_t i = 0; i < full.size(); ++i)
    out.push_back(trace::parse_event(full[i], i + 1, "hand-written trace"));
  return out;
}

}  // namespace couplet::testing
