#include <doctest/doctest.h>

#include <random>
#include <vector>

#include "shared/planner/detour.h"
#include "tests/shared/planner/support.h"

using namespace couplet;
using namespace couplet::planner;
using namespace couplet::planner::testing;

namespace {

constexpr std::size_t kV = 128;
constexpr std::size_t kE = 1024;

struct Model {
  StaticGraph<kV, kE> graph;
  ReverseGraph<kV, kE> reverse;
  PlannerStorage<kV> storage;
};
Model& model() {
  static Model m;
  return m;
}

void build(const TestGraph& t) {
  REQUIRE(model().graph.build(t.n, t.edges) == Status::kOk);
  REQUIRE(model().reverse.build(model().graph.view()) == Status::kOk);
}

// States 0..5 at regions 0..5; region 2 provides but state 2 has no way to wait; state 3 at
// region 3 provides and can wait; state 5 sits at region 2 with only a coupled self-loop.
//   0 → 1 (1), 1 → 2 (1), 2 → 4 (1), 1 → 3 (2), 3 → 3 (0), 3 → 4 (2), 0 → 4 (1),
//   1 → 5 (1), 5 → 5 (0, couple-edge), 5 → 4 (1)
const std::vector<EdgeInput> kEdges = {{0, 1, 1}, {1, 2, 1}, {2, 4, 1}, {1, 3, 2},    {3, 3, 0},
                                       {3, 4, 2}, {0, 4, 1}, {1, 5, 1}, {5, 5, 0, 0}, {5, 4, 1}};
const std::vector<std::uint32_t> kRegions = {0, 1, 2, 3, 4, 2};

}  // namespace

TEST_CASE("detour passes through a providing state where the helper can wait") {
  build(TestGraph{6, kEdges});
  const std::vector<std::uint32_t> providing = {2, 3};
  PathBuffer<16> path;
  const Result<Detour> d =
      find_detour(model().graph.view(), model().reverse.view(),
                  DetourQuery{0, 4, kRegions, providing}, model().storage.workspace(), path);
  REQUIRE(d.ok());
  CHECK(d->via == 3);
  CHECK(d->via_index == 2);
  CHECK(d->cost == 5.0);
  CHECK(d->cost_to_via == 3.0);
  const std::vector<StateId> want = {0, 1, 3, 4};
  CHECK(std::vector<StateId>(path.states().begin(), path.states().end()) == want);
  CHECK(path.cost() == 5.0);
}

TEST_CASE("no self-loop at the providing region: the detour is not usable") {
  build(TestGraph{6, kEdges});
  const std::vector<std::uint32_t> providing = {2};  // states 2 (no loop) and 5 (coupled loop)
  PathBuffer<16> path;
  const Result<Detour> d =
      find_detour(model().graph.view(), model().reverse.view(),
                  DetourQuery{0, 4, kRegions, providing}, model().storage.workspace(), path);
  CHECK(d.status() == Status::kNotFound);
}

TEST_CASE("detour: a helper already waiting-capable at the region starts there") {
  build(TestGraph{6, kEdges});
  const std::vector<std::uint32_t> providing = {3};
  PathBuffer<16> path;
  const Result<Detour> d =
      find_detour(model().graph.view(), model().reverse.view(),
                  DetourQuery{3, 4, kRegions, providing}, model().storage.workspace(), path);
  REQUIRE(d.ok());
  CHECK(d->via == 3);
  CHECK(d->via_index == 0);
  CHECK(d->cost_to_via == 0.0);
  CHECK(d->cost == 2.0);
  CHECK(path.size() == 2);
  // The target itself may be the waiting state.
  const std::vector<std::uint32_t> at_target = {3};
  const Result<Detour> end =
      find_detour(model().graph.view(), model().reverse.view(),
                  DetourQuery{0, 3, kRegions, at_target}, model().storage.workspace(), path);
  REQUIRE(end.ok());
  CHECK(end->via == 3);
  CHECK(end->via_index == path.size() - 1);
  CHECK(end->cost == 3.0);
}

TEST_CASE("detour: equally cheap waiting states go to the lower id; unreachable ones are skipped") {
  // 0 → 1 → 3 and 0 → 2 → 3, all weight 1, waiting loops at 1 and 2 (both region 7);
  // 4 (region 7, loop) is not reachable.
  const std::vector<EdgeInput> edges = {{0, 1, 1}, {0, 2, 1}, {1, 3, 1}, {2, 3, 1},
                                        {1, 1, 0}, {2, 2, 0}, {4, 4, 0}, {4, 3, 0}};
  build(TestGraph{5, edges});
  const std::vector<std::uint32_t> regions = {0, 7, 7, 3, 7};
  const std::vector<std::uint32_t> providing = {7};
  PathBuffer<16> path;
  const Result<Detour> d =
      find_detour(model().graph.view(), model().reverse.view(),
                  DetourQuery{0, 3, regions, providing}, model().storage.workspace(), path);
  REQUIRE(d.ok());
  CHECK(d->via == 1);
  CHECK(d->cost == 2.0);
}

TEST_CASE("detour matches min over waiting states of d(s, v) + d(v, t) on random graphs") {
  std::mt19937 rng(1234);
  PathBuffer<kV> path;
  int found = 0;
  for (int i = 0; i < 300; ++i) {
    CAPTURE(i);
    const std::uint32_t n = std::uniform_int_distribution<std::uint32_t>(2, 80)(rng);
    TestGraph t = random_graph(rng, n, 3 * n, WeightKind::kHalves, false);
    std::vector<std::uint32_t> regions(n);
    for (auto& r : regions) r = std::uniform_int_distribution<std::uint32_t>(0, 9)(rng);
    for (std::uint32_t v = 0; v < n; ++v)
      if (std::uniform_int_distribution<int>(0, 1)(rng) == 0) t.edges.push_back({v, v, 0.5f});
    build(t);
    const std::vector<std::uint32_t> providing = {0, 1};
    const StateId s = std::uniform_int_distribution<StateId>(0, n - 1)(rng);
    const StateId goal = std::uniform_int_distribution<StateId>(0, n - 1)(rng);
    const std::vector<double> from_s = reference_from(t, s);
    const std::vector<double> to_goal = reference_dijkstra(t, {Source{goal, 0.0}}, true);
    double want = kInf;
    StateId want_via = kNoState;
    for (StateId v = 0; v < n; ++v) {
      if (regions[v] > 1 || !has_waiting_loop(model().graph.view(), v)) continue;
      const double c = from_s[v] + to_goal[v];
      if (c < want) {
        want = c;
        want_via = v;
      }
    }
    const Result<Detour> d =
        find_detour(model().graph.view(), model().reverse.view(),
                    DetourQuery{s, goal, regions, providing}, model().storage.workspace(), path);
    if (want == kInf) {
      CHECK(d.status() == Status::kNotFound);
      continue;
    }
    REQUIRE(d.ok());
    ++found;
    CHECK(d->cost == want);
    CHECK(d->via == want_via);
    CHECK(d->cost_to_via == from_s[want_via]);
    CHECK(path.state(0) == s);
    CHECK(path.state(d->via_index) == d->via);
    CHECK(path.state(path.size() - 1) == goal);
  }
  CHECK(found > 100);
}

TEST_CASE("detour refuses inconsistent inputs and too small storage") {
  build(TestGraph{6, kEdges});
  const std::vector<std::uint32_t> providing = {3};
  PathBuffer<16> path;
  const GraphView g = model().graph.view();
  const GraphView r = model().reverse.view();
  const std::vector<std::uint32_t> short_regions = {0, 1};
  CHECK(find_detour(g, r, DetourQuery{0, 4, short_regions, providing}, model().storage.workspace(),
                    path)
            .status() == Status::kInvalidArgument);
  CHECK(find_detour(g, g, DetourQuery{0, 9, kRegions, providing}, model().storage.workspace(), path)
            .status() == Status::kOutOfRange);
  PlannerStorage<4> tiny;
  CHECK(
      find_detour(g, r, DetourQuery{0, 4, kRegions, providing}, tiny.workspace(), path).status() ==
      Status::kCapacityExceeded);
  PathBuffer<2> short_path;
  CHECK(find_detour(g, r, DetourQuery{0, 4, kRegions, providing}, model().storage.workspace(),
                    short_path)
            .status() == Status::kCapacityExceeded);
}

TEST_CASE("balanced cost is Eq. 1") {
  CHECK(balanced_cost(12.0, 10.0, 0.5, 8.0, 6.0) == 3.0);
  CHECK(balanced_cost(7.0, 10.0, 2.0, 6.0, 6.0) == 3.0);
  CHECK(balanced_cost(10.0, 10.0, 1.0, 9.5, 6.0) == 3.5);
}
