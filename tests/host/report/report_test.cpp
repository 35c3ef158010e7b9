#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "host/report/gantt_svg.h"
#include "host/report/map_svg.h"
#include "host/report/report.h"
#include "host/report/run_data.h"
#include "host/report/style.h"
#include "host/report/timeline.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "tests/host/report/complete.h"
#include "tests/host/report/rundir.h"
#include "tests/host/report/unpack.h"
#include "tests/support/process.h"

using namespace couplet;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kDepotTicks = 800;  // 200 s of the depot: several door crossings

// A scratch folder for this process, removed when the tests end.
const fs::path& scratch_root() {
  static const struct Root {
    fs::path path = fs::temp_directory_path() / ("couplet-report-test-" + std::to_string(getpid()));
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } root;
  return root.path;
}

std::string scratch(const std::string& name) {
  const fs::path p = scratch_root() / name;
  fs::create_directories(p.parent_path());
  return p.string();
}

// One simulated depot run shared by the tests (the simulation is the slow part).
struct Depot {
  std::string dir;
  testing::RunFixture run;
  scenario::Scenario scenario;
  std::string html;
  std::string map_svg, gantt_svg;  // the pictures of `couplet report --svg`
  json scenario_json;
};

const Depot& depot() {
  static const Depot d = [] {
    Depot x;
    x.dir = scratch("depot");
    x.run = testing::write_rundir(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json",
                                  kDepotTicks, x.dir);
    x.scenario = scenario::load_scenario(x.dir + "/scenario.json");
    report::write_report(x.dir, x.dir + "/report.html");
    x.html = testing::read_file(x.dir + "/report.html");
    report::write_svgs(x.dir, x.dir + "/svg");
    x.map_svg = testing::read_file(x.dir + "/svg/map.svg");
    x.gantt_svg = testing::read_file(x.dir + "/svg/gantt.svg");
    std::ifstream in(x.dir + "/scenario.json");
    x.scenario_json = json::parse(in);
    return x;
  }();
  return d;
}

std::string attr_value(const std::string& id) {
  return "\"" + report::xml_escape(id) + "\"";
}

struct Seg {
  std::string state;
  double t0, t1;
  std::string fill;
  bool operator==(const Seg&) const = default;
};

// The Gantt chart's segments per agent, read back from the SVG text.
std::map<std::string, std::vector<Seg>> gantt_segments(const std::string& svg) {
  static const std::regex re(
      "<rect class=\"seg\" data-agent=\"([^\"]+)\" data-state=\"([^\"]+)\" data-t0=\"([^\"]+)\" "
      "data-t1=\"([^\"]+)\"[^>]*fill=\"([^\"]+)\"");
  std::map<std::string, std::vector<Seg>> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it)
    out[(*it)[1]].push_back({(*it)[2], std::stod((*it)[3]), std::stod((*it)[4]), (*it)[5]});
  return out;
}

// The Gantt chart's segments per agent as the page's script reads them from its data (state
// names and colours from the data's tables).
std::map<std::string, std::vector<Seg>> page_segments(const std::string& html) {
  const json d = testing::page_data(html);
  std::map<std::string, std::vector<Seg>> out;
  const auto u = testing::unpack(d);
  for (std::size_t i = 0; i < u.agents.size(); ++i)
    for (const auto& s : u.agents[i].segs) {
      const std::string fill = s.state == 0 ? d["agents"][i]["color"] : d["states"][s.state][1];
      out[u.agents[i].id].push_back({d["states"][s.state][0], s.t0, s.t1, fill});
    }
  return out;
}

// The instants at which an agent's mode changes, straight from the trace: the mode after the
// last event of an instant differs from the mode before it.
std::map<std::string, std::vector<double>> mode_changes(const std::vector<json>& events) {
  std::map<std::string, std::string> mode;
  std::map<std::string, std::string> before;
  std::map<std::string, double> at;
  std::map<std::string, std::vector<double>> out;
  auto settle = [&](const std::string& a) {
    if (at.count(a) && before[a] != mode[a]) out[a].push_back(at[a]);
  };
  for (const auto& e : events) {
    const std::string a = e.value("agent", "");
    const double t = e["t"].get<double>();
    if (!mode.count(a)) mode[a] = "normal";
    if (!at.count(a) || at[a] != t) {
      settle(a);
      at[a] = t;
      before[a] = mode[a];
    }
    if (e["event"] == "mode") mode[a] = e["mode"].get<std::string>();
  }
  for (const auto& [a, m] : mode) settle(a);
  return out;
}

std::string write_trace(const std::string& dir, const std::vector<std::string>& lines,
                        const std::string& config = "door-small.json") {
  fs::create_directories(dir);
  fs::copy_file(std::string(COUPLET_SOURCE_DIR) + "/configs/" + config, dir + "/scenario.json",
                fs::copy_options::overwrite_existing);
  std::ofstream out(dir + "/trace.jsonl");
  for (const auto& l : lines) out << l << "\n";
  return dir;
}

}  // namespace

TEST_CASE("the report draws every region and every agent of the depot") {
  const Depot& d = depot();
  const std::string& html = d.html;
  for (const auto& r : d.scenario.workspace.regions) {
    INFO(r.id);
    CHECK(html.find("class=\"region\" data-region=" + attr_value(r.id)) != std::string::npos);
  }
  for (const auto& g : d.scenario.groups) {
    CHECK(html.find("class=\"tint\" data-group=" + attr_value(g.name)) != std::string::npos);
    for (const auto& a : g.agents) {
      INFO(a.id);
      const std::string id = attr_value(a.id);
      CHECK(html.find("class=\"cp-agent\" data-agent=" + id) != std::string::npos);  // replay
      CHECK(html.find("class=\"start\" data-agent=" + id) != std::string::npos);
      CHECK(d.map_svg.find("class=\"path\" data-agent=" + id) != std::string::npos);
      CHECK(html.find("class=\"segs\" data-agent=" + id) != std::string::npos);  // Gantt row
      CHECK(html.find("<tr data-agent=" + id) != std::string::npos);  // live and summary rows
    }
  }
  // Every belt cell drawn as belt, every labelled region marked.
  std::size_t belts = 0;
  for (const auto& r : d.scenario.workspace.regions)
    if (std::find(r.labels.begin(), r.labels.end(), "b") != r.labels.end()) {
      ++belts;
      CHECK(html.find("class=\"belt\" data-region=" + attr_value(r.id)) != std::string::npos);
    }
  CHECK(belts == 15);
  for (const char* l : {"g", "r", "d", "o", "o2", "t1", "t2", "t3", "t4", "t5", "t6", "m1", "m2",
                        "m3", "m4", "m5", "m6"}) {
    INFO(l);
    CHECK(html.find("data-labels=\"" + std::string(l) + "\"") != std::string::npos);
  }
}

TEST_CASE("Gantt segment boundaries are the trace's state changes") {
  const Depot& d = depot();
  const auto segs = gantt_segments(d.gantt_svg);
  const auto changes = mode_changes(d.run.events);
  std::size_t checked = 0;
  for (const auto& g : d.scenario.groups)
    for (const auto& a : g.agents) {
      INFO(a.id);
      REQUIRE(segs.count(a.id));
      const auto& s = segs.at(a.id);
      CHECK(s.front().t0 == 0.0);
      CHECK(s.back().t1 == doctest::Approx(d.run.duration));
      std::vector<double> bounds;
      for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        CHECK(s[k].t1 == s[k + 1].t0);
        CHECK(s[k].state != s[k + 1].state);
        bounds.push_back(s[k].t1);
      }
      const auto it = changes.find(a.id);
      const std::vector<double> expected = it == changes.end() ? std::vector<double>{} : it->second;
      CHECK(bounds == expected);
      checked += bounds.size();
    }
  CHECK(checked > 10);  // the run has collaborations to show
}

TEST_CASE("segments, paths and markers are coloured by state") {
  const Depot& d = depot();
  std::map<std::string, std::string> group_colour;  // agent → its group's colour
  for (const auto& g : d.scenario_json["groups"])
    for (const auto& a : g["agents"]) group_colour[a["id"]] = g["color"];
  const std::map<std::string, std::string> fixed{{"requesting", "#1f6fd1"},
                                                 {"locked", "#1b1b1b"},
                                                 {"broken", "#ff7f0e"},
                                                 {"inheriting", "#9b4dca"},
                                                 {"crashed", "#7a7a7a"}};
  std::set<std::string> seen;
  for (const auto& [agent, list] : gantt_segments(d.gantt_svg))
    for (const auto& s : list) {
      INFO(agent << " " << s.state);
      seen.insert(s.state);
      CHECK(s.fill == (s.state == "normal" ? group_colour.at(agent) : fixed.at(s.state)));
    }
  CHECK(seen.count("normal"));
  CHECK(seen.count("requesting"));
  CHECK(seen.count("locked"));
  static const std::regex path_re(
      "<polyline class=\"path\" data-agent=\"([^\"]+)\" data-state=\"([^\"]+)\" "
      "stroke=\"([^\"]+)\"");
  std::size_t paths = 0;
  for (auto it = std::sregex_iterator(d.map_svg.begin(), d.map_svg.end(), path_re);
       it != std::sregex_iterator(); ++it, ++paths) {
    const std::string state = (*it)[2];
    CHECK((*it)[3] == (state == "normal" ? group_colour.at((*it)[1]) : fixed.at(state)));
  }
  CHECK(paths > d.scenario.agent_count());
  // The replay's state colours, as the page's script reads them.
  const json data = testing::page_data(d.html);
  REQUIRE(data.is_object());
  for (const auto& st : data["states"])
    if (st[0] != "normal") CHECK(st[1] == fixed.at(st[0]));
  for (const auto& a : data["agents"]) CHECK(a["color"] == group_colour.at(a["id"]));
  for (const auto& g : d.scenario_json["groups"]) {
    bool listed = false;
    for (const auto& dg : data["groups"])
      listed = listed || (dg[0] == g["name"] && dg[1] == g["color"]);
    CHECK(listed);
  }
  // The page's Gantt bars: one path per agent and state, in that state's colour.
  static const std::regex bars_re(
      "<path class=\"segs\" data-agent=\"([^\"]+)\" data-state=\"([^\"]+)\" fill=\"([^\"]+)\"");
  std::size_t bars = 0;
  for (auto it = std::sregex_iterator(d.html.begin(), d.html.end(), bars_re);
       it != std::sregex_iterator(); ++it, ++bars) {
    const std::string state = (*it)[2];
    CHECK((*it)[3] == (state == "normal" ? group_colour.at((*it)[1]) : fixed.at(state)));
  }
  CHECK(bars >= d.scenario.agent_count());
}

TEST_CASE("the report fetches nothing: no external URL anywhere in the page") {
  const std::string& html = depot().html;
  CHECK(html.find("http:") == std::string::npos);
  CHECK(html.find("https:") == std::string::npos);
  CHECK(html.find("//") == std::string::npos);  // no protocol-relative src/href either
  CHECK(html.find("src=") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  static const std::regex url_re("url\\((?!#)");
  CHECK_FALSE(std::regex_search(html, url_re));
  CHECK(html.find("<script>") != std::string::npos);  // the replay's script is inline
}

TEST_CASE("the summary shows deliveries, waiting and locked time, requests and messages") {
  const Depot& d = depot();
  const json& v = d.run.verify;
  CHECK(v["ok"] == true);
  CHECK(d.html.find("verified: 0 violations") != std::string::npos);
  std::size_t deliveries = 0;
  for (const auto& a : v["agents"]) {
    const std::string id = a["id"];
    INFO(id);
    const auto row = d.html.find("<tr data-agent=\"" + id + "\"><td class=\"text\">" + id);
    REQUIRE(row != std::string::npos);
    const std::string cells = d.html.substr(row, d.html.find("</tr>", row) - row);
    CHECK(cells.find("<td>" + std::to_string(a["accepting_visits"].get<int>()) + "</td>") !=
          std::string::npos);
    CHECK(cells.find("<td>" + format_number(a["locked_time"].get<double>(), 1) + "</td>") !=
          std::string::npos);
    deliveries += a["accepting_visits"].get<std::size_t>();
  }
  CHECK(deliveries > 0);
  for (const auto& [type, n] : v["messages"].items())
    CHECK(d.html.find("<td class=\"text\">" + type + "</td><td>" + std::to_string(n.get<int>())) !=
          std::string::npos);
  CHECK(v["messages"].value("reply", 0) > 0);

  // Without verify.json the same numbers are computed from the trace.
  const std::string bare = scratch("bare");
  fs::create_directories(bare);
  for (const char* f : {"scenario.json", "trace.jsonl", "summary.json"})
    fs::copy_file(d.dir + "/" + f, bare + "/" + f, fs::copy_options::overwrite_existing);
  report::write_report(bare, bare + "/report.html");
  const std::string html = testing::read_file(bare + "/report.html");
  CHECK(html.find("computed from the trace") != std::string::npos);
  CHECK(d.html.find("computed from the trace") == std::string::npos);
  auto table = [](const std::string& h) {
    const auto a = h.find("<table class=\"data\" id=\"cp-summary\">");
    return h.substr(a, h.find("</table>", a) - a);
  };
  CHECK(table(html) == table(d.html));
}

TEST_CASE("a violation in verify.json shows as the verdict") {
  const Depot& d = depot();
  const std::string dir = scratch("violated");
  fs::create_directories(dir);
  for (const char* f : {"scenario.json", "trace.jsonl"})
    fs::copy_file(d.dir + "/" + f, dir + "/" + f, fs::copy_options::overwrite_existing);
  json v = d.run.verify;
  v["ok"] = false;
  v["violations"].push_back({{"t", 12.5},
                             {"agent", "c1"},
                             {"kind", "guard"},
                             {"from", "c5_7:q1"},
                             {"to", "d:q2"},
                             {"required", "o & o2"},
                             {"held", "{o}"},
                             {"cause", "protocol"}});
  std::ofstream(dir + "/verify.json") << v.dump();
  report::write_report(dir, dir + "/report.html");
  const std::string html = testing::read_file(dir + "/report.html");
  CHECK(html.find("violated: 1 violation<") != std::string::npos);
  CHECK(html.find("id=\"cp-violations\"") != std::string::npos);
  CHECK(html.find("<td class=\"text\">o &amp; o2</td>") != std::string::npos);
}

TEST_CASE("positions interpolate linearly between depart and arrive") {
  const auto s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json");
  const std::string agent = s.groups[0].agents[0].id;
  const auto start = s.groups[0].agents[0].start;
  scenario::RegionId next = 0;
  for (const auto& e : s.workspace.edges)
    if (e.from == start || e.to == start) next = e.from == start ? e.to : e.from;
  const std::string a_id = s.workspace.regions[start].id, b_id = s.workspace.regions[next].id;
  const std::vector<trace::Event> ev{
      {0, 0.0, agent, trace::Boot{a_id, 0, 0u, trace::Mode::kNormal, s.groups[0].name, false}},
      {2, 1.0, agent, trace::Depart{a_id, b_id, 0, 1u}},
      {6, 3.0, agent, trace::Arrive{b_id, 1, 0u, false}},
      {10, 5.0, agent, trace::Wait{b_id, 1, wire::WaitReason::kReplies}}};
  const auto tl = report::build_timeline(s, ev);
  const auto& a = tl.agents[0];
  REQUIRE(a.legs.size() == 1);
  const Eigen::Vector2d pa = s.workspace.regions[start].pos, pb = s.workspace.regions[next].pos;
  CHECK((report::position_at(a, s.workspace, 0.5) - pa).norm() < 1e-9);  // before departing
  CHECK((report::position_at(a, s.workspace, 1.0) - pa).norm() < 1e-9);
  CHECK((report::position_at(a, s.workspace, 2.0) - (pa + pb) / 2).norm() < 1e-9);
  CHECK((report::position_at(a, s.workspace, 2.5) - (pa + 0.75 * (pb - pa))).norm() < 1e-9);
  CHECK((report::position_at(a, s.workspace, 4.0) - pb).norm() < 1e-9);  // at rest
  CHECK(tl.duration == 5.0);
}

TEST_CASE("links and Fig. 3 labels follow elected, reply, replied and confirm") {
  const auto s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json");
  const std::string r = s.groups[0].agents[0].id, h1 = s.groups[1].agents[0].id,
                    h2 = s.groups[2].agents[0].id;
  auto e = [](double t, const std::string& a, const std::string& ev) {
    return json{{"t", t}, {"agent", a}, {"event", ev}};
  };
  std::vector<json> ev{
      e(1, r, "request"),    e(1, r, "mode"),    e(2, h1, "elected"), e(2, h1, "mode"),
      e(2, h2, "elected"),   e(2, h2, "mode"),   e(4, h1, "reply"),   e(4, r, "replied"),
      e(5, h2, "reply"),     e(5, r, "replied"), e(8, r, "confirm"),  e(8, r, "mode"),
      e(9, h1, "confirmed"), e(9, h1, "unlock"), e(9, h1, "mode"),    e(10, h2, "unlock"),
      e(10, h2, "mode"),     e(12, r, "wait"),
  };
  ev[0]["request"] = 7;
  ev[1]["mode"] = "requesting";
  for (int k : {2, 4}) {
    ev[k]["requester"] = r;
    ev[k]["request"] = 7;
  }
  ev[3]["mode"] = ev[5]["mode"] = "locked";
  ev[6]["requester"] = r;
  ev[7]["helper"] = h1;
  ev[8]["requester"] = r;
  ev[9]["helper"] = h2;
  for (int k : {6, 7, 8, 9, 12}) ev[k]["request"] = 7;
  ev[10]["request"] = 7;
  ev[11]["mode"] = ev[14]["mode"] = ev[16]["mode"] = "normal";
  ev[12]["requester"] = r;
  const auto tl = report::build_timeline(s, testing::complete(s, ev));
  REQUIRE(tl.engagements.size() == 2);
  for (const auto& g : tl.engagements) {
    INFO(g.helper);
    CHECK(g.requester == r);
    CHECK(g.t0 == 2.0);
    CHECK(g.t_reply == (g.helper == h1 ? 4.0 : 5.0));
    CHECK(g.t1 == 8.0);  // the requester's Confirm releases both
  }
  // Gantt: requesting [1, 8) labelled with both helpers; each helper locked [2, 9|10) for r.
  const auto& ra = tl.agents[0];
  REQUIRE(ra.segments.size() == 3);
  CHECK(ra.segments[1].state == report::AgentState::kRequesting);
  CHECK(ra.segments[1].t0 == 1.0);
  CHECK(ra.segments[1].t1 == 8.0);
  CHECK(ra.segments[1].partners == std::vector<std::string>{h1, h2});
  const auto& ha = tl.agents[1];
  REQUIRE(ha.segments.size() == 3);
  CHECK(ha.segments[1].state == report::AgentState::kLocked);
  CHECK(ha.segments[1].t1 == 9.0);
  CHECK(ha.segments[1].partners == std::vector<std::string>{r});
  const std::string svg = report::gantt_svg(s, tl, {});
  CHECK(svg.find("class=\"seg-label\" data-agent=\"" + h1 + "\" data-t=\"2\"") !=
        std::string::npos);
  CHECK(svg.find(">" + h1 + "," + h2 + "</text>") != std::string::npos);
  CHECK(svg.find("class=\"tie\" data-requester=\"" + r + "\" data-helper=\"" + h2) !=
        std::string::npos);
}

TEST_CASE("failures, repairs, inheritance and returns are marked and coloured") {
  const auto s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json");
  const std::string c = s.groups[0].agents[0].id, k = s.groups[1].agents[0].id;
  std::vector<json> ev{
      {{"t", 0}, {"agent", c}, {"event", "boot"}},
      {{"t", 3}, {"agent", c}, {"event", "break"}, {"kind", "break"}},
      {{"t", 3}, {"agent", c}, {"event", "mode"}, {"mode", "broken"}},
      {{"t", 4}, {"agent", k}, {"event", "inherit"}, {"failed", c}, {"model", "collectors"}},
      {{"t", 9}, {"agent", c}, {"event", "repair"}},
      {{"t", 9}, {"agent", c}, {"event", "mode"}, {"mode", "normal"}},
      {{"t", 10},
       {"agent", k},
       {"event", "return"},
       {"role", "inheritor"},
       {"model", "north_holders"}},
      {{"t", 12}, {"agent", c}, {"event", "crash"}},
  };
  const auto tl = report::build_timeline(s, testing::complete(s, ev));
  const auto& ca = tl.agents[0];
  REQUIRE(ca.segments.size() == 4);
  CHECK(ca.segments[1].state == report::AgentState::kBroken);
  CHECK(ca.segments[1].t0 == 3.0);
  CHECK(ca.segments[1].t1 == 9.0);
  CHECK(ca.segments[3].state == report::AgentState::kCrashed);
  const auto& ka = tl.agents[1];
  REQUIRE(ka.segments.size() == 3);
  CHECK(ka.segments[1].state == report::AgentState::kInheriting);
  CHECK(ka.segments[1].t0 == 4.0);
  CHECK(ka.segments[1].t1 == 10.0);
  const std::string svg = report::gantt_svg(s, tl, {});
  for (const char* kind : {"break", "repair", "crash"})
    CHECK(svg.find("class=\"mark\" data-kind=\"" + std::string(kind) + "\" data-agent=\"" + c) !=
          std::string::npos);
  for (const char* kind : {"inherit", "return"})
    CHECK(svg.find("class=\"mark\" data-kind=\"" + std::string(kind) + "\" data-agent=\"" + k) !=
          std::string::npos);
  CHECK(svg.find("data-state=\"broken\" data-t0=\"3\" data-t1=\"9\"") != std::string::npos);
  CHECK(svg.find("data-state=\"inheriting\" data-t0=\"4\" data-t1=\"10\"") != std::string::npos);
  CHECK(svg.find("fill=\"#9b4dca\"") != std::string::npos);
  report::MapOptions mo;
  mo.timeline = &tl;
  const std::string map = report::map_svg(s, mo);
  CHECK(map.find("class=\"mark\" data-kind=\"break\"") != std::string::npos);
  CHECK(map.find("class=\"mark\" data-kind=\"inherit\"") != std::string::npos);
}

TEST_CASE("couplet report: bad run directories exit 2 with one clear message") {
  const std::string missing = scratch("no-such-run");
  auto r = testing::couplet("report " + missing);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(missing + ": no such run directory") != std::string::npos);

  const std::string file = scratch("plain-file");
  std::ofstream(file) << "x";
  r = testing::couplet("report " + file);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("not a directory") != std::string::npos);

  const std::string empty = scratch("empty-run");
  fs::create_directories(empty);
  r = testing::couplet("report " + empty);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(empty + "/scenario.json: missing") != std::string::npos);

  struct Case {
    std::vector<std::string> lines;
    std::string message;
  };
  // A line the format accepts, and the same with one field replaced.
  const std::string accept =
      R"({"tick":0,"t":0.0,"agent":"c1","event":"accept","region":"a10","state":0})";
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string l = accept;
    l.replace(l.find(from), from.size(), to);
    return l;
  };
  const std::vector<Case> cases{
      {{}, "trace.jsonl: no events"},
      {{accept, "{not json"}, "trace.jsonl:2: not valid JSON"},
      {{R"([1,2])"}, "trace.jsonl:1: expected a JSON object"},
      {{with(R"("t":0.0,)", "")}, R"(trace.jsonl:1: no "t" field)"},
      {{with(R"("t":0.0)", R"("t":-1)")}, "trace.jsonl:1: /t: expected a time"},
      {{with(R"("event":"accept",)", "")}, R"(trace.jsonl:1: no "event" field)"},
      {{with(R"("event":"accept")", R"("event":"teleport")")},
       R"(trace.jsonl:1: unknown event "teleport")"},
      {{with(R"("agent":"c1")", R"("agent":"zz")")}, "trace.jsonl:1: /agent: 'zz' is not an agent"},
      {{with(R"("region":"a10")", R"("region":"nowhere")")},
       "trace.jsonl:1: /region: expected a region id"},
      {{R"({"tick":0,"t":0.0,"agent":"c1","event":"replied","region":"a10","state":0,)"
        R"("helper":"h1","request":"x","prop":"o"})"},
       "trace.jsonl:1: replied/request: expected an integer >= 0"},
      {{R"({"tick":0,"t":0.0,"agent":"c1","event":"arrive","region":"a10","state":0,)"
        R"("accepting":"yes"})"},
       "trace.jsonl:1: arrive/accepting: expected true or false"},
      {{with(R"("t":0.0)", R"("t":2.0)"), with(R"("t":0.0)", R"("t":1.0)")},
       "trace.jsonl:2: /t: 1.000000 is before this agent's previous event"},
      {{R"({"tick":0,"t":0.0,"agent":"c1","event":"stats","sent":[1],"received":{},)"
        R"("dropped":{},"resent":0})"},
       "trace.jsonl:1: stats/sent: expected an object of counts"},
  };
  int n = 0;
  for (const auto& c : cases) {
    const std::string dir = write_trace(scratch("bad-" + std::to_string(n++)), c.lines);
    r = testing::couplet("report " + dir);
    INFO(c.message << " / " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir + "/report.html"));
  }

  // A verify.json that is not what couplet verify writes.
  const std::string dir = write_trace(scratch("bad-verify"), {accept});
  std::ofstream(dir + "/verify.json") << R"({"ok": "yes"})";
  r = testing::couplet("report " + dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("verify.json: not what couplet verify writes") != std::string::npos);
  std::ofstream(dir + "/verify.json") << "{";
  r = testing::couplet("report " + dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("verify.json: not valid JSON") != std::string::npos);
}

TEST_CASE("couplet report writes the HTML, --svg the pictures, --png renders or says why not") {
  const Depot& d = depot();
  const std::string out = scratch("cli/out.html");
  const std::string svgdir = scratch("cli/svg");
  auto r = testing::couplet("report " + d.dir + " -o " + out + " --svg " + svgdir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("report: " + out) != std::string::npos);
  CHECK(testing::read_file(out).rfind("<!DOCTYPE html>", 0) == 0);
  const std::string map = testing::read_file(svgdir + "/map.svg");
  const std::string gantt = testing::read_file(svgdir + "/gantt.svg");
  CHECK(map.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
  CHECK(map.find("class=\"path\"") != std::string::npos);
  CHECK(map.find("class=\"link\"") != std::string::npos);
  CHECK(map.find("class=\"legend\"") != std::string::npos);
  CHECK(map.find("cp-agent-layer") == std::string::npos);  // no replay parts in a picture
  CHECK(gantt_segments(gantt).size() == d.scenario.agent_count());
  CHECK(gantt_segments(gantt) == page_segments(d.html));

  r = testing::couplet("report " + d.dir + " -o " + scratch("cli/png.html") + " --svg " +
                       scratch("cli/png") + " --png");
  if (report::png_renderer().empty()) {
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("rsvg-convert is not installed") != std::string::npos);
  } else {
    REQUIRE(r.exit_code == 0);
    for (const char* f : {"map.png", "gantt.png"}) {
      const std::string png = testing::read_file(scratch("cli/png/") + f);
      CHECK(png.size() > 1000);
      CHECK(png.rfind("\x89PNG", 0) == 0);
    }
  }
  // With no renderer on PATH the message says so.
  r = testing::run("PATH=/nonexistent " + std::string(COUPLET_CLI) + " report " + d.dir + " -o " +
                   scratch("cli/nopng.html") + " --png");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("PNG rendering is unavailable") != std::string::npos);
  CHECK_FALSE(fs::exists(scratch("cli/nopng.html")));

  r = testing::couplet("report " + d.dir + " -o /nonexistent-dir/x.html");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/nonexistent-dir/x.html: cannot be written") != std::string::npos);
}

TEST_CASE("couplet check --svg draws the workspace before any run (Fig. 1)") {
  const std::string out = scratch("check/warehouse.svg");
  fs::create_directories(fs::path(out).parent_path());
  auto r = testing::couplet("check " + std::string(COUPLET_SOURCE_DIR) +
                            "/configs/warehouse.json --svg " + out);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("map: " + out) != std::string::npos);
  const std::string svg = testing::read_file(out);
  const auto s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json");
  for (const auto& reg : s.workspace.regions)
    CHECK(svg.find("data-region=" + attr_value(reg.id)) != std::string::npos);
  for (const auto& g : s.groups) {
    CHECK(svg.find("class=\"tint\" data-group=" + attr_value(g.name) + " fill=\"" + g.color) !=
          std::string::npos);
    for (const auto& a : g.agents)
      CHECK(svg.find("class=\"start\" data-agent=" + attr_value(a.id)) != std::string::npos);
  }
  CHECK(svg.find("class=\"path\"") == std::string::npos);  // nothing has run yet
  CHECK(svg.find("data-count=\"" + std::to_string(s.workspace.edges.size()) + "\"") !=
        std::string::npos);

  // A grid map: every blocked cell drawn.
  const std::string grid = scratch("check/depot-small.svg");
  r = testing::couplet("check " + std::string(COUPLET_SOURCE_DIR) +
                       "/configs/depot-small.json --json --svg " + grid);
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.out)["name"] == "depot-small");  // --json stays machine-readable
  const auto gs =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/depot-small.json");
  std::size_t blocked = 0;
  for (const auto& row : gs.workspace.blocked) blocked += std::count(row.begin(), row.end(), true);
  CHECK(blocked > 0);
  CHECK(testing::read_file(grid).find("class=\"blocked\" data-cells=\"" + std::to_string(blocked) +
                                      "\"") != std::string::npos);

  r = testing::couplet("check " + std::string(COUPLET_SOURCE_DIR) +
                       "/configs/warehouse.json --svg /nonexistent-dir/m.svg");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("cannot be written") != std::string::npos);
}
