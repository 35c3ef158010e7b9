#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "host/build/product.h"
#include "host/util/error.h"
#include "shared/core/capacity.h"
#include "tests/host/build/fixtures.h"

using namespace couplet;
using couplet::testing::BuchiBuilder;
using couplet::testing::ScenarioBuilder;

namespace {

// A coupled door: the collectors walk A – D – B (D is the door, labelled d); C is in their
// partial workspace but unconnected; the switches o and o2 are in another group's workspace.
ScenarioBuilder door_scenario() {
  ScenarioBuilder b;
  b.path("door.json")
      .region("A", 0, 0)
      .region("D", 2, 0, {"d"})
      .region("B", 5, 0)
      .region("C", 10, 10)
      .region("O", 0, 5, {"o"})
      .region("O2", 5, 5, {"o2"})
      .edge("A", "D", 2.0)
      .edge("D", "B", 3.0)
      .edge("O", "O2", 5.0)
      .edge("B", "O", 4.0)
      .self_loop_weight(0.25)
      .group("collectors", {"A", "D", "B", "C"}, "[](!d U (o && o2))", {{"c1", "A"}, {"c2", "B"}})
      .group("switches", {"O", "O2"}, "[]<> o && []<> o2", {{"s1", "O"}});
  return b;
}

// door_nba() plus a state q2 nothing leads to, which the product must not contain.
automata::Buchi door_nba_with_dead_state() {
  automata::Buchi nba = testing::door_nba();
  nba.accepting.push_back(true);
  nba.edges.push_back({});
  nba.edges[2].push_back({2, {Cube{}}});
  nba.edges[2].push_back({0, {Cube{}}});
  return nba;
}

using EdgeRow = std::tuple<std::string, std::uint32_t, std::string, std::uint32_t, double,
                           std::string>;  // from region, q, to region, q, weight, τ

std::string names_of(PropSet set, const std::vector<std::string>& props) {
  std::string s;
  for (std::size_t i = 0; i < props.size(); ++i)
    if ((set >> i) & 1) s += (s.empty() ? "" : ",") + props[i];
  return s;
}

std::vector<EdgeRow> rows(const scenario::Scenario& s, const build::Fts& fts,
                          const automata::Buchi& nba, const build::Product& p) {
  std::vector<EdgeRow> out;
  for (const auto& e : p.edges) {
    const auto& from = p.states[e.from];
    const auto& to = p.states[e.to];
    out.emplace_back(s.workspace.regions[fts.regions[from.region]].id, from.buchi,
                     s.workspace.regions[fts.regions[to.region]].id, to.buchi, e.weight,
                     e.is_couple() ? names_of(p.requirements.at(e.requirement), nba.props) : "");
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string user_error(auto&& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Algorithm 1 on a coupled door: exactly the expected edges and couple-edges") {
  const auto s = door_scenario().build();
  const automata::Buchi nba = door_nba_with_dead_state();
  const build::Fts fts = build::build_fts(s, 0, nba.props);
  const build::Product p = build::build_product(fts, nba);

  std::vector<EdgeRow> expected;
  for (std::uint32_t q : {0u, 1u}) {
    // Leaving A (no label): !d holds; o && o2 needs both switches.
    expected.push_back({"A", q, "A", 0, 0.25, "o,o2"});
    expected.push_back({"A", q, "A", 1, 0.25, ""});
    expected.push_back({"A", q, "D", 0, 2.0, "o,o2"});
    expected.push_back({"A", q, "D", 1, 2.0, ""});
    // Leaving the door: !d fails on the local label {d}, so only the switches get it out.
    expected.push_back({"D", q, "A", 0, 2.0, "o,o2"});
    expected.push_back({"D", q, "D", 0, 0.25, "o,o2"});
    expected.push_back({"D", q, "B", 0, 3.0, "o,o2"});
    expected.push_back({"B", q, "D", 0, 3.0, "o,o2"});
    expected.push_back({"B", q, "D", 1, 3.0, ""});
    expected.push_back({"B", q, "B", 0, 0.25, "o,o2"});
    expected.push_back({"B", q, "B", 1, 0.25, ""});
  }
  // A couple-edge weighs its distance plus the tie-breaking collaboration cost.
  for (auto& row : expected)
    if (!std::get<5>(row).empty()) std::get<4>(row) += build::kCoupleEdgeCost;
  std::sort(expected.begin(), expected.end());
  CHECK(rows(s, fts, nba, p) == expected);
  CHECK(p.couple_edge_count() == 14);
  CHECK(p.requirements == std::vector<PropSet>{0b110});
}

TEST_CASE("the door product keeps only reachable states, with NBA acceptance and agent starts") {
  const auto s = door_scenario().build();
  const automata::Buchi nba = door_nba_with_dead_state();
  const build::Fts fts = build::build_fts(s, 0, nba.props);
  const build::Product p = build::build_product(fts, nba);
  // A, D, B × {q0, q1}: not the unconnected C, not the NBA state nothing enters.
  CHECK(p.state_count() == 6);
  const std::uint32_t A = 0, D = 1, B = 2, C = 3;
  for (std::uint32_t r : {A, D, B})
    for (std::uint32_t q : {0u, 1u}) CHECK(p.find(r, q).has_value());
  for (std::uint32_t q : {0u, 1u, 2u}) CHECK_FALSE(p.find(C, q).has_value());
  for (std::uint32_t r : {A, D, B}) CHECK_FALSE(p.find(r, 2).has_value());
  for (std::uint32_t i = 0; i < p.state_count(); ++i)
    CHECK(p.accepting[i] == (p.states[i].buchi == 0));
  CHECK(p.accepting_count() == 3);
  REQUIRE(p.starts.size() == 2);
  CHECK(p.starts[0] == *p.find(A, 1));
  CHECK(p.starts[1] == *p.find(B, 1));
  // Edges grouped by ascending source, as the CSR builder keeps them.
  CHECK(std::is_sorted(p.edges.begin(), p.edges.end(),
                       [](const auto& x, const auto& y) { return x.from < y.from; }));
}

TEST_CASE("τ is the smallest requirement; a local label can shrink it; ties go to the first cube") {
  auto b = door_scenario();
  auto s = b.build();
  s.workspace.regions[b.id("B")].labels = {"k"};
  SUBCASE("a cube that uses the local k needs only o") {
    const automata::Buchi nba = BuchiBuilder({"d", "o", "o2", "k"}, 2, 1)
                                    .accepting(0)
                                    .edge(1, 0, {{"o", "o2"}, {"k", "o"}})
                                    .edge(1, 1, {{"!d"}})
                                    .edge(0, 0, {{"o", "o2"}, {"k", "o"}})
                                    .edge(0, 1, {{"!d"}})
                                    .build();
    const build::Fts fts = build::build_fts(s, 0, nba.props);
    const build::Product p = build::build_product(fts, nba);
    for (const EdgeRow& r : rows(s, fts, nba, p)) {
      if (std::get<3>(r) != 0) {
        CHECK(std::get<5>(r) == "");
        continue;
      }
      CHECK(std::get<5>(r) == (std::get<0>(r) == "B" ? "o" : "o,o2"));
    }
    CHECK(p.requirements == std::vector<PropSet>{0b0110, 0b0010});
  }
  SUBCASE("equal sizes: the cube listed first wins") {
    for (bool o_first : {true, false}) {
      auto builder = BuchiBuilder({"d", "o", "o2", "k"}, 1, 0).accepting(0);
      if (o_first)
        builder.edge(0, 0, {{"k", "o"}, {"k", "o2"}, {"!k"}});
      else
        builder.edge(0, 0, {{"k", "o2"}, {"k", "o"}, {"!k"}});
      const automata::Buchi nba = builder.build();
      const build::Fts fts = build::build_fts(s, 0, nba.props);
      const build::Product p = build::build_product(fts, nba);
      for (const EdgeRow& r : rows(s, fts, nba, p))
        CHECK(std::get<5>(r) == (std::get<0>(r) == "B" ? (o_first ? "o" : "o2") : ""));
    }
  }
}

TEST_CASE("a guard needing a local proposition that is absent gives no edge at all") {
  const auto s = door_scenario().build();
  // From q0 only "d && o" leads on: outside the door no requirement of remote props can help.
  const automata::Buchi nba = BuchiBuilder({"d", "o", "o2"}, 2, 0)
                                  .accepting(1)
                                  .edge(0, 1, {{"d", "o"}})
                                  .edge(0, 0, {{"!d"}})
                                  .edge(1, 1, {{}})
                                  .build();
  const build::Fts fts = build::build_fts(s, 0, nba.props);
  const build::Product p = build::build_product(fts, nba);
  for (const EdgeRow& r : rows(s, fts, nba, p))
    if (std::get<1>(r) == 0 && std::get<3>(r) == 1) {
      CHECK(std::get<0>(r) == "D");
      CHECK(std::get<5>(r) == "o");
    }
  // Agent c2 starts at B with q0, so B and D are reached in q0, then q1 everywhere connected.
  CHECK(p.find(2, 0).has_value());
  CHECK(p.find(1, 1).has_value());
}

TEST_CASE("to_model_data fills every field of the image content") {
  const auto s = door_scenario().build();
  const automata::Buchi collectors = door_nba_with_dead_state();
  const automata::Buchi switches =
      BuchiBuilder({"o2", "o"}, 1, 0).accepting(0).edge(0, 0, {{}}).build();
  const std::vector<automata::Buchi> all{collectors, switches};
  const auto global = build::global_propositions(all);
  CHECK(global == std::vector<std::string>{"d", "o", "o2"});

  const build::Product p0 =
      build::build_product(build::build_fts(s, 0, collectors.props), collectors);
  const image::ModelData m = build::to_model_data(s, 0, collectors, p0, global);
  CHECK(m.group == "collectors");
  CHECK(m.group_index == 0);
  CHECK(m.task == "[](!d U (o && o2))");
  CHECK(m.speed == 1.0f);
  CHECK(m.props == collectors.props);
  CHECK(m.prop_global == std::vector<std::uint8_t>{0, 1, 2});
  CHECK(m.remote == 0b110);
  REQUIRE(m.regions.size() == 4);
  CHECK(m.regions[1].name == "D");
  CHECK(m.regions[1].global_id == 1);
  CHECK(m.regions[1].x == 2.0f);
  CHECK(m.regions[1].labels == 0b001);
  CHECK(m.regions[3].name == "C");
  CHECK(m.fts_edges.size() == 8);  // A: 2, D: 3, B: 2, C: 1 (self-loops included)
  REQUIRE(m.border_edges.size() == 1);
  CHECK(m.border_edges[0].from == 2);
  CHECK(m.border_edges[0].to_global == 4);
  CHECK(m.border_edges[0].weight == 4.0f);
  CHECK(m.buchi_states == 3);
  CHECK(m.buchi_initial == 1);
  CHECK(m.buchi_accepting == std::vector<bool>{true, false, true});
  CHECK(m.buchi_edges.size() == 6);
  CHECK(m.states.size() == p0.state_count());
  CHECK(m.accepting == p0.accepting);
  REQUIRE(m.edges.size() == p0.edge_count());
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    CHECK(m.edges[i].from == p0.edges[i].from);
    CHECK(m.edges[i].requirement == p0.edges[i].requirement);
    CHECK(m.edges[i].weight == static_cast<float>(p0.edges[i].weight));
  }
  CHECK(m.requirements == p0.requirements);
  REQUIRE(m.starts.size() == 2);
  CHECK(m.starts[1].agent == "c2");
  CHECK(m.starts[1].agent_index == 1);
  CHECK(m.starts[1].state == p0.starts[1]);

  const build::Product p1 = build::build_product(build::build_fts(s, 1, switches.props), switches);
  const image::ModelData m1 = build::to_model_data(s, 1, switches, p1, global);
  CHECK(m1.prop_global == std::vector<std::uint8_t>{2, 1});
  CHECK(m1.remote == 0);
  REQUIRE(m1.starts.size() == 1);
  CHECK(m1.starts[0].agent_index == 2);  // after the two collectors
  REQUIRE(m1.border_edges.size() == 1);
  CHECK(m1.border_edges[0].to_global == 2);  // O → B
}

namespace {

// A line of n regions r0 – r1 – … in one group.
scenario::Scenario line(int n) {
  ScenarioBuilder b;
  b.path("big.json");
  for (int i = 0; i < n; ++i) b.region(testing::numbered("r", i), i, 0);
  for (int i = 0; i + 1 < n; ++i)
    b.edge(testing::numbered("r", i), testing::numbered("r", i + 1), 1.0);
  std::vector<std::string> all;
  for (int i = 0; i < n; ++i) all.push_back(testing::numbered("r", i));
  b.group("big", all, "", {{"b1", "r0"}});
  return b.build();
}

// k states; state i goes to each of the next `fanout` states (mod k) on any letter.
automata::Buchi ring(std::uint32_t k, std::uint32_t fanout) {
  automata::Buchi nba;
  nba.accepting.assign(k, false);
  nba.accepting[0] = true;
  nba.edges.resize(k);
  for (std::uint32_t i = 0; i < k; ++i)
    for (std::uint32_t j = 1; j <= fanout; ++j) nba.edges[i].push_back({(i + j) % k, {Cube{}}});
  return nba;
}

std::string capacity_error(const scenario::Scenario& s, const automata::Buchi& nba) {
  return user_error([&] {
    const build::Product p = build::build_product(build::build_fts(s, 0, nba.props), nba);
    const std::vector<automata::Buchi> all{nba};
    (void)build::to_model_data(s, 0, nba, p, build::global_propositions(all));
  });
}

}  // namespace

TEST_CASE("models above the firmware capacities are refused, naming the limit and the size") {
  CHECK(capacity_error(line(1000), ring(10, 1)) ==
        "big.json: group 'big': product has 10000 states; the firmware holds at most 8192 "
        "(kMaxProductStates)");
  CHECK(capacity_error(line(1100), ring(1, 1)) ==
        "big.json: group 'big': partial workspace has 1100 regions; the firmware holds at most "
        "1024 (kMaxRegions)");
  CHECK(capacity_error(line(1000), ring(8, 8)) ==
        "big.json: group 'big': product has 191872 edges; the firmware holds at most 65536 "
        "(kMaxProductEdges)");
  CHECK(capacity_error(line(10), ring(65, 1)) ==
        "big.json: group 'big': Büchi automaton has 65 states; the firmware holds at most 64 "
        "(kMaxBuchiStates)");
  // Within every limit: no error.
  CHECK(capacity_error(line(100), ring(8, 2)) == "");
}

TEST_CASE("more distinct requirement sets than the table holds are refused") {
  // 8 regions carry every combination of the local l0..l2; 7 remote propositions r0..r6 label
  // another group's regions. From NBA state k, leaving a region with local label j needs the
  // remote set k*8+j+1, so 10 states give 80 distinct sets.
  ScenarioBuilder b;
  b.path("req.json");
  std::vector<std::string> own, other;
  for (int j = 0; j < 8; ++j) {
    std::vector<std::string> labels;
    for (int bit = 0; bit < 3; ++bit)
      if ((j >> bit) & 1) labels.push_back(testing::numbered("l", bit));
    b.region(testing::numbered("a", j), j, 0, labels);
    own.push_back(testing::numbered("a", j));
  }
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) b.edge(own[i], own[j], 1.0);
  for (int r = 0; r < 7; ++r) {
    b.region(testing::numbered("h", r), r, 5, {testing::numbered("r", r)});
    other.push_back(testing::numbered("h", r));
  }
  b.group("many", own, "", {{"m1", "a0"}}).group("helpers", other, "", {{"h1", "h0"}});
  const auto s = b.build();

  automata::Buchi nba;
  nba.props = {"l0", "l1", "l2", "r0", "r1", "r2", "r3", "r4", "r5", "r6"};
  const std::uint32_t k = 10;
  nba.accepting.assign(k, true);
  nba.edges.resize(k);
  for (std::uint32_t q = 0; q < k; ++q) {
    automata::BuchiEdge e{(q + 1) % k, {}};
    for (PropSet j = 0; j < 8; ++j) {
      const PropSet remote = static_cast<PropSet>(q * 8 + j + 1) << 3;
      e.guard.push_back(Cube{j | remote, (~j) & 0b111});
    }
    nba.edges[q].push_back(e);
  }
  const build::Fts fts = build::build_fts(s, 0, nba.props);
  CHECK(fts.remote == (PropSet{0b1111111} << 3));
  CHECK(user_error([&] { (void)build::build_product(fts, nba); }) ==
        "req.json: group 'many': product needs 80 distinct couple-edge requirement sets; the "
        "firmware holds at most 64 (kMaxRequirements)");
}

TEST_CASE("build_product rejects a malformed automaton") {
  const auto s = door_scenario().build();
  automata::Buchi nba = testing::door_nba();
  nba.edges[0][0].target = 7;
  const build::Fts fts = build::build_fts(s, 0, nba.props);
  CHECK_THROWS_AS((void)build::build_product(fts, nba), std::invalid_argument);
}

TEST_CASE("run.couple_weight is added to every couple-edge and to nothing else") {
  auto s = door_scenario().build();
  s.run.couple_weight = 2.0;
  const automata::Buchi nba = door_nba_with_dead_state();
  const build::Fts fts = build::build_fts(s, 0, nba.props);
  const build::Product p = build::build_product(fts, nba);
  const build::Product plain =
      build::build_product(build::build_fts(door_scenario().build(), 0, nba.props), nba);
  REQUIRE(p.edges.size() == plain.edges.size());
  for (std::size_t i = 0; i < p.edges.size(); ++i) {
    INFO(i);
    CHECK(p.edges[i].weight ==
          doctest::Approx(plain.edges[i].weight + (p.edges[i].is_couple() ? 2.0 : 0.0)));
  }
}
