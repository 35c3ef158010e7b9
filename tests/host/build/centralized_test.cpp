#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "host/build/centralized.h"
#include "host/build/product.h"
#include "host/build/true_product.h"
#include "host/util/error.h"
#include "tests/host/build/fixtures.h"

using namespace couplet;
using couplet::testing::BuchiBuilder;
using couplet::testing::ScenarioBuilder;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- a reference joint model, written from the definitions with no shared code ----

struct AgentRef {
  std::size_t group;
  scenario::RegionId start;
};

struct JointRef {
  const scenario::Scenario& s;
  const std::vector<automata::Buchi>& nbas;
  std::vector<AgentRef> agents;

  using State = std::vector<std::pair<scenario::RegionId, std::uint32_t>>;  // (region, q) each

  JointRef(const scenario::Scenario& sc, const std::vector<automata::Buchi>& per_group)
      : s(sc), nbas(per_group) {
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      for (const auto& a : s.groups[g].agents) agents.push_back({g, a.start});
  }

  State initial() const {
    State st;
    for (const auto& a : agents) st.push_back({a.start, nbas[a.group].initial});
    return st;
  }

  bool in_group(std::size_t g, scenario::RegionId r) const {
    const auto& rs = s.groups[g].regions;
    return std::find(rs.begin(), rs.end(), r) != rs.end();
  }

  // Moves of a region in its group's FTS: (next region, weight); waiting included.
  std::vector<std::pair<scenario::RegionId, double>> moves(std::size_t g,
                                                           scenario::RegionId r) const {
    std::map<scenario::RegionId, double> m;
    m[r] = s.run.self_loop_weight;
    for (const auto& e : s.workspace.edges) {
      auto add = [&](scenario::RegionId a, scenario::RegionId b) {
        if (a != r || b == r || !in_group(g, b)) return;
        auto it = m.find(b);
        m[b] = it == m.end() ? e.weight : std::min(it->second, e.weight);
      };
      add(e.from, e.to);
      if (!e.directed) add(e.to, e.from);
    }
    return {m.begin(), m.end()};
  }

  std::uint32_t accepting(const State& st) const {
    std::uint32_t acc = 0;
    for (std::size_t i = 0; i < agents.size(); ++i)
      if (nbas[agents[i].group].accepting[st[i].second]) acc |= 1u << i;
    return acc;
  }

  mutable std::map<State, std::vector<std::pair<State, double>>> cache;

  const std::vector<std::pair<State, double>>& successors(const State& st) const {
    auto it = cache.find(st);
    if (it == cache.end()) it = cache.emplace(st, compute_successors(st)).first;
    return it->second;
  }

  std::vector<std::pair<State, double>> compute_successors(const State& st) const {
    std::vector<std::string> occupied_props;
    for (const auto& [r, q] : st)
      for (const auto& l : s.workspace.regions[r].labels) occupied_props.push_back(l);
    std::vector<std::vector<std::pair<std::pair<scenario::RegionId, std::uint32_t>, double>>> each;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const automata::Buchi& nba = nbas[agents[i].group];
      PropSet label = 0;
      for (std::size_t b = 0; b < nba.props.size(); ++b)
        if (std::count(occupied_props.begin(), occupied_props.end(), nba.props[b]))
          label |= PropSet{1} << b;
      std::vector<std::pair<std::pair<scenario::RegionId, std::uint32_t>, double>> opts;
      for (const auto& [next, w] : moves(agents[i].group, st[i].first))
        for (const auto& e : nba.edges[st[i].second]) {
          bool ok = false;
          for (const Cube& c : e.guard) ok = ok || ((label & c.pos) == c.pos && !(label & c.neg));
          if (ok) opts.push_back({{next, e.target}, w});
        }
      each.push_back(opts);
    }
    std::vector<std::pair<State, double>> out{{State{}, 0.0}};
    for (const auto& opts : each) {
      std::vector<std::pair<State, double>> next;
      for (const auto& [partial, w] : out)
        for (const auto& [o, ow] : opts) {
          State st2 = partial;
          st2.push_back(o);
          next.push_back({st2, w + ow});
        }
      out = std::move(next);
    }
    return out;
  }
};

// Exhaustive enumeration: every walk of at most `depth` steps from the initial state, every way
// to read it as prefix + cycle (s_j = s_k, j < k) with some agent accepting at the loop state s_k
// and all agents accepting on s_j..s_{k-1}.
double enumerate_lassos(const JointRef& ref, int depth, double alpha) {
  const std::uint32_t full = (1u << ref.agents.size()) - 1;
  double best = kInf;
  std::vector<JointRef::State> path{ref.initial()};
  std::vector<double> cost{0.0};
  std::function<void()> dfs = [&] {
    const std::size_t k = path.size() - 1;
    const bool loop_state = ref.accepting(path[k]) != 0;
    std::uint32_t acc = 0;
    for (std::size_t j = k; loop_state && j-- > 0;) {
      acc |= ref.accepting(path[j]);
      if (path[j] == path[k] && acc == full)
        best = std::min(best, cost[j] + alpha * (cost[k] - cost[j]));
    }
    if (static_cast<int>(k) == depth) return;
    for (auto& [next, w] : ref.successors(path[k])) {
      path.push_back(next);
      cost.push_back(cost[k] + w);
      dfs();
      path.pop_back();
      cost.pop_back();
    }
  };
  dfs();
  return best;
}

// A straightforward optimum: the reachable joint graph numbered breadth-first, Dijkstra for the
// prefix, then for every reachable state where some agent is accepting a Dijkstra over (state,
// agents seen accepting) for its cheapest cycle; no pruning, no components, no bounds.
double reference_optimum(const JointRef& ref, double alpha) {
  using State = JointRef::State;
  const std::uint32_t full = (1u << ref.agents.size()) - 1;
  const std::size_t sets = full + 1;
  std::map<State, std::size_t> id{{ref.initial(), 0}};
  std::vector<State> states{ref.initial()};
  std::vector<std::vector<std::pair<std::size_t, double>>> adj;
  for (std::size_t u = 0; u < states.size(); ++u) {
    adj.emplace_back();
    for (const auto& [v, w] : ref.successors(states[u])) {
      auto [it, fresh] = id.emplace(v, states.size());
      if (fresh) states.push_back(v);
      adj[u].push_back({it->second, w});
    }
  }
  const std::size_t n = states.size();
  std::vector<std::uint32_t> acc(n);
  for (std::size_t u = 0; u < n; ++u) acc[u] = ref.accepting(states[u]);
  using Item = std::pair<double, std::size_t>;
  std::vector<double> dist(n, kInf);
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[0] = 0.0;
  heap.push({0.0, 0});
  while (!heap.empty()) {
    auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[u]) continue;
    for (const auto& [v, w] : adj[u])
      if (d + w < dist[v]) {
        dist[v] = d + w;
        heap.push({d + w, v});
      }
  }
  double best = kInf;
  std::vector<double> cd(n * sets);
  for (std::size_t s = 0; s < n; ++s) {
    if (acc[s] == 0) continue;  // not a loop state
    std::fill(cd.begin(), cd.end(), kInf);
    const std::size_t start = s * sets + acc[s];
    cd[start] = 0.0;
    heap.push({0.0, start});
    double cycle = kInf;
    while (!heap.empty()) {
      auto [d, x] = heap.top();
      heap.pop();
      if (d > cd[x]) continue;
      for (const auto& [v, w] : adj[x / sets]) {
        const std::size_t seen = (x % sets) | acc[v];
        if (v == s && seen == full) cycle = std::min(cycle, d + w);
        const std::size_t y = v * sets + seen;
        if (d + w < cd[y]) {
          cd[y] = d + w;
          heap.push({d + w, y});
        }
      }
    }
    if (cycle < kInf) best = std::min(best, dist[s] + alpha * cycle);
  }
  return best;
}

// The solver's lasso, checked step by step against the reference semantics.
void check_lasso(const JointRef& ref, const build::CentralizedResult& r) {
  REQUIRE(r.found);
  REQUIRE(r.agents.size() == ref.agents.size());
  const std::size_t n = ref.agents.size();
  const std::size_t len = r.agents[0].prefix.size() + r.agents[0].suffix.size();
  std::vector<JointRef::State> seq(len);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = r.agents[i];
    REQUIRE(a.prefix.size() + a.suffix.size() == len);
    REQUIRE(a.prefix.size() == r.prefix_length + 1);
    REQUIRE(a.suffix.size() == r.suffix_length);
    for (std::size_t t = 0; t < len; ++t) {
      const bool pre = t < a.prefix.size();
      const std::string& name = pre ? a.prefix[t] : a.suffix[t - a.prefix.size()];
      const std::uint32_t q = pre ? a.prefix_buchi[t] : a.suffix_buchi[t - a.prefix.size()];
      seq[t].push_back({*ref.s.workspace.find(name), q});
    }
  }
  CHECK(seq.front() == ref.initial());
  CHECK(seq.back() == seq[r.prefix_length]);        // the cycle closes on the loop state
  CHECK(ref.accepting(seq[r.prefix_length]) != 0);  // where some agent is accepting
  double prefix = 0.0, suffix = 0.0;
  for (std::size_t t = 0; t + 1 < len; ++t) {
    bool step = false;
    for (auto& [v, w] : ref.successors(seq[t]))
      if (v == seq[t + 1]) {
        step = true;
        (t < r.prefix_length ? prefix : suffix) += w;
      }
    CHECK(step);
  }
  std::uint32_t acc = 0;
  for (std::size_t t = r.prefix_length; t + 1 < len; ++t) acc |= ref.accepting(seq[t]);
  CHECK(acc == (1u << n) - 1);
  CHECK(prefix == doctest::Approx(r.prefix_cost));
  CHECK(suffix == doctest::Approx(r.suffix_cost));
  CHECK(r.cost == doctest::Approx(r.prefix_cost + r.suffix_weight * r.suffix_cost));
}

// A runner shuttles u – x – v for []<> u && []<> v && [](x -> h); h is a keeper's region, and
// the keeper must itself return to k infinitely often.
automata::Buchi runner_nba() {
  // 0: waiting for v (initial), 1: waiting for u, 2: just completed (accepting). Every guard
  // carries the invariant !x || h.
  return BuchiBuilder({"u", "v", "x", "h"}, 3, 0)
      .accepting(2)
      .edge(0, 1, {{"v", "!x"}, {"v", "h"}})
      .edge(0, 0, {{"!v", "!x"}, {"!v", "h"}})
      .edge(2, 1, {{"v", "!x"}, {"v", "h"}})
      .edge(2, 0, {{"!v", "!x"}, {"!v", "h"}})
      .edge(1, 2, {{"u", "!x"}, {"u", "h"}})
      .edge(1, 1, {{"!u", "!x"}, {"!u", "h"}})
      .build();
}

ScenarioBuilder shuttle(double self_loop, double alpha) {
  ScenarioBuilder b;
  b.region("ru", 0, 0, {"u"})
      .region("rx", 1, 0, {"x"})
      .region("rv", 3, 0, {"v"})
      .region("k", 0, 3, {"k"})
      .region("hh", 1, 3, {"h"})
      .edge("ru", "rx", 1.0)
      .edge("rx", "rv", 2.0)
      .edge("k", "hh", 1.0)
      .self_loop_weight(self_loop)
      .suffix_weight(alpha)
      .group("runners", {"ru", "rx", "rv"}, "", {{"r1", "ru"}})
      .group("keepers", {"k", "hh"}, "", {{"k1", "k"}});
  return b;
}

}  // namespace

TEST_CASE("the paper's joint state count is exact: 108^14 x 8^6 x 7^6") {
  std::vector<std::uint64_t> factors(14, 108);
  factors.insert(factors.end(), 6, 8);
  factors.insert(factors.end(), 6, 7);
  const build::BigCount c = build::product_of(factors);
  CHECK(c.decimal == "905859282240245646343971296811757338624");
  CHECK(c.magnitude() == 38);
  CHECK(c.approx() == "9.1 × 10^38");
  CHECK(c.exceeds(10'000'000));
  CHECK(c.exceeds(std::numeric_limits<std::uint64_t>::max()));
}

TEST_CASE("BigCount compares, rounds and converts exactly") {
  const std::vector<std::uint64_t> ten_million{10'000'000};
  CHECK_FALSE(build::product_of(ten_million).exceeds(10'000'000));
  const std::vector<std::uint64_t> one_more{10'000'001};
  CHECK(build::product_of(one_more).exceeds(10'000'000));
  CHECK(build::product_of(std::vector<std::uint64_t>{}).decimal == "1");
  CHECK(build::product_of(std::vector<std::uint64_t>{0, 12}).decimal == "0");
  CHECK(build::product_of(std::vector<std::uint64_t>{999, 1000}).approx() == "999000");
  CHECK(build::product_of(std::vector<std::uint64_t>{996, 10000}).approx() == "1.0 × 10^7");
  const std::uint64_t big = std::numeric_limits<std::uint64_t>::max();
  CHECK(build::product_of(std::vector<std::uint64_t>{big, big}).decimal ==
        "340282366920938463426481119284349108225");
  CHECK(build::product_of(std::vector<std::uint64_t>{big}).to_u64() == big);
}

TEST_CASE("joint_state_count multiplies regions x NBA states over every agent") {
  auto b = shuttle(0.5, 1.0);
  const std::vector<automata::Buchi> nbas{runner_nba(), testing::infinitely_often("k")};
  CHECK(build::joint_state_count(b.build(), nbas).decimal == "36");  // (3 x 3) x (2 x 2)
  b.group("more", {"k", "hh"}, "", {{"k2", "hh"}, {"k3", "k"}});
  const std::vector<automata::Buchi> three{runner_nba(), testing::infinitely_often("k"),
                                           testing::infinitely_often("k")};
  CHECK(build::joint_state_count(b.build(), three).decimal == "576");
}

TEST_CASE("the centralized optimum equals an exhaustive enumeration of joint lassos") {
  for (double self_loop : {0.0, 0.5})
    for (double alpha : {0.0, 0.5, 1.0, 3.0}) {
      CAPTURE(self_loop);
      CAPTURE(alpha);
      const auto s = shuttle(self_loop, alpha).build();
      const std::vector<automata::Buchi> nbas{runner_nba(), testing::infinitely_often("k")};
      const build::CentralizedResult r = build::solve_centralized(s, nbas);
      const JointRef ref(s, nbas);
      check_lasso(ref, r);
      // The enumeration is bounded by length; the solver's lasso fits in the bound, so the two
      // minima must agree exactly.
      REQUIRE(r.prefix_length + r.suffix_length <= 9);
      CHECK(enumerate_lassos(ref, 9, alpha) == doctest::Approx(r.cost));
      // The runner leaves x only while the keeper holds h (the coupling, jointly).
      const auto& runner = r.agents[0];
      const auto& keeper = r.agents[1];
      std::vector<std::string> rs = runner.prefix, ks = keeper.prefix;
      rs.insert(rs.end(), runner.suffix.begin(), runner.suffix.end());
      ks.insert(ks.end(), keeper.suffix.begin(), keeper.suffix.end());
      for (std::size_t t = 0; t + 1 < rs.size(); ++t)
        if (rs[t] == "rx") CHECK(ks[t] == "hh");
      CHECK(std::count(runner.suffix.begin(), runner.suffix.end(), "rv") >= 1);
      CHECK(std::count(runner.suffix.begin(), runner.suffix.end(), "ru") >= 1);
    }
}

TEST_CASE("no joint lasso when the helper can never reach its region") {
  ScenarioBuilder b = shuttle(0.5, 1.0);
  auto s = b.build();
  s.workspace.edges.pop_back();  // k – hh: the keeper is stuck at k
  const std::vector<automata::Buchi> nbas{runner_nba(), testing::infinitely_often("k")};
  const build::CentralizedResult r = build::solve_centralized(s, nbas);
  CHECK_FALSE(r.found);
  CHECK(r.reachable_states > 0);
  CHECK(reference_optimum(JointRef(s, nbas), 1.0) == kInf);
  CHECK(build::format_text(r).find("no joint lasso") != std::string::npos);
  CHECK(build::to_json(r)["found"] == false);
}

TEST_CASE(
    "agents of one group see each other's labels in the joint product (docs/design.md §3.4)") {
  // p1 can never reach a itself; in the joint product its task []<> a holds while p2 stands on a.
  const auto s = ScenarioBuilder()
                     .region("x0", 0, 0)
                     .region("a1", 5, 0, {"a"})
                     .self_loop_weight(1.0)
                     .group("pair", {"x0", "a1"}, "", {{"p1", "x0"}, {"p2", "a1"}})
                     .build();
  const std::vector<automata::Buchi> nbas{testing::infinitely_often("a")};
  const build::CentralizedResult r = build::solve_centralized(s, nbas);
  REQUIRE(r.found);
  // One step of both waiting into the accepting states, then a cycle of both waiting.
  CHECK(r.cost == doctest::Approx(4.0));
  CHECK(r.cost == doctest::Approx(reference_optimum(JointRef(s, nbas), 1.0)));
  check_lasso(JointRef(s, nbas), r);

  // []<> a && []<> !a: p2 must leave a and come back, and p1 reads the same letters; p1 is
  // accepting only thanks to p2's labels, so its cycle bound must count the a that p2 provides,
  // or the loop states would be pruned.
  const auto s2 = ScenarioBuilder()
                      .region("x0", 0, 0)
                      .region("a1", 5, 0, {"a"})
                      .region("y1", 6, 0)
                      .edge("a1", "y1", 2.0)
                      .self_loop_weight(1.0)
                      .group("pair", {"x0", "a1", "y1"}, "", {{"p1", "x0"}, {"p2", "a1"}})
                      .build();
  const std::vector<automata::Buchi> alternate{BuchiBuilder({"a"}, 3, 0)
                                                   .accepting(2)
                                                   .edge(0, 1, {{"a"}})
                                                   .edge(0, 0, {{"!a"}})
                                                   .edge(1, 1, {{"a"}})
                                                   .edge(1, 2, {{"!a"}})
                                                   .edge(2, 1, {{"a"}})
                                                   .edge(2, 0, {{"!a"}})
                                                   .build()};
  const build::CentralizedResult r2 = build::solve_centralized(s2, alternate);
  REQUIRE(r2.found);
  // The cheapest cycle, 3 steps through the start (p1 waits 3 x 1; p2 moves 2, waits 1, moves 2:
  // 8), has nobody accepting at the start, so it cannot close there. Best: 2 steps to p2 back on
  // a1 with both accepting (6), then the 2-step cycle a1 -> y1 -> a1 (6). The 3-step cycle closed
  // where both accept (p2 waiting on y1) costs 5 + 8.
  CHECK(r2.prefix_length == 2);
  CHECK(r2.prefix_cost == doctest::Approx(6.0));
  CHECK(r2.cost == doctest::Approx(12.0));
  CHECK(r2.cost == doctest::Approx(reference_optimum(JointRef(s2, alternate), 1.0)));
  check_lasso(JointRef(s2, alternate), r2);
}

TEST_CASE("solve_centralized refuses a joint product above max_states with the exact figure") {
  const auto s = shuttle(0.5, 1.0).path("shuttle.json").build();
  const std::vector<automata::Buchi> nbas{runner_nba(), testing::infinitely_often("k")};
  build::CentralizedLimits limits;
  limits.max_states = 35;
  try {
    (void)build::solve_centralized(s, nbas, limits);
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()) ==
          "shuttle.json: the joint product has 36 states, above the limit of 35 (--max-states)");
  }
  limits.max_states = 36;
  CHECK(build::solve_centralized(s, nbas, limits).found);
  limits.max_edges = 10;
  CHECK_THROWS_AS((void)build::solve_centralized(s, nbas, limits), UserError);
}

namespace {

// A random instance: 2–3 groups of one or two agents (at most 3 agents), 2–3 regions each, each
// task a random NBA over its own proposition a<g> (a local label) and the next group's (remote).
struct Random {
  scenario::Scenario s;
  std::vector<automata::Buchi> nbas;
};

Random random_instance(std::mt19937& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int groups = pick(2, 3);
  ScenarioBuilder b;
  std::vector<std::vector<std::string>> regions(groups);
  for (int g = 0; g < groups; ++g) {
    const int n = pick(2, 3);
    const int labelled = pick(0, n - 1);
    for (int i = 0; i < n; ++i) {
      const std::string id = testing::numbered("g", g) + testing::numbered("r", i);
      std::vector<std::string> labels;
      if (i == labelled) labels.push_back(testing::numbered("a", g));
      b.region(id, pick(0, 9), pick(0, 9), labels);
      regions[g].push_back(id);
      if (i > 0) b.edge(regions[g][i - 1], id, pick(1, 4), pick(0, 3) == 0);
    }
    if (n == 3 && pick(0, 1)) b.edge(regions[g][2], regions[g][0], pick(1, 4), pick(0, 1) == 1);
  }
  b.self_loop_weight(pick(0, 1) * 0.5)
      .suffix_weight(std::vector<double>{0.0, 0.5, 1.0, 2.0}[pick(0, 3)]);
  Random out;
  for (int g = 0; g < groups; ++g) {
    // With two groups, the first sometimes has two agents: they share a product and see each
    // other's labels in the global label.
    std::vector<std::pair<std::string, std::string>> agents;
    const int count = groups == 2 && g == 0 ? pick(1, 2) : 1;
    for (int a = 0; a < count; ++a)
      agents.push_back({testing::numbered("p", g * 10 + a),
                        regions[g][pick(0, static_cast<int>(regions[g].size()) - 1)]});
    b.group(testing::numbered("G", g), regions[g], "", agents);
    const std::vector<std::string> props{testing::numbered("a", g),
                                         testing::numbered("a", (g + 1) % groups)};
    const int states = pick(1, 3);
    automata::Buchi nba;
    nba.props = props;
    nba.initial = 0;
    nba.accepting.assign(states, false);
    nba.accepting[pick(0, states - 1)] = true;
    nba.edges.resize(states);
    for (int i = 0; i < states; ++i)
      for (int j = 0; j < states; ++j) {
        if (pick(0, 2) == 0) continue;
        automata::BuchiEdge e{static_cast<std::uint32_t>(j), {}};
        const int cubes = pick(1, 2);
        for (int c = 0; c < cubes; ++c) {
          Cube cube;
          for (int bit = 0; bit < 2; ++bit) {
            const int lit = pick(0, 3);  // absent twice as often
            if (lit == 1) cube.pos |= PropSet{1} << bit;
            // Remote propositions only positively (docs/design.md §3.3).
            if (lit == 2 && bit == 0) cube.neg |= PropSet{1} << bit;
          }
          e.guard.push_back(cube);
        }
        nba.edges[i].push_back(e);
      }
    out.nbas.push_back(nba);
  }
  out.s = b.build();
  return out;
}

}  // namespace

TEST_CASE("the centralized optimum equals a straightforward reference on 300 random problems") {
  std::mt19937 rng(20240611);
  int found = 0;
  for (int i = 0; i < 300; ++i) {
    CAPTURE(i);
    const Random inst = random_instance(rng);
    const build::CentralizedResult r = build::solve_centralized(inst.s, inst.nbas);
    const JointRef ref(inst.s, inst.nbas);
    const double expected = reference_optimum(ref, inst.s.run.suffix_weight);
    CHECK(r.found == (expected < kInf));
    if (!r.found) continue;
    ++found;
    CHECK(r.cost == doctest::Approx(expected));
    check_lasso(ref, r);
  }
  // The generator must exercise both outcomes.
  CHECK(found > 50);
  CHECK(found < 300);
}

TEST_CASE("the centralized optimum does not depend on the order of the groups") {
  // The loop state needs some agent accepting, not a fixed one, so listing the groups the other
  // way round gives the same figure.
  std::mt19937 rng(20261218);
  int found = 0;
  for (int i = 0; i < 200; ++i) {
    CAPTURE(i);
    const Random inst = random_instance(rng);
    Random flipped = inst;
    std::reverse(flipped.s.groups.begin(), flipped.s.groups.end());
    std::reverse(flipped.nbas.begin(), flipped.nbas.end());
    const build::CentralizedResult r = build::solve_centralized(inst.s, inst.nbas);
    const build::CentralizedResult f = build::solve_centralized(flipped.s, flipped.nbas);
    REQUIRE(r.found == f.found);
    if (!r.found) continue;
    ++found;
    CHECK(r.cost == f.cost);
    CHECK(r.prefix_cost == f.prefix_cost);
  }
  CHECK(found > 30);
}

TEST_CASE("Lemma 2 in practice: each agent's part of the joint lasso is a lasso of its C_n") {
  // The depot's door in miniature: a collector crosses d (leaving it needs o and o2) between g
  // and r; two switch holders with patrol tasks hold o and o2.
  ScenarioBuilder b;
  b.region("g", 0, 0, {"g"})
      .region("w", 1, 0)
      .region("d", 2, 0, {"d"})
      .region("e", 3, 0)
      .region("r", 4, 0, {"r"})
      .region("o", 2, 2, {"o"})
      .region("p1", 3, 2, {"p1"})
      .region("o2", 2, -2, {"o2"})
      .region("p2", 3, -2, {"p2"})
      .edge("g", "w", 1)
      .edge("w", "d", 1)
      .edge("d", "e", 1)
      .edge("e", "r", 1)
      .edge("o", "p1", 1)
      .edge("o2", "p2", 1)
      .self_loop_weight(0.1)
      .group("collectors", {"g", "w", "d", "e", "r"}, "", {{"c1", "g"}})
      .group("left", {"o", "p1"}, "", {{"s1", "p1"}})
      .group("right", {"o2", "p2"}, "", {{"s2", "p2"}});
  const auto s = b.build();
  // []<> g && []<> r && [](d -> o && o2): the door's invariant, with g and r phases.
  const automata::Buchi collector = BuchiBuilder({"g", "r", "d", "o", "o2"}, 3, 0)
                                        .accepting(2)
                                        .edge(0, 0, {{"!g", "!d"}, {"!g", "o", "o2"}})
                                        .edge(0, 1, {{"g", "!d"}, {"g", "o", "o2"}})
                                        .edge(1, 1, {{"!r", "!d"}, {"!r", "o", "o2"}})
                                        .edge(1, 2, {{"r", "!d"}, {"r", "o", "o2"}})
                                        .edge(2, 0, {{"!g", "!d"}, {"!g", "o", "o2"}})
                                        .edge(2, 1, {{"g", "!d"}, {"g", "o", "o2"}})
                                        .build();
  const std::vector<automata::Buchi> nbas{collector, testing::infinitely_often("p1"),
                                          testing::infinitely_often("p2")};
  const build::CentralizedResult r = build::solve_centralized(s, nbas);
  const JointRef ref(s, nbas);
  check_lasso(ref, r);
  CHECK(r.cost == doctest::Approx(reference_optimum(ref, 1.0)));

  std::size_t agent = 0;
  for (std::size_t g = 0; g < s.groups.size(); ++g, ++agent) {
    const build::Fts fts = build::build_fts(s, g, nbas[g].props);
    const build::Product p = build::build_product(fts, nbas[g]);
    const auto& a = r.agents[agent];
    std::vector<std::uint32_t> states;
    for (std::size_t t = 0; t < a.prefix.size() + a.suffix.size(); ++t) {
      const bool pre = t < a.prefix.size();
      const auto region =
          fts.local_index(*s.workspace.find(pre ? a.prefix[t] : a.suffix[t - a.prefix.size()]));
      REQUIRE(region.has_value());
      const auto st =
          p.find(*region, pre ? a.prefix_buchi[t] : a.suffix_buchi[t - a.prefix.size()]);
      REQUIRE(st.has_value());
      states.push_back(*st);
    }
    CHECK(states.front() == p.starts[0]);
    bool accepting = false;
    for (std::size_t t = 0; t + 1 < states.size(); ++t) {
      const bool edge = std::any_of(p.edges.begin(), p.edges.end(), [&](const auto& e) {
        return e.from == states[t] && e.to == states[t + 1];
      });
      CHECK(edge);
      if (t >= r.prefix_length) accepting = accepting || p.accepting[states[t]];
    }
    CHECK(accepting);
  }
  // The collector's crossings are couple-edges in C_n, joint moves in the centralized product:
  // whenever it leaves d, both holders stand on their switches.
  const auto& c = r.agents[0];
  std::vector<std::string> cs = c.prefix, l = r.agents[1].prefix, rr = r.agents[2].prefix;
  cs.insert(cs.end(), c.suffix.begin(), c.suffix.end());
  l.insert(l.end(), r.agents[1].suffix.begin(), r.agents[1].suffix.end());
  rr.insert(rr.end(), r.agents[2].suffix.begin(), r.agents[2].suffix.end());
  int crossings = 0;
  for (std::size_t t = 0; t + 1 < cs.size(); ++t)
    if (cs[t] == "d") {
      ++crossings;
      CHECK(l[t] == "o");
      CHECK(rr[t] == "o2");
    }
  CHECK(crossings >= 2);
}

TEST_CASE("the centralized result prints as text and JSON") {
  const auto s = shuttle(0.5, 1.0).build();
  const std::vector<automata::Buchi> nbas{runner_nba(), testing::infinitely_often("k")};
  const build::CentralizedResult r = build::solve_centralized(s, nbas);
  const std::string text = build::format_text(r);
  CHECK(text.find("optimal joint lasso: cost") != std::string::npos);
  CHECK(text.find("r1") != std::string::npos);
  const nlohmann::json j = build::to_json(r);
  CHECK(j["found"] == true);
  CHECK(j["joint_states"]["exact"] == "36");
  CHECK(j["agents"].size() == 2);
  CHECK(j["agents"][0]["agent"] == "r1");
  CHECK(j["cost"].get<double>() == doctest::Approx(r.cost));
  CHECK(j["agents"][1]["prefix"].size() == r.prefix_length + 1);
}

TEST_CASE("true_product helpers read the global label restricted to one task") {
  const automata::Buchi nba = testing::door_nba();
  const std::vector<std::string> on{"o", "o2", "g"};
  const PropSet label = build::task_label(nba, on);
  CHECK(label == 0b110);
  CHECK(build::transition_allowed(nba, 1, 0, label));
  CHECK(build::transition_allowed(nba, 1, 1, label));
  CHECK_FALSE(build::transition_allowed(nba, 1, 0, 0b010));
  CHECK_FALSE(build::transition_allowed(nba, 0, 1, 0b001));  // inside the door without switches
  CHECK_THROWS_AS((void)build::transition_allowed(nba, 5, 0, 0), std::out_of_range);
  const auto s = shuttle(0.5, 1.0).build();
  const std::vector<scenario::RegionId> occupied{
      s.workspace.index.at("rx"), s.workspace.index.at("hh"), s.workspace.index.at("rx")};
  CHECK(build::true_propositions(s.workspace, occupied) == std::vector<std::string>{"h", "x"});
  const auto table = build::region_labels(s.workspace, runner_nba().props);
  CHECK(table[s.workspace.index.at("hh")] == 0b1000);
  CHECK(table[s.workspace.index.at("k")] == 0);
}
