// The typed trace: a real run's trace.jsonl reads and writes back byte for byte, and every line
// that is not an event of the format is refused with its line number.
#include <set>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include "host/trace/parse.h"
#include "host/trace/write.h"
#include "tests/support/process.h"

namespace couplet {
namespace {

// The lines of the trace a real `couplet run` of the depot writes (with an injected crash).
std::vector<std::string> depot_lines() {
  const std::string dir = "/tmp/couplet-trace-test-" + std::to_string(getpid());
  const auto r = testing::couplet("run " COUPLET_SOURCE_DIR "/configs/warehouse.json -o " + dir +
                                  " --ticks 1400 --fail c2@120:crash --repair c2@300");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  std::istringstream in(testing::read_file(dir + "/trace.jsonl"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)trace::parse_trace(in, "t.jsonl");
  } catch (const trace::TraceError& e) {
    return e.what();
  }
  return "";
}

const std::string kBoot =
    R"({"tick":0,"t":0.0,"agent":"c1","event":"boot","region":"a","state":0,"q":0,)"
    R"("mode":"normal","model":"collectors","restart":false})";

}  // namespace

TEST_CASE("a depot run's trace reads into typed events and writes back byte for byte") {
  const auto lines = depot_lines();
  REQUIRE(lines.size() > 1000);
  std::set<std::string_view> kinds;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const trace::Event e = trace::parse_line(lines[i], i + 1);
    kinds.insert(trace::event_name(e.body));
    REQUIRE_MESSAGE(trace::to_line(e) == lines[i], "line " << i + 1);
    CHECK(trace::parse_line(trace::to_line(e), i + 1) == e);
  }
  for (const char* k :
       {"boot",    "plan",        "arrive",  "depart",    "request", "bid",    "elected",
        "reply",   "replied",     "confirm", "confirmed", "unlock",  "mode",   "crash",
        "warning", "inherit_bid", "inherit", "model",     "repair",  "return", "stats"})
    CHECK_MESSAGE(kinds.count(k) == 1, k);
}

TEST_CASE("typed events carry the values of their line") {
  const trace::Event e = trace::parse_line(kBoot, 1);
  CHECK(e.tick == 0);
  CHECK(e.agent == "c1");
  const auto* b = std::get_if<trace::Boot>(&e.body);
  REQUIRE(b != nullptr);
  CHECK(b->region == "a");
  CHECK(b->q == std::optional<std::uint32_t>(0));
  CHECK(b->mode == trace::Mode::kNormal);
  CHECK_FALSE(b->restart);
  const trace::Event w = trace::parse_line(
      R"({"tick":3,"t":1.5,"agent":"h1","event":"wait","region":"d","state":4,"reason":"election"})",
      1);
  CHECK(std::get<trace::Wait>(w.body).reason == wire::WaitReason::kElection);
  const trace::Event u = trace::parse_line(
      R"({"tick":3,"t":1.5,"agent":"h1","event":"bid","requester":null,"request":7,"prop":"o",)"
      R"("cost":null})",
      1);
  CHECK_FALSE(std::get<trace::Bid>(u.body).requester.has_value());
  CHECK_FALSE(std::get<trace::Bid>(u.body).cost.has_value());
  CHECK(std::get<trace::Bid>(u.body).request == std::optional<std::uint32_t>(7));
}

TEST_CASE("a fault line reads into its site and status and writes back byte for byte") {
  const std::string line =
      R"({"tick":812,"t":406.0,"agent":"c2","event":"fault","region":"b","state":5,)"
      R"("site":"traces","status":"capacity exceeded"})";
  const trace::Event e = trace::parse_line(line, 1);
  const auto* f = std::get_if<trace::Fault>(&e.body);
  REQUIRE(f != nullptr);
  CHECK(f->region == "b");
  CHECK(f->state == 5);
  CHECK(f->site == wire::FaultSite::kTraces);
  CHECK(f->status == Status::kCapacityExceeded);
  CHECK(trace::to_line(e) == line);
  std::string bad = line;
  bad.replace(bad.find(R"("site":"traces")"), 15, R"("site":"kitchen")");
  CHECK(error_of(bad).rfind(R"(t.jsonl:1: fault/site: expected one of "none" "outbox")", 0) == 0);
  bad = line;
  bad.replace(bad.find(R"("status":"capacity exceeded")"), 28, R"("status":"CapacityExceeded")");
  CHECK(error_of(bad).rfind(R"(t.jsonl:1: fault/status: expected one of "ok")", 0) == 0);
}

TEST_CASE("a forged line reads into its sender, claim, type and reason and writes back") {
  const std::string line =
      R"({"tick":40,"t":20.0,"agent":"c1","event":"forged","region":"p","state":3,)"
      R"("from":"bt2","claimed":"bt1","message":"reply","reason":"sender"})";
  const trace::Event e = trace::parse_line(line, 1);
  const auto* f = std::get_if<trace::Forged>(&e.body);
  REQUIRE(f != nullptr);
  CHECK(f->region == "p");
  CHECK(f->state == 3);
  CHECK(f->from == "bt2");
  CHECK(f->claimed == "bt1");
  CHECK(f->message == "reply");
  CHECK(f->reason == wire::ForgedReason::kSender);
  CHECK(trace::to_line(e) == line);
  // Every reason reads back as itself.
  for (std::size_t v = 0; v < static_cast<std::size_t>(wire::ForgedReason::kCount); ++v) {
    trace::Event x = e;
    std::get<trace::Forged>(x.body).reason = static_cast<wire::ForgedReason>(v);
    CHECK(trace::parse_line(trace::to_line(x), 1) == x);
  }
  std::string bad = line;
  bad.replace(bad.find(R"("reason":"sender")"), 17, R"("reason":"spite")");
  CHECK(error_of(bad).rfind(R"(t.jsonl:1: forged/reason: expected one of "sender" "cost")", 0) ==
        0);
}

TEST_CASE("an unknown event is refused with its line number") {
  CHECK(error_of(kBoot + "\n" + R"({"tick":0,"t":0.0,"agent":"c1","event":"teleport"})" + "\n") ==
        R"(t.jsonl:2: unknown event "teleport")");
}

TEST_CASE("a missing field is refused with its line number") {
  std::string no_region = kBoot;
  no_region.replace(no_region.find(R"("region":"a",)"), 13, "");
  CHECK(error_of(kBoot + "\n" + kBoot + "\n" + no_region + "\n") ==
        R"(t.jsonl:3: boot: no "region" field)");
  CHECK(error_of(R"({"t":0.0,"agent":"c1","event":"accept","region":"a","state":0})") ==
        R"(t.jsonl:1: no "tick" field)");
  // An optional field may be absent; a nullable one may not.
  std::string no_q = kBoot;
  no_q.replace(no_q.find(R"("q":0,)"), 6, "");
  CHECK(error_of(no_q).empty());
  CHECK(error_of(R"({"tick":0,"t":0.0,"agent":"c1","event":"plan","length":3})") ==
        R"(t.jsonl:1: plan: no "gamma" field)");
}

TEST_CASE("a value of the wrong type is refused with its line number") {
  std::string s = kBoot;
  s.replace(s.find(R"("state":0)"), 9, R"("state":"0")");
  CHECK(error_of(s) == R"(t.jsonl:1: boot/state: expected an integer >= 0, got "0")");
  s = kBoot;
  s.replace(s.find(R"("state":0)"), 9, R"("state":-1)");
  CHECK(error_of(s) == R"(t.jsonl:1: boot/state: expected an integer >= 0, got -1)");
  s = kBoot;
  s.replace(s.find(R"("restart":false)"), 15, R"("restart":0)");
  CHECK(error_of(s) == R"(t.jsonl:1: boot/restart: expected true or false, got 0)");
  s = kBoot;
  s.replace(s.find(R"("mode":"normal")"), 15, R"("mode":"dancing")");
  CHECK(error_of(s) ==
        "t.jsonl:1: boot/mode: expected one of \"normal\" \"requesting\" "
        "\"locked\" \"broken\" \"inheriting\" \"crashed\", got \"dancing\"");
  s = kBoot;
  s.replace(s.find(R"("region":"a")"), 12, R"("region":null)");
  CHECK(error_of(s) == R"(t.jsonl:1: boot/region: expected a string, got null)");
  CHECK(error_of(R"({"tick":0,"t":"now","agent":"c1","event":"accept","region":"a","state":0})") ==
        R"(t.jsonl:1: t: expected a number, got "now")");
}

TEST_CASE("an unknown field, an empty line and a line that is no JSON object are refused") {
  CHECK(error_of(R"({"tick":0,"t":0.0,"agent":"c1","event":"accept","region":"a","state":0,)"
                 R"("colour":"red"})") == R"(t.jsonl:1: accept: unknown field "colour")");
  CHECK(error_of(kBoot + "\n\n" + kBoot + "\n") ==
        "t.jsonl:2: an empty line (expected one event per line)");
  CHECK(error_of("[1,2]") == "t.jsonl:1: expected a JSON object (one event per line)");
  CHECK(error_of("{\"tick\":").rfind("t.jsonl:1: not valid JSON", 0) == 0);
  // A number beyond double's range is the JSON library's out_of_range, not a parse_error.
  CHECK(error_of("{\"tick\":5e1441}").rfind("t.jsonl:1: not valid JSON", 0) == 0);
}

}  // namespace couplet
