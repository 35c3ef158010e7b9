// The trace journal on hand-made wire::Trace sequences: a tick's lines are written sorted once it
// is complete and no sooner, the `run` line comes first and `end` last, and events it cannot
// record (over the bound, another agent's, no known kind) become `loss` lines.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "host/run/journal.h"
#include "host/run/rundir.h"
#include "host/trace/parse.h"
#include "host/util/error.h"
#include "tests/support/process.h"

using namespace couplet;
using namespace couplet::run;
using E = wire::TraceEvent;

namespace {

// Regions p (0) and q (1); one group whose product states 0 and 1 stand in them.
struct Team {
  scenario::Scenario scenario;
  image::ModelData model;
  Team() {
    for (const char* id : {"p", "q"}) {
      scenario::Region r;
      r.id = id;
      scenario.workspace.index[r.id] =
          static_cast<scenario::RegionId>(scenario.workspace.regions.size());
      scenario.workspace.regions.push_back(r);
    }
    model.group = "g";
    model.regions = {{"p", 0}, {"q", 1}};
    model.states = {{0, 0}, {1, 0}};
  }
  TraceContext context() const {
    TraceContext c;
    c.scenario = &scenario;
    c.agents = {{"a0", "g", &model}, {"a1", "g", &model}};
    c.groups = {{"g", &model}};
    c.tick_seconds = 0.5;
    return c;
  }
};

wire::Trace arrive(std::uint16_t agent, std::uint32_t state) {
  wire::Trace t;
  t.agent = agent;
  t.event = E::kArrive;
  t.product_state = state;
  return t;
}

std::string path_for(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("couplet-journal-" + std::to_string(getpid()) + "-" + name + ".jsonl"))
      .string();
}

std::vector<trace::Event> on_disk(const std::string& path) {
  return trace::read_journal(path).events;
}

trace::Run header() {
  trace::Run h;
  h.scenario = "s";
  h.digest = "sha256:00";
  h.clock = "lockstep";
  h.ticks = 3;
  h.agents = 2;
  return h;
}

}  // namespace

TEST_CASE("a tick's lines reach the file once it is complete, sorted by agent then order") {
  Team team;
  const std::string path = path_for("order");
  TraceJournal j(team.context(), 100);
  j.open(path, header());
  REQUIRE(on_disk(path).size() == 1);
  CHECK(std::holds_alternative<trace::Run>(on_disk(path)[0].body));
  j.add(1, 1, arrive(1, 1));
  j.add(0, 1, arrive(0, 0));
  j.add(0, 1, arrive(0, 1));
  j.add(0, 2, arrive(0, 0));
  j.write_before(1);
  CHECK(on_disk(path).size() == 1);  // tick 1 may still grow
  j.write_before(2);
  auto lines = on_disk(path);
  REQUIRE(lines.size() == 4);
  CHECK(lines[1].agent == "a0");
  CHECK(std::get<trace::Arrive>(lines[1].body).region == "p");
  CHECK(lines[2].agent == "a0");
  CHECK(std::get<trace::Arrive>(lines[2].body).region == "q");
  CHECK(lines[3].agent == "a1");
  trace::End end;
  end.ticks = 2;
  end.booted = true;
  end.ok = true;
  j.close(end);
  lines = on_disk(path);
  REQUIRE(lines.size() == 6);
  CHECK(lines[4].tick == 2);
  const auto& e = std::get<trace::End>(lines[5].body);
  CHECK(e.ticks == 2);
  CHECK(e.lost.empty());
  CHECK(lines[5].agent.empty());
  CHECK(j.lines().size() == 6);
  CHECK(j.error().empty());
}

TEST_CASE("events over the bound, of another agent or of no known kind are counted losses") {
  Team team;
  const std::string path = path_for("loss");
  TraceJournal j(team.context(), 2);
  j.open(path, header());
  for (int k = 0; k < 5; ++k) j.add(0, 1, arrive(0, 0));  // 2 taken, 3 over the bound
  j.add(1, 1, arrive(0, 0));                              // a1 speaking for a0
  wire::Trace odd = arrive(1, 0);
  odd.event = E::kCross;  // no agent records it: no line of the format
  j.add(1, 1, odd);
  j.add(0, 2, arrive(0, 1));  // a new tick: the bound starts again
  trace::End end;
  end.ticks = 2;
  j.close(end);
  const auto lines = on_disk(path);
  std::map<std::pair<std::string, std::string>, std::uint32_t> losses;
  std::size_t arrivals = 0;
  for (const auto& l : lines) {
    if (const auto* x = std::get_if<trace::Loss>(&l.body))
      losses[{l.agent, wire::to_string(x->what)}] += x->count;
    arrivals += std::holds_alternative<trace::Arrive>(l.body) ? 1 : 0;
  }
  CHECK(arrivals == 3);
  CHECK(losses[{"a0", "host_bound"}] == 3);
  CHECK(losses[{"a1", "host_refused"}] == 2);
  CHECK(j.lost(0).at("host_bound") == 3);
  CHECK(j.lost(1).at("host_refused") == 2);
  const auto& e = std::get<trace::End>(lines.back().body);
  CHECK(e.lost.at("host_bound") == 3);
  CHECK(e.lost.at("host_refused") == 2);
}

TEST_CASE("an agent's own loss reports are loss lines and count as lost") {
  Team team;
  const std::string path = path_for("agent-loss");
  TraceJournal j(team.context(), 100);
  j.open(path, header());
  wire::Trace t = arrive(1, 0);
  t.event = E::kLoss;
  t.other = static_cast<std::uint16_t>(wire::LossKind::kOutbox);
  t.request_id = 7;
  j.add(1, 1, t);
  t.other = static_cast<std::uint16_t>(wire::LossKind::kCount);  // no kind: refused
  j.add(1, 1, t);
  j.close(trace::End{});
  const auto lines = on_disk(path);
  REQUIRE(lines.size() == 4);
  CHECK(std::get<trace::Loss>(lines[1].body).what == wire::LossKind::kOutbox);
  CHECK(std::get<trace::Loss>(lines[1].body).count == 7);
  CHECK(j.lost(1).at("outbox") == 7);
  CHECK(j.lost(1).at("host_refused") == 1);
}

TEST_CASE("an earlier run's files are set aside whole, each run into its own previous-N") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("couplet-rundir-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "logs");
  std::ofstream(dir / "trace.jsonl") << "old\n";
  std::ofstream(dir / "notes.txt") << "mine\n";
  CHECK(set_aside_previous(dir.string(), run_entries()) == (dir / "previous-1").string());
  CHECK(testing::read_file((dir / "previous-1/trace.jsonl").string()) == "old\n");
  CHECK(std::filesystem::is_directory(dir / "previous-1/logs"));
  CHECK_FALSE(std::filesystem::exists(dir / "trace.jsonl"));
  CHECK(std::filesystem::exists(dir / "notes.txt"));  // not a run's file: left alone
  CHECK(set_aside_previous(dir.string(), run_entries()).empty());
  std::ofstream(dir / "summary.json") << "{}\n";
  CHECK(set_aside_previous(dir.string(), run_entries()) == (dir / "previous-2").string());
}

TEST_CASE("a file is replaced whole, and JSON with bytes that are not UTF-8 still writes") {
  const auto path = path_for("atomic");
  write_file_atomically(path, "one\n");
  write_file_atomically(path, "two\n");
  CHECK(testing::read_file(path) == "two\n");
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  CHECK_THROWS_AS(write_file_atomically("/nonexistent-dir/x.json", "x"), UserError);
  nlohmann::json j;
  j["log"] = std::string("/tmp/r\xe9/logs/a.log");
  CHECK_THROWS(j.dump());
  CHECK(json_text(j, -1) == "{\"log\":\"/tmp/r\xef\xbf\xbd/logs/a.log\"}");
  CHECK(file_digest(path) ==
        "sha256:27dd8ed44a83ff94d557f9fd0412ed5a8cbca69ea04922d88c01184a07300a5a");
}
