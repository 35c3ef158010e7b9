// `couplet run` end to end on the shipped depot: deploy, run as processes, verify; and its usage
// errors.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace ct = couplet::testing;

using nlohmann::json;

namespace {

std::string rundir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-cli-run-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("couplet run on the depot delivers, verifies and repeats itself byte for byte") {
  const std::string a = rundir("depot-a"), b = rundir("depot-b");
  const std::string args =
      std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json --ticks 1200 -q";
  const auto r = ct::couplet("run " + args + " -o " + a);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("run: ok, lockstep, 1200 ticks") == 0);
  CHECK(r.out.find("verification: OK (0 violations") != std::string::npos);
  for (const char* f : {"trace.jsonl", "summary.json", "verify.json", "scenario.json"})
    CHECK(std::filesystem::exists(std::filesystem::path(a) / f));
  const json summary = json::parse(ct::read_file(a + "/summary.json"));
  CHECK(summary["scenario"] == "depot");
  CHECK(summary["ticks"] == 1200);
  std::size_t collectors = 0;
  for (const auto& agent : summary["agents"]) {
    CHECK(agent["exit"] == "ok");
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    CHECK(agent["allocations_after_boot"].is_null());  // the sanitizer's allocator: no count
#else
    CHECK(agent["allocations_after_boot"] == 0);
#endif
    if (agent["group"] == "collectors") {
      ++collectors;
      CHECK(agent["deliveries"].get<int>() >= 3);
    }
  }
  CHECK(collectors == 4);
  const json verify = json::parse(ct::read_file(a + "/verify.json"));
  CHECK(verify["ok"] == true);
  CHECK(verify["locked_at_end"].get<int>() <= 2);

  const auto again = ct::couplet("run " + args + " -o " + b);
  REQUIRE(again.exit_code == 0);
  CHECK(ct::read_file(a + "/trace.jsonl") == ct::read_file(b + "/trace.jsonl"));
}

TEST_CASE("couplet run --json prints the run and verification summaries") {
  const std::string d = rundir("json");
  const auto r = ct::couplet("run " + std::string(COUPLET_SOURCE_DIR) +
                             "/configs/door-small.json --ticks 50 --json -o " + d);
  REQUIRE(r.exit_code == 0);
  const json out = json::parse(r.out);
  CHECK(out["run"]["ok"] == true);
  CHECK(out["run"]["ticks"] == 50);
  CHECK(out["verify"]["ok"] == true);
}

TEST_CASE("couplet run refuses bad options with exit code 2") {
  const std::string cfg = std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json";
  const std::string d = rundir("usage");
  auto r = ct::couplet("run " + cfg + " -o " + d + " --clock sideways");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "couplet run: --clock must be lockstep or realtime, not 'sideways'\n");
  r = ct::couplet("run " + cfg + " -o " + d + " --ticks 5 --duration 3");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "couplet run: give --ticks or --duration, not both\n");
  r = ct::couplet("run " + cfg + " -o " + d + " --ticks 0");
  CHECK(r.exit_code == 2);
  r = ct::couplet("run " + cfg + " -o " + d + " --clock realtime --scale 0");
  CHECK(r.exit_code == 2);
  r = ct::couplet("run /nonexistent/scenario.json -o " + d);
  CHECK(r.exit_code == 2);
  r = ct::couplet("run --help");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("couplet run SCENARIO -o RUNDIR") != std::string::npos);
}

TEST_CASE("couplet run --fail/--repair on the depot: the schedule is run and recorded") {
  const std::string d = rundir("depot-break");
  const auto r = ct::couplet("run " + std::string(COUPLET_SOURCE_DIR) +
                             "/configs/warehouse.json --ticks 400 -q --no-report -o " + d +
                             " --fail c2@30:break --repair c2@60");
  INFO(r.out << r.err);
  const json scenario = json::parse(ct::read_file(d + "/scenario.json"));
  CHECK(scenario["failures"].dump() ==
        R"([{"agent":"c2","at":30.0,"kind":"break","repair_at":60.0}])");
  const json summary = json::parse(ct::read_file(d + "/summary.json"));
  CHECK(summary["ok"] == true);
  CHECK(summary["ticks"] == 400);
  REQUIRE(summary["failures"].size() == 1);
  CHECK(summary["failures"][0]["tick"] == 120);  // tick 0.25 s
  CHECK(summary["failures"][0]["repair_tick"] == 240);
  for (const auto& agent : summary["agents"]) CHECK(agent["exit"] == "ok");
  // c2 traced the Break and the Repair at the ticks they preceded, and warned the others.
  std::vector<json> mine;
  std::size_t warned = 0;
  const std::string trace = ct::read_file(d + "/trace.jsonl");
  for (std::size_t at = 0; at < trace.size();) {
    const std::size_t nl = trace.find('\n', at);
    const json e = json::parse(trace.substr(at, nl - at));
    if (e["agent"] == "c2" && (e["event"] == "break" || e["event"] == "repair")) mine.push_back(e);
    if (e["event"] == "warning" && e["failed"] == "c2" && e["sent"] == false) ++warned;
    at = nl + 1;
  }
  REQUIRE(mine.size() == 2);
  CHECK(mine[0]["event"] == "break");
  CHECK(mine[0]["tick"] == 120);
  CHECK(mine[1]["event"] == "repair");
  CHECK(mine[1]["tick"] == 240);
  CHECK(mine[1]["kind"] == "break");
  CHECK(warned == 14);  // every agent learns of it once, c2 included
  // The copy in the run directory is a loadable scenario with the schedule in it.
  const auto check = ct::couplet("check " + d + "/scenario.json");
  CHECK(check.exit_code == 0);
}

TEST_CASE("couplet run with a crash: killed at its tick, the run completes, summary says so") {
  const std::string d = rundir("door-crash");
  const auto r = ct::couplet("run " + std::string(COUPLET_SOURCE_DIR) +
                             "/configs/door-small.json --ticks 60 -q --no-report -o " + d +
                             " --fail h2@7:crash");
  INFO(r.out << r.err);
  CHECK(r.out.find("run: ok, lockstep, 60 ticks") == 0);
  const json summary = json::parse(ct::read_file(d + "/summary.json"));
  CHECK(summary["ok"] == true);
  CHECK(summary["errors"].empty());
  CHECK(
      summary["failures"].dump() ==
      R"([{"agent":"h2","at":7.0,"kind":"crash","repair_at":null,"repair_tick":null,"tick":14}])");
  for (const auto& agent : summary["agents"])
    CHECK(agent["exit"] == (agent["id"] == "h2" ? "crashed (injected)" : "ok"));
  std::size_t crash_lines = 0;
  const std::string trace = ct::read_file(d + "/trace.jsonl");
  for (std::size_t at = 0; at < trace.size();) {
    const std::size_t nl = trace.find('\n', at);
    const json e = json::parse(trace.substr(at, nl - at));
    if (e["event"] == "crash") {
      ++crash_lines;
      CHECK(e["agent"] == "h2");
      CHECK(e["tick"] == 14);
    }
    if (e["agent"] == "h2") CHECK(e["tick"].get<int>() <= 14);
    at = nl + 1;
  }
  CHECK(crash_lines == 1);
}

TEST_CASE("couplet run refuses bad failure flags with exit code 2 and one line") {
  const std::string cfg = std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json";
  const std::string d = rundir("bad-fail");
  const auto err = [&](const std::string& flags) {
    const auto r = ct::couplet("run " + cfg + " -o " + d + " --ticks 50 " + flags);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    return r.err;
  };
  CHECK(err("--fail h1") ==
        "couplet run: --fail 'h1': expected AGENT@SECONDS[:break|crash], e.g. c2@120:crash\n");
  CHECK(err("--fail h1@3:melt") ==
        "couplet run: --fail 'h1@3:melt': expected the kind break or crash after ':', got "
        "'melt'\n");
  CHECK(err("--fail zz@3") == "couplet run: --fail zz@3: unknown agent 'zz'\n");
  CHECK(err("--fail h1@30") ==
        "couplet run: --fail h1@30: the failure at 30 s is after the end of the run (the run "
        "ends at 25 s, tick 50)\n");
  CHECK(err("--fail h1@10 --repair h1@5") ==
        "couplet run: --repair h1@5: h1 has no failure before 5 s without a repair\n");
  CHECK(err("--fail h1@10 --fail h1@12:crash") ==
        "couplet run: --fail h1@12:crash: the failure of h1 at 12 s overlaps its failure at 10 "
        "s (never repaired); expected each failure to start after the previous one's repair "
        "tick\n");
  CHECK(err("--chaos 3").find("couplet run: --chaos 3: the scenario has 3 agents") == 0);
  CHECK(err("--chaos-events 4") == "couplet run: --chaos-events needs --chaos SEED\n");
  CHECK(err("--chaos 1 --chaos-events 0") ==
        "couplet run: --chaos-events must be between 1 and 1000000\n");
  CHECK_FALSE(std::filesystem::exists(d + "/trace.jsonl"));  // nothing ran
  const auto help = ct::couplet("run --help");
  for (const char* s : {"--fail", "--repair", "--chaos", "--chaos-events", "ceil(T / tick)"})
    CHECK(help.out.find(s) != std::string::npos);
}

TEST_CASE("couplet run --chaos on the depot: the same seed gives the same schedule") {
  const std::string a = rundir("chaos-a"), b = rundir("chaos-b");
  const std::string args = "run " + std::string(COUPLET_SOURCE_DIR) +
                           "/configs/warehouse.json --ticks 1200 -q --no-report --chaos 11 "
                           "--chaos-events 4 --fail c1@10:break --repair c1@40 -o ";
  const auto ra = ct::couplet(args + a);
  INFO(ra.out << ra.err);
  const json sa = json::parse(ct::read_file(a + "/scenario.json"));
  REQUIRE(sa["failures"].size() == 5);
  const json summary = json::parse(ct::read_file(a + "/summary.json"));
  REQUIRE(summary["failures"].size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(summary["failures"][i]["agent"] == sa["failures"][i]["agent"]);
    CHECK(summary["failures"][i]["at"] == sa["failures"][i]["at"]);
  }
  CHECK(summary["ok"] == true);
  std::size_t injected = 0;
  for (const auto& f : summary["failures"]) {
    CHECK(f["tick"].is_number());
    CHECK(f["repair_tick"].is_number());  // every chaos failure is repaired within the run
    injected += f["kind"] == "crash" ? 1 : 0;
  }
  std::size_t restarts = 0;
  for (const auto& agent : summary["agents"]) {
    CHECK(agent["exit"] == "ok");
    restarts += agent["restarts"].get<std::size_t>();
  }
  CHECK(restarts == injected);
  const auto rb = ct::couplet(args + b);
  CHECK(ct::read_file(a + "/scenario.json") == ct::read_file(b + "/scenario.json"));
  CHECK(ct::read_file(a + "/trace.jsonl") == ct::read_file(b + "/trace.jsonl"));
}

TEST_CASE("couplet run: a collector crashes and is restarted; its task is inherited and returned") {
  const std::string d = rundir("depot-crash");
  const auto r =
      ct::couplet("run " + std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json -o " + d +
                  " --ticks 2400 -q --fail c2@120:crash --repair c2@300");
  INFO(r.out << r.err);
  CHECK(r.out.find("run: ok, lockstep, 2400 ticks") == 0);
  const json summary = json::parse(ct::read_file(d + "/summary.json"));
  CHECK(summary["ok"] == true);
  REQUIRE(summary["failures"].size() == 1);
  CHECK(summary["failures"][0]["tick"] == 480);
  CHECK(summary["failures"][0]["repair_tick"] == 1200);
  for (const auto& agent : summary["agents"]) {
    CHECK(agent["exit"] == "ok");
    CHECK(agent["restarts"] == (agent["id"] == "c2" ? 1 : 0));
  }
  std::map<std::string, std::vector<json>> by_event;
  const std::string trace = ct::read_file(d + "/trace.jsonl");
  for (std::size_t at = 0; at < trace.size();) {
    const std::size_t nl = trace.find('\n', at);
    const json e = json::parse(trace.substr(at, nl - at));
    by_event[e["event"].get<std::string>()].push_back(e);
    at = nl + 1;
  }
  REQUIRE(by_event["crash"].size() == 1);
  CHECK(by_event["crash"][0]["agent"] == "c2");
  CHECK(by_event["crash"][0]["tick"] == 480);
  // Reported within 3 s + 1 tick, by a live collector, to everyone.
  bool sent = false;
  for (const auto& w : by_event["warning"]) {
    CHECK(w["failed"] == "c2");
    CHECK(w["kind"] == "crash");
    CHECK(w["tick"].get<int>() <= 480 + 12 + 1);
    sent = sent || (w["sent"] == true && w["agent"] != "c2");
  }
  CHECK(sent);
  REQUIRE(by_event["inherit"].size() == 1);
  const json inherit = by_event["inherit"][0];
  CHECK(inherit["task"] == "c2");
  CHECK(inherit["model"] == "collectors");
  const std::string heir = inherit["agent"];
  CHECK(heir.rfind("b", 0) == 0);  // a belt agent, the less important group
  // Into c2's task and back into its own, by `model` events.
  std::vector<std::string> switches;
  for (const auto& m : by_event["model"])
    if (m["agent"] == heir) switches.push_back(m["model"].get<std::string>());
  REQUIRE(switches.size() == 2);
  CHECK(switches[0] == "collectors");
  CHECK(switches[1] != "collectors");
  std::set<std::string> roles;
  for (const auto& x : by_event["return"]) roles.insert(x["role"].get<std::string>());
  CHECK(roles == std::set<std::string>{"inheritor", "repaired"});
  std::size_t restarts = 0;
  for (const auto& b : by_event["boot"])
    if (b["restart"] == true) {
      ++restarts;
      CHECK(b["agent"] == "c2");
      CHECK(b["tick"] == 1200);
      CHECK(b["region"] == by_event["crash"][0]["region"]);
    }
  CHECK(restarts == 1);
}
