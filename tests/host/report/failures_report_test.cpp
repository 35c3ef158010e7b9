// The report of a run with a failure (issue 6): a hand-written trace of the door team in which c1
// breaks, h1 inherits its task across the n2–a12 border, c1 is repaired and h1 returns.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "host/report/gantt_svg.h"
#include "host/report/map_svg.h"
#include "host/report/report.h"
#include "host/report/timeline.h"
#include "tests/host/report/complete.h"
#include "tests/host/verify/trace_builder.h"
#include "tests/support/process.h"

using namespace couplet;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> kinds(const report::AgentTimeline& a) {
  std::vector<std::string> out;
  for (const auto& m : a.marks) out.push_back(m.kind);
  return out;
}

const report::AgentTimeline& agent(const report::Timeline& tl, const std::string& id) {
  for (const auto& a : tl.agents)
    if (a.id == id) return a;
  FAIL("no agent " << id);
  return tl.agents.front();
}

}  // namespace

TEST_CASE("failure marks carry the trace's event names and inherited legs their model") {
  testing::TraceBuilder b(testing::door_team_json());
  testing::correct_inheritance(b);
  const auto tl = report::build_timeline(b.scenario(), testing::complete(b.scenario(), b.events()));
  const auto& c1 = agent(tl, "c1");
  const auto& h1 = agent(tl, "h1");
  // c1 broadcast its own Warning; the others only received it, which draws nothing.
  CHECK(kinds(c1) == std::vector<std::string>{"break", "warning", "repair", "return"});
  CHECK(kinds(h1) == std::vector<std::string>{"inherit", "model", "return", "model"});
  CHECK(kinds(agent(tl, "h3")).empty());
  CHECK(h1.marks[1].text == "h1 enters the collectors model to run c1's task");
  CHECK(h1.marks[3].text == "h1 is back in its own model (north_holders)");
  // Groups: 0 collectors, 1 north_holders. h1's legs from its bridge (24 s) to its return
  // bridge (52 s) run the collectors' model.
  std::size_t inherited = 0;
  for (const auto& l : h1.legs) {
    INFO("leg " << l.t0 << "–" << l.t1);
    CHECK(l.model == ((l.t1 >= 24.0 && l.t1 < 52.0) ? 0u : 1u));
    inherited += l.model == 0 ? 1 : 0;
  }
  CHECK(inherited == 17);  // the bridge to a12 and 16 steps in the collection room and hall
  CHECK(report::model_at(h1, 30.0).group == 0);
  CHECK(report::model_at(h1, 30.0).task == "c1");
  CHECK(report::model_at(h1, 60.0).group == 1);

  report::MapOptions mo;
  mo.timeline = &tl;
  const std::string map = report::map_svg(b.scenario(), mo);
  CHECK(map.find("data-agent=\"h1\" data-state=\"inheriting\" data-model=\"collectors\"") !=
        std::string::npos);
  CHECK(map.find("data-agent=\"h1\" data-state=\"normal\" data-model") == std::string::npos);
  for (const char* kind : {"break", "warning", "repair", "inherit", "model", "return"})
    CHECK(map.find("class=\"mark\" data-kind=\"" + std::string(kind) + "\"") != std::string::npos);
  const std::string gantt = report::gantt_svg(b.scenario(), tl, {});
  CHECK(gantt.find("class=\"mark\" data-kind=\"warning\" data-agent=\"c1\" data-t=\"20\"") !=
        std::string::npos);
  CHECK(gantt.find("class=\"mark\" data-kind=\"model\" data-agent=\"h1\" data-t=\"24\"") !=
        std::string::npos);
}

TEST_CASE("a restart boot returns the agent to its own model and keeps its start") {
  testing::TraceBuilder b(testing::door_team_json());
  b.boot(0, "h1", "n0");
  b.walk(0, "h1", {"n1", "n2"});
  b.bridge(3, "h1", "collectors", "c1", "a12");
  b.add(4, "h1", "crash", {{"kind", "crash"}, {"failure", nullptr}, {"region", "a12"}});
  b.boot(9, "h1", "a12", true);
  const auto tl = report::build_timeline(b.scenario(), testing::complete(b.scenario(), b.events()));
  const auto& h1 = agent(tl, "h1");
  CHECK(h1.start == *b.scenario().workspace.find("n0"));
  CHECK(report::model_at(h1, 5.0).group == 0);
  CHECK(report::model_at(h1, 9.0).group == 1);
  CHECK(report::state_at(h1, 6.0) == report::AgentState::kCrashed);
  CHECK(report::state_at(h1, 9.5) == report::AgentState::kNormal);
}

TEST_CASE("the report's summary lists each failure with its inheritance and return") {
  testing::TraceBuilder b(testing::door_team_json());
  testing::correct_inheritance(b);
  const fs::path dir = fs::temp_directory_path() / "couplet-report-failures";
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.json", std::ios::trunc) << testing::door_team_json().dump(2);
  {
    std::ofstream out(dir / "trace.jsonl", std::ios::trunc);
    for (const auto& e : testing::complete_json(b.scenario(), b.events())) out << e.dump() << "\n";
  }
  fs::remove(dir / "verify.json");
  report::write_report(dir.string(), (dir / "report.html").string());
  const std::string html = testing::read_file((dir / "report.html").string());
  CHECK(html.find("verified: 0 violations") != std::string::npos);
  const auto table = html.find("id=\"cp-failures\"");
  REQUIRE(table != std::string::npos);
  const std::string row = html.substr(table, html.find("</table>", table) - table);
  CHECK(row.find("<tr data-agent=\"c1\" data-kind=\"break\"><td class=\"text\">break of c1 at 20 "
                 "s</td><td>20</td><td class=\"text\">c1</td><td class=\"text\">h1</td><td>21</td>"
                 "<td>12.5</td><td>24</td><td>50</td><td>50</td><td>52</td><td>2</td><td>1</td>"
                 "<td>1</td><td>0</td></tr>") != std::string::npos);
  CHECK(html.find("0 protocol, 0 attributed to injected failures") != std::string::npos);

  // The same run with a failure-attributed violation: still verified, and it says why.
  auto j = verify::to_json(b.verify());
  j["violations"].push_back({{"t", 30.0},
                             {"agent", "c1"},
                             {"kind", "guard"},
                             {"from", "door:q3"},
                             {"to", "b00:q3"},
                             {"required", "o & o2"},
                             {"held", "{d, o2}"},
                             {"cause", "crash of h3 at 30 s"},
                             {"by_failure", true}});
  std::ofstream(dir / "verify.json", std::ios::trunc) << j.dump();
  report::write_report(dir.string(), (dir / "report.html").string());
  const std::string html2 = testing::read_file((dir / "report.html").string());
  CHECK(html2.find("verified: 0 protocol violations, 1 attributed to failures") !=
        std::string::npos);
  CHECK(html2.find("crash of h3 at 30 s") != std::string::npos);
  fs::remove_all(dir);
}
