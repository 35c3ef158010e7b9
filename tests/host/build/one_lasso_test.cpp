// One lasso semantics (docs/design.md §3.7, §3.12): for a single agent the centralized baseline's
// joint lasso is `couplet plan`'s lasso, so the two searches give the same optimum, to the bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "host/automata/translate.h"
#include "host/build/centralized.h"
#include "host/build/pipeline.h"
#include "host/build/plan.h"
#include "host/build/product.h"
#include "host/scenario/loader.h"
#include "tests/host/build/fixtures.h"

using namespace couplet;
using couplet::testing::ScenarioBuilder;

namespace {

struct Costs {
  bool found = false;
  double prefix = 0.0;
  double suffix = 0.0;
  double total = 0.0;
};

Costs costs_of(const build::AgentPlan& p, double alpha) {
  return {p.found, p.prefix_cost, p.suffix_cost, p.prefix_cost + alpha * p.suffix_cost};
}

Costs costs_of(const build::CentralizedResult& r) {
  return {r.found, r.prefix_cost, r.suffix_cost, r.cost};
}

// Exact equality: both sum the same single-precision weights in double, so equal optima are
// equal bits. With α = 0 the suffix is not part of the objective, and equally cheap lassos may
// differ in it.
void check_same(const Costs& plan, const Costs& central, double alpha) {
  REQUIRE(plan.found == central.found);
  if (!plan.found) return;
  CHECK(plan.total == central.total);
  CHECK(plan.prefix == central.prefix);
  if (alpha > 0.0) CHECK(plan.suffix == central.suffix);
}

// The scenario with group g's agent a as the only agent. The other groups keep their partial
// workspaces, so the task's propositions are classified as in the full scenario.
scenario::Scenario alone(const scenario::Scenario& s, std::size_t g, std::size_t a) {
  scenario::Scenario out = s;
  for (std::size_t h = 0; h < out.groups.size(); ++h) {
    auto& agents = out.groups[h].agents;
    if (h == g)
      agents = {agents[a]};
    else
      agents.clear();
  }
  out.failures.clear();
  return out;
}

// `plan`'s lasso and `centralized`'s for every agent of the scenario, each alone. A product with
// couple-edges is planned without them: alone, nobody serves a collaboration, and the joint
// product has none either (remote propositions are simply false).
int check_every_agent_alone(const scenario::Scenario& s) {
  int found = 0;
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
      CAPTURE(s.groups[g].agents[a].id);
      const scenario::Scenario solo = alone(s, g, a);
      build::BuildResult models = build::build_models(solo, /*images=*/false);
      auto& edges = models.groups[g].product.edges;
      const std::size_t couple = models.groups[g].product.couple_edge_count();
      edges.erase(std::remove_if(edges.begin(), edges.end(),
                                 [](const build::ProductEdge& e) { return e.is_couple(); }),
                  edges.end());
      CAPTURE(couple);
      const std::vector<build::AgentPlan> plans = build::plan_agents(solo, models);
      REQUIRE(plans.size() == 1);
      std::vector<automata::Buchi> nbas;
      for (const auto& gb : models.groups) nbas.push_back(gb.nba);
      const build::CentralizedResult central = build::solve_centralized(solo, nbas);
      check_same(costs_of(plans[0], s.run.suffix_weight), costs_of(central), s.run.suffix_weight);
      found += central.found ? 1 : 0;
    }
  return found;
}

}  // namespace

TEST_CASE("one agent alone: plan and centralized give the same optimum on every shipped config") {
  const std::filesystem::path dir = std::filesystem::path(COUPLET_SOURCE_DIR) / "configs";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json" && entry.path().filename() != "schema.json")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 6);
  int found = 0;
  std::size_t agents = 0;
  for (const auto& file : files) {
    CAPTURE(file.filename().string());
    const scenario::Scenario s = scenario::load_scenario(file.string());
    found += check_every_agent_alone(s);
    agents += s.agent_count();
  }
  MESSAGE(files.size() << " configs, " << agents << " agents alone, " << found << " with a lasso");
  // Most agents have a lasso alone (the collectors, whose door needs the switch holders, do not).
  CHECK(found >= 20);
}

namespace {

// An open 50 x 50 grid of 1 m cells, 4-connected, as a MovingAI map imports: a at r5c5, b at
// r44c44, wet floor w in two rectangles, one rover from r2c2, α = 10.
scenario::Scenario open_grid_50() {
  constexpr int kSide = 50;
  ScenarioBuilder b;
  const auto name = [](int row, int col) {
    return testing::numbered("r", row) + testing::numbered("c", col);
  };
  const auto wet = [](int row, int col) {
    return (row >= 22 && row <= 27 && col >= 10 && col <= 14) ||
           (row >= 37 && row <= 39 && col >= 20 && col <= 29);
  };
  for (int row = 0; row < kSide; ++row)
    for (int col = 0; col < kSide; ++col) {
      std::vector<std::string> labels;
      if (row == 5 && col == 5) labels.push_back("a");
      if (row == 44 && col == 44) labels.push_back("b");
      if (wet(row, col)) labels.push_back("w");
      b.region(name(row, col), col + 0.5, row + 0.5, labels);
    }
  std::vector<std::string> all;
  for (int row = 0; row < kSide; ++row)
    for (int col = 0; col < kSide; ++col) {
      all.push_back(name(row, col));
      if (col + 1 < kSide) b.edge(name(row, col), name(row, col + 1), 1.0);
      if (row + 1 < kSide) b.edge(name(row, col), name(row + 1, col), 1.0);
    }
  b.self_loop_weight(0.0).suffix_weight(10.0).group("rovers", all, "[]<> a && []<> b && [] !w",
                                                    {{"v1", "r2c2"}});
  return b.build();
}

}  // namespace

TEST_CASE("one rover on a 50 x 50 grid: plan and centralized agree on 1644") {
  // Closing the loop anywhere on the cycle, the centralized search used to find 1566 here: the
  // 6 m to a, then the a-b round trip (156 m) at α = 10, against plan's 78 m more to reach the
  // accepting state at b first.
  const scenario::Scenario s = open_grid_50();
  const build::BuildResult models = build::build_models(s, /*images=*/false);
  const std::vector<build::AgentPlan> plans = build::plan_agents(s, models);
  REQUIRE(plans.size() == 1);
  const build::CentralizedResult central =
      build::solve_centralized(s, std::vector<automata::Buchi>{models.groups[0].nba});
  check_same(costs_of(plans[0], 10.0), costs_of(central), 10.0);
  CHECK(central.cost == 1644.0);
  CHECK(central.prefix_cost == 84.0);
  CHECK(central.suffix_cost == 156.0);
}

namespace {

// A random one-agent problem: 2–7 regions on a 10 x 10 m square joined by a chain and a few
// more edges (some directed, some weighed by their Euclidean length, which a float does not hold
// exactly), one or two propositions, and a random automaton over them.
struct Instance {
  scenario::Scenario s;
  automata::Buchi nba;
};

automata::Buchi random_nba(std::mt19937& rng, const std::vector<std::string>& props) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int states = pick(1, 4);
  automata::Buchi nba;
  nba.props = props;
  nba.initial = 0;
  nba.accepting.assign(static_cast<std::size_t>(states), false);
  for (int k = pick(1, 2); k > 0; --k)
    nba.accepting[static_cast<std::size_t>(pick(0, states - 1))] = true;
  nba.edges.resize(static_cast<std::size_t>(states));
  for (int i = 0; i < states; ++i)
    for (int j = 0; j < states; ++j) {
      if (pick(0, 2) == 0) continue;
      automata::BuchiEdge e{static_cast<std::uint32_t>(j), {}};
      for (int c = pick(1, 2); c > 0; --c) {
        Cube cube;
        for (std::size_t bit = 0; bit < props.size(); ++bit) {
          const int lit = pick(0, 3);  // absent half the time
          if (lit == 1) cube.pos |= PropSet{1} << bit;
          if (lit == 2) cube.neg |= PropSet{1} << bit;
        }
        e.guard.push_back(cube);
      }
      nba.edges[static_cast<std::size_t>(i)].push_back(e);
    }
  return nba;
}

Instance random_lasso_instance(std::mt19937& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int n = pick(2, 7);
  const int prop_count = pick(1, 2);
  std::vector<std::string> props;
  for (int p = 0; p < prop_count; ++p) props.push_back(testing::numbered("p", p));
  ScenarioBuilder b;
  std::vector<std::string> ids;
  std::vector<std::pair<double, double>> pos;
  for (int i = 0; i < n; ++i) {
    std::vector<std::string> labels;
    for (int p = 0; p < prop_count; ++p)
      if (i == p || pick(0, 3) == 0) labels.push_back(props[static_cast<std::size_t>(p)]);
    ids.push_back(testing::numbered("r", i));
    pos.push_back({pick(0, 9), pick(0, 9)});
    b.region(ids.back(), pos.back().first, pos.back().second, labels);
  }
  const auto weight = [&](int i, int j) {
    if (pick(0, 1) == 0) return static_cast<double>(pick(1, 5));
    const double dx =
        pos[static_cast<std::size_t>(i)].first - pos[static_cast<std::size_t>(j)].first;
    const double dy =
        pos[static_cast<std::size_t>(i)].second - pos[static_cast<std::size_t>(j)].second;
    return std::max(0.5, std::sqrt(dx * dx + dy * dy));
  };
  std::vector<std::pair<int, int>> joined;
  const auto join = [&](int i, int j) {
    if (i == j) return;
    for (const auto& [x, y] : joined)
      if ((x == i && y == j) || (x == j && y == i)) return;
    joined.push_back({i, j});
    b.edge(ids[static_cast<std::size_t>(i)], ids[static_cast<std::size_t>(j)], weight(i, j),
           pick(0, 4) == 0);
  };
  for (int i = 1; i < n; ++i) join(pick(0, i - 1), i);
  for (int k = pick(0, n); k > 0; --k) join(pick(0, n - 1), pick(0, n - 1));
  b.self_loop_weight(std::vector<double>{0.0, 0.5, 1.0}[static_cast<std::size_t>(pick(0, 2))])
      .suffix_weight(
          std::vector<double>{0.0, 0.5, 1.0, 2.0, 10.0}[static_cast<std::size_t>(pick(0, 4))])
      .group("solo", ids, "", {{"v", ids[static_cast<std::size_t>(pick(0, n - 1))]}});
  return {b.build(), random_nba(rng, props)};
}

// The objective the centralized baseline used to have, for one agent: the loop may close at any
// state of a cycle through an accepting state. A Dijkstra for the prefixes, then for every state
// one over (state, accepting state seen) for its cycle.
double loop_anywhere_optimum(const build::Product& p, std::uint32_t start, double alpha) {
  constexpr double kUnreached = std::numeric_limits<double>::infinity();
  const std::size_t n = p.state_count();
  std::vector<std::vector<std::pair<std::uint32_t, double>>> adj(n);
  for (const build::ProductEdge& e : p.edges)
    adj[e.from].push_back({e.to, static_cast<double>(static_cast<float>(e.weight))});
  // Layer 1 once an accepting state has been entered (none when `layers` is 1).
  const auto layer_of = [&](std::size_t layers, std::size_t seen, std::uint32_t v) {
    return layers == 1 ? 0 : seen | (p.accepting[v] ? 1u : 0u);
  };
  const auto dijkstra = [&](std::size_t source, std::size_t layers) {
    std::vector<double> dist(n * layers, kUnreached);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    dist[source] = 0.0;
    heap.push({0.0, source});
    while (!heap.empty()) {
      const auto [d, x] = heap.top();
      heap.pop();
      if (d > dist[x]) continue;
      for (const auto& [v, w] : adj[x / layers]) {
        const std::size_t y = v * layers + layer_of(layers, x % layers, v);
        if (d + w < dist[y]) {
          dist[y] = d + w;
          heap.push({d + w, y});
        }
      }
    }
    return dist;
  };
  const std::vector<double> prefix = dijkstra(start, 1);
  double best = kUnreached;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (prefix[s] == kUnreached) continue;
    const std::vector<double> walk = dijkstra(2 * s + (p.accepting[s] ? 1 : 0), 2);
    double closing = kUnreached;  // the last edge returns to s having seen an accepting state
    for (std::size_t x = 0; x < 2 * n; ++x)
      for (const auto& [v, w] : adj[x / 2])
        if (v == s && layer_of(2, x % 2, v) == 1) closing = std::min(closing, walk[x] + w);
    if (closing < kUnreached) best = std::min(best, prefix[s] + alpha * closing);
  }
  return best;
}

}  // namespace

TEST_CASE("one agent: plan and centralized give the same optimum on 400 random problems") {
  std::mt19937 rng(20261217);
  build::HostPlanner planner;
  int found = 0;
  int cheaper_anywhere = 0;  // problems where closing the loop anywhere would cost less
  for (int i = 0; i < 400; ++i) {
    CAPTURE(i);
    const Instance inst = random_lasso_instance(rng);
    const double alpha = inst.s.run.suffix_weight;
    const build::Fts fts = build::build_fts(inst.s, 0, inst.nba.props);
    const build::Product product = build::build_product(fts, inst.nba);
    planner.load(product);
    const build::AgentPlan plan = planner.plan(product.starts[0], alpha);
    const build::CentralizedResult central =
        build::solve_centralized(inst.s, std::vector<automata::Buchi>{inst.nba});
    check_same(costs_of(plan, alpha), costs_of(central), alpha);
    if (!central.found) continue;
    ++found;
    // The loop state is accepting, as plan's is.
    CHECK(product.accepting[plan.states[plan.gamma]]);
    CHECK(inst.nba.accepting[central.agents[0].suffix_buchi.back()]);
    const double anywhere = loop_anywhere_optimum(product, product.starts[0], alpha);
    CHECK(anywhere <= central.cost);
    cheaper_anywhere += anywhere < central.cost ? 1 : 0;
  }
  // Both outcomes occur, and the other definition would give a different figure on some.
  CHECK(found > 100);
  CHECK(found < 400);
  CHECK(cheaper_anywhere > 10);
  MESSAGE(found << " lassos, " << cheaper_anywhere << " cheaper if the loop closed anywhere");
}
