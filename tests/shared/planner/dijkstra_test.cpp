#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "shared/planner/dijkstra.h"
#include "shared/planner/graph.h"
#include "shared/planner/indexed_heap.h"
#include "shared/planner/storage.h"
#include "tests/shared/planner/support.h"

using namespace couplet;
using namespace couplet::planner;
using namespace couplet::planner::testing;

namespace {

constexpr std::size_t kV = 256;
constexpr std::size_t kE = 2048;

StaticGraph<kV, kE>& graph_storage() {
  static StaticGraph<kV, kE> g;
  return g;
}
ReverseGraph<kV, kE>& reverse_storage() {
  static ReverseGraph<kV, kE> r;
  return r;
}
PlannerStorage<kV>& planner_storage() {
  static PlannerStorage<kV> s;
  return s;
}

GraphView build(const TestGraph& t) {
  REQUIRE(graph_storage().build(t.n, t.edges) == Status::kOk);
  return graph_storage().view();
}

double min_weight(const TestGraph& t, std::uint32_t u, std::uint32_t v) {
  double best = kInf;
  for (const EdgeInput& e : t.edges)
    if (e.from == u && e.to == v) best = std::min(best, static_cast<double>(e.weight));
  return best;
}

bool exact(WeightKind k) {
  return k != WeightKind::kReal;
}

void check_distance(double got, double want, WeightKind kind) {
  if (want == kInf || exact(kind))
    CHECK(got == want);
  else
    CHECK(got == doctest::Approx(want).epsilon(1e-9));
}

// Predecessors form a forest of shortest paths rooted at sources.
void check_predecessors(const TestGraph& t, const SearchSpace& s,
                        const std::vector<Source>& sources, WeightKind kind) {
  for (std::uint32_t v = 0; v < t.n; ++v) {
    if (!s.settled(v)) continue;
    const StateId p = s.prev[v];
    if (p == kNoState) {
      double seed = kInf;
      for (const Source& src : sources)
        if (src.state == v) seed = std::min(seed, src.cost);
      CHECK(seed == s.dist[v]);
      continue;
    }
    REQUIRE(p < t.n);
    CHECK(s.settled(p));
    check_distance(s.dist[p] + min_weight(t, p, v), s.dist[v], kind);
    // The chain back to a root is finite.
    std::uint32_t steps = 0;
    for (StateId x = v; x != kNoState && steps <= t.n; x = s.prev[x]) ++steps;
    CHECK(steps <= t.n);
  }
}

struct Case {
  TestGraph graph;
  WeightKind kind;
  std::vector<Source> sources;
};

Case random_case(std::mt19937& rng, int i) {
  const WeightKind kinds[] = {WeightKind::kSmallIntegers, WeightKind::kHalves, WeightKind::kReal,
                              WeightKind::kZero};
  Case c;
  c.kind = kinds[i % 4];
  const std::uint32_t sizes[] = {1, 2, 5, 12, 40, 120, 250};
  const std::uint32_t n = sizes[std::uniform_int_distribution<int>(0, 6)(rng)];
  const std::uint32_t m = std::min<std::uint32_t>(
      static_cast<std::uint32_t>(n * std::uniform_real_distribution<double>(0.3, 5.0)(rng)),
      static_cast<std::uint32_t>(kE));
  c.graph = random_graph(rng, n, m, c.kind, i % 5 == 0);
  const int source_count = 1 + (i % 3 == 0 ? std::uniform_int_distribution<int>(0, 3)(rng) : 0);
  for (int k = 0; k < source_count; ++k) {
    Source s;
    s.state = std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng);
    s.cost = k == 0 ? 0.0 : static_cast<double>(random_weight(rng, c.kind));
    c.sources.push_back(s);
  }
  return c;
}

}  // namespace

TEST_CASE("indexed heap pops in (key, id) order and decreases keys like an ordered set") {
  IndexedHeapBuffer<64> buffer;
  IndexedMinHeap<double> heap = buffer.heap();
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    const std::uint32_t n = 1 + static_cast<std::uint32_t>(round % 64);
    REQUIRE(heap.reset(n) == Status::kOk);
    std::set<std::pair<double, std::uint32_t>> ref;
    std::vector<double> key(n, kInf);
    std::vector<int> state(n, 0);  // 0 unseen, 1 queued, 2 popped
    for (int op = 0; op < 300; ++op) {
      const std::uint32_t id = std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng);
      const double k = static_cast<double>(std::uniform_int_distribution<int>(0, 20)(rng));
      if (std::uniform_int_distribution<int>(0, 2)(rng) == 0 && !ref.empty()) {
        const auto want = *ref.begin();
        ref.erase(ref.begin());
        CHECK(heap.top() == want.second);
        CHECK(heap.pop() == want.second);
        state[want.second] = 2;
        continue;
      }
      const bool stored = heap.push_or_decrease(id, k);
      const bool expect = state[id] == 0 || (state[id] == 1 && k < key[id]);
      CHECK(stored == expect);
      if (expect) {
        if (state[id] == 1) ref.erase({key[id], id});
        key[id] = k;
        state[id] = 1;
        ref.insert({k, id});
      }
      CHECK(heap.size() == ref.size());
    }
    while (!ref.empty()) {
      CHECK(heap.pop() == ref.begin()->second);
      ref.erase(ref.begin());
    }
    CHECK(heap.empty());
  }
}

TEST_CASE("indexed heap reports misuse and capacity as error values") {
  IndexedHeapBuffer<4> buffer;
  IndexedMinHeap<double> heap = buffer.heap();
  CHECK(heap.reset(5) == Status::kCapacityExceeded);
  REQUIRE(heap.reset(3) == Status::kOk);
  CHECK(heap.push(3, 1.0) == Status::kOutOfRange);
  CHECK(heap.push(1, 2.0) == Status::kOk);
  CHECK(heap.push(1, 1.0) == Status::kInvalidArgument);
  CHECK(heap.decrease(1, 5.0) == Status::kInvalidArgument);
  CHECK(heap.decrease(2, 0.0) == Status::kInvalidArgument);
  CHECK(heap.decrease(1, 0.5) == Status::kOk);
  CHECK(heap.key(1) == 0.5);
  CHECK(heap.pop() == 1);
  CHECK(heap.popped(1));
  CHECK(heap.push(1, 0.0) == Status::kInvalidArgument);
}

TEST_CASE("StaticGraph keeps input order per source and refuses what does not fit") {
  StaticGraph<4, 4> g;
  const std::vector<EdgeInput> edges = {{2, 1, 1.0f}, {0, 3, 2.0f, 0}, {2, 0, 3.0f}, {0, 0, 0.0f}};
  REQUIRE(g.build(4, edges) == Status::kOk);
  const GraphView v = g.view();
  CHECK(v.edge_count() == 4);
  CHECK(v.begin(0) == 0);
  CHECK(v.end(0) == 2);
  CHECK(v.targets[0] == 3);
  CHECK(v.requirement[0] == 0);
  CHECK(v.targets[1] == 0);
  CHECK(v.begin(1) == v.end(1));
  CHECK(v.targets[2] == 1);
  CHECK(v.targets[3] == 0);
  CHECK(validate_graph(v) == Status::kOk);

  CHECK(g.build(5, {}) == Status::kCapacityExceeded);
  const std::vector<EdgeInput> five(5, EdgeInput{0, 1, 1.0f});
  CHECK(g.build(4, five) == Status::kCapacityExceeded);
  CHECK(g.build(4, std::vector<EdgeInput>{{0, 4, 1.0f}}) == Status::kInvalidArgument);
  CHECK(g.build(4, std::vector<EdgeInput>{{0, 1, -1.0f}}) == Status::kInvalidArgument);
  CHECK(g.build(4, std::vector<EdgeInput>{{0, 1, std::nanf("")}}) == Status::kInvalidArgument);
  CHECK(g.build(4, std::vector<EdgeInput>{{0, 1, INFINITY}}) == Status::kInvalidArgument);
  // A failed build leaves the graph as it was.
  CHECK(g.view().edge_count() == 4);

  ReverseGraph<2, 8> small;
  CHECK(small.build(v) == Status::kCapacityExceeded);
}

TEST_CASE("validate_graph rejects views that break the CSR invariants") {
  const std::uint32_t offsets[] = {0, 2, 1};
  const StateId targets[] = {1, 0};
  const float weights[] = {1.0f, 1.0f};
  const std::uint8_t req[] = {kNoRequirement, kNoRequirement};
  GraphView g{2, offsets, targets, weights, req};
  CHECK(validate_graph(g) == Status::kCorrupt);
  const std::uint32_t good[] = {0, 1, 2};
  g.offsets = good;
  CHECK(validate_graph(g) == Status::kOk);
  const StateId bad_target[] = {1, 2};
  g.targets = bad_target;
  CHECK(validate_graph(g) == Status::kCorrupt);
  g.targets = targets;
  const float bad_weight[] = {1.0f, -0.5f};
  g.weights = bad_weight;
  CHECK(validate_graph(g) == Status::kCorrupt);
}

TEST_CASE("ReverseGraph holds exactly the transposed edges") {
  std::mt19937 rng(11);
  for (int i = 0; i < 50; ++i) {
    const TestGraph t = random_graph(rng, 30, 90, WeightKind::kHalves, false);
    const GraphView g = build(t);
    REQUIRE(reverse_storage().build(g) == Status::kOk);
    const GraphView r = reverse_storage().view();
    REQUIRE(validate_graph(r) == Status::kOk);
    std::multiset<std::tuple<std::uint32_t, std::uint32_t, float, int>> want, got;
    for (const EdgeInput& e : t.edges) want.insert({e.to, e.from, e.weight, e.requirement});
    for (StateId u = 0; u < r.state_count; ++u)
      for (std::uint32_t k = r.begin(u); k < r.end(u); ++k)
        got.insert({u, r.targets[k], r.weights[k], r.requirement[k]});
    CHECK(got == want);
  }
}

TEST_CASE("Dijkstra matches a priority_queue reference on 600 random graphs") {
  std::mt19937 rng(20260101);
  const SearchSpace space = planner_storage().workspace().first;
  for (int i = 0; i < 600; ++i) {
    const Case c = random_case(rng, i);
    CAPTURE(i);
    const GraphView g = build(c.graph);
    const Result<SearchOutcome> r =
        dijkstra(g, SearchRequest{c.sources, {}, StopWhen::kExhausted, kInfinity}, space);
    REQUIRE(r.ok());
    const std::vector<double> want = reference_dijkstra(c.graph, c.sources);
    std::uint32_t reachable = 0;
    for (std::uint32_t v = 0; v < c.graph.n; ++v) {
      check_distance(space.dist[v], want[v], c.kind);
      CHECK(space.settled(v) == (want[v] < kInf));
      if (want[v] < kInf) ++reachable;
    }
    CHECK(r->settled == reachable);
    check_predecessors(c.graph, space, c.sources, c.kind);
  }
}

TEST_CASE("of equally cheap predecessors the lowest state id is kept") {
  std::mt19937 rng(99);
  const SearchSpace space = planner_storage().workspace().first;
  for (int i = 0; i < 300; ++i) {
    TestGraph t = random_graph(rng, 40, 160, WeightKind::kSmallIntegers, false);
    for (EdgeInput& e : t.edges) e.weight += 1.0f;  // positive: every predecessor settles first
    const std::uint32_t source = 0;
    const GraphView g = build(t);
    REQUIRE(dijkstra(g, source, space).ok());
    const std::vector<double> want = reference_from(t, source);
    for (std::uint32_t v = 0; v < t.n; ++v) {
      if (want[v] == kInf || v == source) continue;
      StateId lowest = kNoState;
      for (const EdgeInput& e : t.edges)
        if (e.to == v && want[e.from] + e.weight == want[v]) lowest = std::min(lowest, e.from);
      CHECK(space.prev[v] == lowest);
    }
    CHECK(space.prev[source] == kNoState);
  }
}

TEST_CASE("early exit: the nearest target, or every target, has its reference distance") {
  std::mt19937 rng(31337);
  const SearchSpace space = planner_storage().workspace().first;
  for (int i = 0; i < 500; ++i) {
    const Case c = random_case(rng, i);
    CAPTURE(i);
    const GraphView g = build(c.graph);
    const std::vector<double> want = reference_dijkstra(c.graph, c.sources);
    std::vector<StateId> targets;
    const int count = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int k = 0; k < count; ++k)
      targets.push_back(std::uniform_int_distribution<StateId>(0, c.graph.n - 1)(rng));

    const Result<SearchOutcome> first =
        dijkstra(g, SearchRequest{c.sources, targets, StopWhen::kFirstTarget, kInfinity}, space);
    REQUIRE(first.ok());
    StateId nearest = kNoState;
    for (const StateId t : targets)
      if (want[t] < kInf && (nearest == kNoState || want[t] < want[nearest] ||
                             (want[t] == want[nearest] && t < nearest)))
        nearest = t;
    if (nearest == kNoState) {
      CHECK_FALSE(first->target.has_value());
    } else {
      REQUIRE(first->target.has_value());
      check_distance(space.dist[*first->target], want[nearest], c.kind);
      if (exact(c.kind)) CHECK(*first->target == nearest);
    }

    const Result<SearchOutcome> all =
        dijkstra(g, SearchRequest{c.sources, targets, StopWhen::kAllTargets, kInfinity}, space);
    REQUIRE(all.ok());
    for (const StateId t : targets) {
      CHECK(space.settled(t) == (want[t] < kInf));
      if (want[t] < kInf) check_distance(space.dist[t], want[t], c.kind);
    }
    check_predecessors(c.graph, space, c.sources, c.kind);
  }
}

TEST_CASE("a cost limit settles exactly the states within it") {
  std::mt19937 rng(5);
  const SearchSpace space = planner_storage().workspace().first;
  for (int i = 0; i < 200; ++i) {
    const TestGraph t = random_graph(rng, 60, 200, WeightKind::kSmallIntegers, false);
    const GraphView g = build(t);
    const double limit = static_cast<double>(std::uniform_int_distribution<int>(0, 8)(rng));
    const Source s{0, 0.0};
    const Result<SearchOutcome> r =
        dijkstra(g, SearchRequest{{&s, 1}, {}, StopWhen::kExhausted, limit}, space);
    REQUIRE(r.ok());
    const std::vector<double> want = reference_from(t, 0);
    bool beyond = false;
    for (std::uint32_t v = 0; v < t.n; ++v) {
      CHECK(space.settled(v) == (want[v] <= limit));
      if (space.settled(v)) CHECK(space.dist[v] == want[v]);
      if (want[v] > limit && want[v] < kInf) beyond = true;
    }
    CHECK(r->stopped_at_limit == beyond);
  }
}

TEST_CASE("reverse search gives the cost to a target and a path that reaches it") {
  std::mt19937 rng(424242);
  const SearchSpace space = planner_storage().workspace().second;
  PathBuffer<kV> path;
  for (int i = 0; i < 500; ++i) {
    const Case c = random_case(rng, i);
    CAPTURE(i);
    const GraphView g = build(c.graph);
    REQUIRE(reverse_storage().build(g) == Status::kOk);
    const StateId target = c.sources[0].state;
    REQUIRE(dijkstra_to(reverse_storage().view(), target, space).ok());
    const std::vector<double> want = reference_dijkstra(c.graph, {Source{target, 0.0}}, true);
    for (std::uint32_t v = 0; v < c.graph.n; ++v) check_distance(space.dist[v], want[v], c.kind);
    const StateId from = std::uniform_int_distribution<StateId>(0, c.graph.n - 1)(rng);
    path.clear();
    const Status s = extract_path_forward(space, from, path);
    if (want[from] == kInf) {
      CHECK(s == Status::kNotFound);
      continue;
    }
    REQUIRE(s == Status::kOk);
    CHECK(path.state(0) == from);
    CHECK(path.state(path.size() - 1) == target);
    REQUIRE(path.annotate(g) == Status::kOk);
    check_distance(path.cost(), want[from], c.kind);
  }
}

TEST_CASE("shortest cycle matches min over out-edges of w + reference cost back") {
  std::mt19937 rng(777);
  const SearchSpace space = planner_storage().workspace().second;
  PathBuffer<kV> path;
  for (int i = 0; i < 500; ++i) {
    const Case c = random_case(rng, i);
    CAPTURE(i);
    const GraphView g = build(c.graph);
    const StateId a = c.sources[0].state;
    const std::vector<double> back = reference_dijkstra(c.graph, {Source{a, 0.0}}, true);
    double want = kInf;
    for (const EdgeInput& e : c.graph.edges)
      if (e.from == a) want = std::min(want, static_cast<double>(e.weight) + back[e.to]);
    const Result<double> got = shortest_cycle(g, a, kInfinity, space);
    if (want == kInf) {
      CHECK(got.status() == Status::kNotFound);
      continue;
    }
    REQUIRE(got.ok());
    check_distance(*got, want, c.kind);
    path.clear();
    REQUIRE(extract_cycle(space, a, path) == Status::kOk);
    CHECK(path.state(0) == a);
    REQUIRE(path.push_back(a) == Status::kOk);  // close it to measure it as a path
    REQUIRE(path.annotate(g) == Status::kOk);
    check_distance(path.cost(), want, c.kind);
    // A limit below the cycle's cost hides it.
    if (want > 0.0) CHECK(shortest_cycle(g, a, want * 0.5, space).status() == Status::kNotFound);
  }
}

TEST_CASE("shortest_between returns the best (source, target) pair and its path") {
  std::mt19937 rng(2024);
  const SearchSpace space = planner_storage().workspace().first;
  PathBuffer<kV> path;
  for (int i = 0; i < 500; ++i) {
    const Case c = random_case(rng, i);
    CAPTURE(i);
    const GraphView g = build(c.graph);
    std::vector<StateId> targets;
    for (int k = 0; k < 3; ++k)
      targets.push_back(std::uniform_int_distribution<StateId>(0, c.graph.n - 1)(rng));
    const std::vector<double> want = reference_dijkstra(c.graph, c.sources);
    double best = kInf;
    StateId best_target = kNoState;
    for (const StateId t : targets)
      if (want[t] < best || (want[t] == best && want[t] < kInf && t < best_target)) {
        best = want[t];
        best_target = t;
      }
    const Result<SetPath> r = shortest_between(g, c.sources, targets, space, path);
    if (best == kInf) {
      CHECK(r.status() == Status::kNotFound);
      continue;
    }
    REQUIRE(r.ok());
    check_distance(r->cost, best, c.kind);
    if (exact(c.kind)) CHECK(r->target == best_target);
    CHECK(path.state(0) == r->source);
    CHECK(path.state(path.size() - 1) == r->target);
    double seed = kInf;
    for (const Source& s : c.sources)
      if (s.state == r->source) seed = std::min(seed, s.cost);
    REQUIRE(seed < kInf);
    check_distance(seed + r->path_cost, r->cost, c.kind);
  }
}

TEST_CASE("searches refuse bad arguments and too small storage with error values") {
  const std::vector<EdgeInput> edges = {{0, 1, 1.0f}, {1, 2, 1.0f}, {2, 3, 1.0f}, {3, 4, 1.0f}};
  const GraphView g = build(TestGraph{5, edges});
  PlannerStorage<4> tiny;
  CHECK(dijkstra(g, 0, tiny.workspace().first).status() == Status::kCapacityExceeded);
  CHECK(shortest_cycle(g, 0, kInfinity, tiny.workspace().first).status() ==
        Status::kCapacityExceeded);
  const SearchSpace space = planner_storage().workspace().first;
  CHECK(dijkstra(g, 5, space).status() == Status::kOutOfRange);
  const Source negative{0, -1.0};
  CHECK(dijkstra(g, SearchRequest{{&negative, 1}, {}, StopWhen::kExhausted, kInfinity}, space)
            .status() == Status::kInvalidArgument);
  const Source ok{0, 0.0};
  const StateId bad_target = 9;
  CHECK(
      dijkstra(g, SearchRequest{{&ok, 1}, {&bad_target, 1}, StopWhen::kExhausted, kInfinity}, space)
          .status() == Status::kOutOfRange);
  REQUIRE(dijkstra(g, 0, space).ok());
  PathBuffer<3> short_path;
  CHECK(extract_path(space, 4, short_path) == Status::kCapacityExceeded);
  CHECK(short_path.empty());
  PathBuffer<2> p2;
  CHECK(p2.push_back(0) == Status::kOk);
  CHECK(p2.push_back(1) == Status::kOk);
  CHECK(p2.push_back(2) == Status::kCapacityExceeded);
}

TEST_CASE("storage sizes are the documented bytes per state and per edge") {
  CHECK(PlannerStorage<1024>::bytes_per_state() == 46);
  CHECK(sizeof(PlannerStorage<1024>) == 1024 * 46);
  CHECK(sizeof(SearchBuffer<1024>) == 1024 * 21);
  CHECK(sizeof(StaticGraph<1024, 8192>) == 4 + 4 * 1025 + 8192 * 9);
  CHECK(sizeof(ReverseGraph<1024, 8192>) == 4 + 4 * 1025 + 8192 * 9);
  CHECK(sizeof(PlanBuffer<1024>) - sizeof(Plan) == 1024 * 9);
}
