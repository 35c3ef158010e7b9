#include <doctest/doctest.h>

#include <functional>

#include "host/report/html.h"
#include "host/report/packed.h"
#include "host/scenario/loader.h"
#include "tests/host/report/unpack.h"

using namespace couplet;
using report::AgentState;

namespace {

scenario::Scenario door_small() {
  return scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/door-small.json");
}

// Every agent of the scenario at its start, normal for the whole `duration`.
report::Timeline quiet(const scenario::Scenario& s, double duration) {
  report::Timeline tl;
  tl.duration = duration;
  tl.tick = s.run.tick;
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (const auto& a : s.groups[g].agents) {
      report::AgentTimeline at;
      at.id = a.id;
      at.group = g;
      at.start = a.start;
      at.segments = {{0.0, duration, AgentState::kNormal, {}}};
      at.models = {{0.0, g, a.id}};
      tl.agents.push_back(at);
    }
  return tl;
}

std::size_t page_size(const scenario::Scenario& s, const report::Timeline& tl) {
  report::RunData run;
  run.dir = "run";
  run.scenario = s;
  return report::report_html(run, tl, report::Summary{}).size();
}

// How many bytes the page grows per item when `add(tl, n)` puts n items into a run of fixed
// length: (size with 2n − size with n) / n.
double bytes_per_item(const scenario::Scenario& s,
                      const std::function<void(report::Timeline&, int)>& add) {
  constexpr int kN = 400;
  report::Timeline a = quiet(s, 1000.0), b = quiet(s, 1000.0);
  add(a, kN);
  add(b, 2 * kN);
  return (static_cast<double>(page_size(s, b)) - static_cast<double>(page_size(s, a))) / kN;
}

}  // namespace

TEST_CASE("the packed replay data reads back as the timeline it was packed from") {
  const auto s = door_small();
  report::Timeline tl = quiet(s, 30.0);
  REQUIRE(tl.agents.size() >= 2);
  auto& a = tl.agents[0];
  const std::size_t other = tl.agents[1].group;
  a.legs = {{1.0, 2.5, a.start, 3, a.group},
            {2.5, 4.0, 3, 4, a.group},
            {9.0, 9.0, 4, 5, other},     // no time on the way, running the other group's model
            {12.0, 14.5, 2, 6, other}};  // restarted elsewhere
  a.segments = {{0.0, 2.5, AgentState::kNormal, {}},
                {2.5, 7.0, AgentState::kRequesting, {"b1", "b2"}},
                {7.0, 30.0, AgentState::kCrashed, {}}};
  a.marks = {{7.0, "crash", "c crashes"}, {7.0, "warning", "w"}, {20.5, "repair", "c is repaired"}};
  tl.engagements = {{a.id, tl.agents[1].id, 3, {"p"}, 2.5, 4.0, 7.0},
                    {a.id, tl.agents[1].id, 4, {"p"}, 8.0, report::kNever, 30.0},
                    {a.id, "nobody", 5, {"p"}, 9.0, 9.5, 10.0}};
  const auto d = report::replay_data(s, tl);
  CHECK(d["q"] == s.run.tick);
  const auto u = testing::unpack(d);
  REQUIRE(u.agents.size() == tl.agents.size());
  const auto& ua = u.agents[0];
  REQUIRE(ua.legs.size() == a.legs.size());
  for (std::size_t k = 0; k < a.legs.size(); ++k) {
    INFO("leg " << k);
    CHECK(ua.legs[k].t0 == a.legs[k].t0);
    CHECK(ua.legs[k].t1 == a.legs[k].t1);
    CHECK(ua.legs[k].from == a.legs[k].from);
    CHECK(ua.legs[k].to == a.legs[k].to);
    CHECK(ua.legs[k].model == a.legs[k].model);
  }
  REQUIRE(ua.segs.size() == 3);
  CHECK(ua.segs[1].t0 == 2.5);
  CHECK(ua.segs[1].t1 == 7.0);
  CHECK(ua.segs[1].state == static_cast<int>(AgentState::kRequesting));
  CHECK(ua.segs[1].partners == "b1, b2");
  CHECK(ua.segs[2].t1 == 30.0);
  REQUIRE(ua.marks.size() == 3);
  CHECK(ua.marks[1].t == 7.0);
  CHECK(ua.marks[1].kind == "warning");
  CHECK(ua.marks[2].t == 20.5);
  CHECK(ua.marks[2].text == "c is repaired");
  REQUIRE(u.links.size() == 3);
  CHECK(u.links[0].requester == 0);
  CHECK(u.links[0].helper == 1);
  CHECK(u.links[0].t_reply == 4.0);
  CHECK(u.links[0].t1 == 7.0);
  CHECK(u.links[1].t0 == 8.0);
  CHECK(u.links[1].t_reply < 0.0);    // never replied
  CHECK(u.links[2].requester == -1);  // an agent the scenario does not know: never drawn
  CHECK(u.agents[1].legs.empty());
}

TEST_CASE("times off the tick are packed in milliseconds, lockstep times in ticks") {
  const auto s = door_small();
  report::Timeline tl = quiet(s, 10.0);
  CHECK(report::time_quantum(tl) == s.run.tick);
  tl.agents[0].marks = {{1.2345, "break", "b"}};
  CHECK(report::time_quantum(tl) == 0.001);
  const auto u = testing::unpack(report::replay_data(s, tl));
  CHECK(u.agents[0].marks.at(0).t == doctest::Approx(1.2345).epsilon(1e-3));
}

// A report stays readable and small on long runs: history is packed once in the page's data,
// not drawn as one element per event, so each trace event costs a few bytes.
TEST_CASE("the page grows by a few bytes per leg, state change, mark and engagement") {
  const auto s = door_small();
  const double leg = bytes_per_item(s, [](report::Timeline& tl, int n) {
    auto& a = tl.agents[0];
    for (int k = 0; k < n; ++k)
      a.legs.push_back({k * 1.0, k + 1.0, k % 2 ? 1u : 0u, k % 2 ? 0u : 1u, a.group});
  });
  const double segment = bytes_per_item(s, [](report::Timeline& tl, int n) {
    auto& a = tl.agents[0];
    a.segments.clear();
    for (int k = 0; k < n; ++k)
      a.segments.push_back({k * 1.0,
                            k + 1 == n ? 1000.0 : k + 1.0,
                            k % 2 ? AgentState::kLocked : AgentState::kNormal,
                            {}});
  });
  const double mark = bytes_per_item(s, [](report::Timeline& tl, int n) {
    auto& a = tl.agents[0];
    for (int k = 0; k < n; ++k)
      a.marks.push_back(
          {k * 1.0, k % 2 ? "repair" : "break", a.id + (k % 2 ? " is repaired" : " breaks down")});
  });
  const double engagement = bytes_per_item(s, [](report::Timeline& tl, int n) {
    for (int k = 0; k < n; ++k)
      tl.engagements.push_back(
          {tl.agents[0].id, tl.agents[1].id, k, {"p"}, k * 1.0, k + 0.5, k + 1.0});
  });
  MESSAGE("bytes per leg " << leg << ", state change " << segment << ", mark " << mark
                           << ", engagement " << engagement);
  CHECK(leg > 0.0);
  CHECK(leg <= 12.0);         // a polyline point and a data entry each were over 30
  CHECK(segment <= 50.0);     // a bar with its title was over 200
  CHECK(mark <= 80.0);        // a map mark and a Gantt mark with titles were over 400
  CHECK(engagement <= 80.0);  // two link lines and a Gantt tie were over 300
}
