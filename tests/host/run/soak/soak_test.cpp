// The chaos soak (issue: failures and inheritance): a long lockstep depot run as processes with
// a seeded random schedule of breaks and crashes of any agent, each repaired (a crash by a
// restart), checked by the verifier: no protocol violation, nobody locked or waiting forever,
// every task held, and every collector task progressing in every quarter of the run.
// COUPLET_SOAK_SECONDS shortens it (the sanitized builds run 720 s: one failure a minute still,
// each check scaled with the run); unset, it is the full 3000 s.
#include <doctest/doctest.h>

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace ct = couplet::testing;
using nlohmann::json;

namespace {

// Simulated seconds the soak runs: 3000, or COUPLET_SOAK_SECONDS (a whole number of minutes).
int soak_seconds() {
  const char* env = std::getenv("COUPLET_SOAK_SECONDS");
  if (env == nullptr || *env == '\0') return 3000;
  const int s = std::atoi(env);
  REQUIRE_MESSAGE((s >= 240 && s <= 3000 && s % 60 == 0),
                  "COUPLET_SOAK_SECONDS must be whole minutes from 240 to 3000");
  return s;
}

}  // namespace

TEST_CASE("couplet run --chaos: a failure a minute and its repair, 0 protocol faults") {
  const int seconds = soak_seconds();
  const int failures = seconds / 60;  // 50 over the full 3000 s
  MESSAGE("soak over " << seconds << " s with " << failures << " failures");
  const auto dir =
      std::filesystem::temp_directory_path() / ("couplet-soak-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const auto r =
      ct::couplet("run " + std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json --ticks " +
                  std::to_string(seconds * 4) + " -q --no-report --chaos 7 --chaos-events " +
                  std::to_string(failures) + " -o " + dir.string());
  INFO(r.out.substr(0, 4000) << r.err);
  REQUIRE(r.exit_code == 0);
  const json summary = json::parse(std::ifstream(dir / "summary.json"));
  const json verify = json::parse(std::ifstream(dir / "verify.json"));
  CHECK(summary["ok"] == true);
  // Every failure repaired within the run (twice as many injected events), a fifth of them
  // crashes at least.
  std::size_t events = 0, crashes = 0;
  for (const auto& f : summary["failures"]) {
    events += f["repair_tick"].is_number() ? 2 : 1;
    crashes += f["kind"] == "crash" ? 1 : 0;
  }
  CHECK(events >= 2 * static_cast<std::size_t>(failures));
  CHECK(crashes >= static_cast<std::size_t>(failures) / 5);
  CHECK(verify["ok"] == true);
  CHECK(verify["protocol_violations"] == 0);
  for (const auto& v : verify["violations"]) {
    INFO(v.dump());
    CHECK(v["by_failure"] == true);
    CHECK(v["kind"] != "waits_forever");
    CHECK(v["kind"] != "locked_forever");
    CHECK(v["kind"] != "task_unheld");
  }
  // Every collector task progressed in every quarter, whoever held it.
  std::map<std::string, std::string> task;  // agent → whose task it runs now
  std::map<std::string, std::array<int, 4>> visits;
  std::ifstream trace(dir / "trace.jsonl");
  for (std::string line; std::getline(trace, line);) {
    const json e = json::parse(line);
    const std::string a = e["agent"];
    if (e["event"] == "boot") task[a] = a;
    if (e["event"] == "model") task[a] = e["task"];
    if (e["event"] == "return" && e["role"] == "inheritor") task[a] = "";
    if (e["event"] == "crash") task[a] = "";
    if (e["event"] == "arrive" && e.value("accepting", false) && task[a].rfind("c", 0) == 0) {
      const double t = e["t"];
      ++visits[task[a]][std::min(3, static_cast<int>(t / (seconds / 4.0)))];
    }
  }
  for (const char* c : {"c1", "c2", "c3", "c4"})
    for (int k = 0; k < 4; ++k) {
      INFO(c << " in quarter " << k);
      CHECK(visits[c][k] >= 1);
    }
  std::filesystem::remove_all(dir);
}
