// The union agent model of Sec. VI on the depot (collectors inherited by belt_t and belt_m
// agents) and on small hand-made scenarios: sizes, bridges against the workspace and the
// entered task, inheritance and return plans against reference searches, and the error values.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>

#include "shared/model/union_model.h"
#include "shared/planner/planner.h"
#include "tests/shared/union/support.h"

using namespace couplet;
using namespace couplet::testing;
using model::Part;
using planner::StateId;

namespace {

// Static storage, as in the firmware (too large for a test's stack).
model::UnionStore<> g_store;
planner::PlannerStorage<model::kMaxUnionStates> g_storage;
planner::PlanBuffer<> g_plan;
planner::PlanBuffer<> g_back;

bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b));
}

// Checks the structure every union plan has: a lasso whose suffix is a cycle of the target
// part's own product through one of its accepting states.
void check_plan(const Built& b, const model::UnionModel& u, const planner::Plan& plan,
                const model::UnionPlan& r, std::size_t own, std::size_t inherited, Part to,
                double alpha) {
  const std::size_t target_group = to == Part::kOwn ? own : inherited;
  const auto target_edges = product_edges(b.models.groups[target_group].product);
  REQUIRE(plan.size() > plan.gamma());
  REQUIRE(plan.gamma() > 0);
  const StateId a = plan.state(plan.gamma());
  CHECK(a == r.accepting);
  CHECK(u.part(a) == to);
  CHECK(u.accepting[a] == 1);
  CHECK(b.models.groups[target_group].product.accepting[u.local_state(a)]);
  // The suffix: states of the target part, each step (and the closing one) an edge of that
  // product.
  for (std::uint32_t i = plan.gamma(); i < plan.size(); ++i) {
    const StateId x = plan.state(i);
    const StateId y = plan.state(plan.next(i));
    CHECK(u.part(x) == to);
    CHECK(target_edges.count({u.local_state(x), u.local_state(y)}) == 1);
  }
  // The prefix: every step is an edge of the union; its last stretch lies in the target part.
  std::uint32_t bridges = 0;
  for (std::uint32_t i = 0; i + 1 <= plan.gamma(); ++i) {
    CHECK(planner::edge_between(u.graph, plan.state(i), plan.state(i + 1)).has_value());
    if (u.is_bridge(plan.state(i), plan.state(i + 1))) ++bridges;
  }
  CHECK(bridges >= 1);
  CHECK(u.part(r.entry) == to);
  CHECK(r.entry_index >= 1);
  CHECK(u.part(plan.state(r.entry_index - 1)) != to);
  for (std::uint32_t i = r.entry_index; i <= plan.gamma(); ++i) CHECK(u.part(plan.state(i)) == to);
  CHECK(near(r.cost, r.prefix_cost + alpha * r.suffix_cost));
  CHECK(near(r.prefix_cost, plan.prefix_cost()));
  CHECK(near(r.suffix_cost, plan.suffix_cost()));
}

}  // namespace

TEST_CASE("depot: the union of a belt group with the collectors has both products and fits") {
  const Built& b = depot();
  const std::size_t collectors = b.group("collectors");
  for (const char* name : {"belt_t", "belt_m"}) {
    INFO(name);
    const std::size_t own = b.group(name);
    REQUIRE(g_store.build(b.images[own], b.images[collectors]) == Status::kOk);
    const auto& st = g_store.stats();
    const auto& op = b.models.groups[own].product;
    const auto& ip = b.models.groups[collectors].product;
    MESSAGE(std::string(name) << " ∪ collectors: " << st.states << " states (" << st.own_states
                              << " + " << st.inherited_states << "), " << st.edges << " edges ("
                              << st.own_edges << " + " << st.inherited_edges << " + "
                              << st.bridges() << " bridges: " << st.bridges_in << " in, "
                              << st.bridges_out << " out, " << st.couple_bridges << " coupled), "
                              << st.links << " links, " << st.border_pairs_in << "/"
                              << st.border_pairs_out << " bordered pairs, " << st.unmatched
                              << " unmatched, " << st.requirements << " requirements; store "
                              << g_store.bytes() << " bytes");
    CHECK(st.own_states == op.state_count());
    CHECK(st.inherited_states == ip.state_count());
    CHECK(st.states == op.state_count() + ip.state_count());
    CHECK(st.own_edges == op.edge_count());
    CHECK(st.inherited_edges == ip.edge_count());
    CHECK(st.bridges_in > 0);
    CHECK(st.bridges_out > 0);
    CHECK(st.edges == st.own_edges + st.inherited_edges + st.bridges());
    CHECK(st.states <= model::kMaxUnionStates);
    CHECK(st.edges <= model::kMaxUnionEdges);
    CHECK(st.links <= model::kMaxUnionLinks);

    const model::UnionModel u = g_store.model();
    CHECK(u.state_count() == st.states);
    CHECK(u.graph.edge_count() == st.edges);
    CHECK(u.products.edge_count() == st.own_edges + st.inherited_edges);
    CHECK(planner::validate_graph(u.graph) == Status::kOk);
    CHECK(planner::validate_graph(u.products) == Status::kOk);
    CHECK(u.own_group == own);
    CHECK(u.inherited_group == collectors);

    std::uint32_t couples = 0;
    // The per-state maps: each union state is its product's state, with its region and
    // acceptance, and the bridge-less graph is exactly the two products.
    for (StateId s = 0; s < u.state_count(); ++s) {
      const bool mine = u.part(s) == Part::kOwn;
      const auto& gb = b.models.groups[mine ? own : collectors];
      const StateId l = u.local_state(s);
      CHECK(u.union_state(u.part(s), l) == s);
      REQUIRE(l < gb.product.state_count());
      CHECK(u.region_global[u.state_region[s]] == gb.fts.regions[gb.product.states[l].region]);
      CHECK(u.state_q[s] == gb.product.states[l].buchi);
      CHECK((u.accepting[s] == 1) == gb.product.accepting[l]);
      // Edges (target, weight, τ in global bits): couple-edges stay couple-edges, in both
      // graphs.
      std::multiset<std::tuple<StateId, float, PropSet>> got, got_all, want;
      const auto tau = [&](std::uint8_t r) {
        return r == planner::kNoRequirement ? PropSet{0} : u.requirements[r];
      };
      for (std::uint32_t i = u.products.begin(s); i < u.products.end(s); ++i)
        got.insert({u.local_state(u.products.targets[i]), u.products.weights[i],
                    tau(u.products.requirement[i])});
      for (std::uint32_t i = u.graph.begin(s); i < u.graph.end(s); ++i)
        if (!u.is_bridge(s, u.graph.targets[i]))
          got_all.insert(
              {u.local_state(u.graph.targets[i]), u.graph.weights[i], tau(u.graph.requirement[i])});
      for (const auto& e : gb.product.edges)
        if (e.from == l)
          want.insert({e.to, static_cast<float>(e.weight),
                       e.is_couple()
                           ? to_global(b, gb.nba.props, gb.product.requirements[e.requirement])
                           : PropSet{0}});
      CHECK(got == want);
      CHECK(got_all == want);
      if (!mine)
        for (const auto& e : gb.product.edges) couples += e.from == l && e.is_couple() ? 1 : 0;
      for (const StateId t : u.states_at(u.state_region[s]))
        CHECK(u.state_region[t] == u.state_region[s]);
    }
    CHECK(couples > 0);  // the collectors' door
    std::uint32_t grouped = 0;
    for (std::uint32_t r = 0; r < u.region_count(); ++r)
      grouped += static_cast<std::uint32_t>(u.states_at(r).size());
    CHECK(grouped == u.state_count());
    CHECK(u.accepting_of(Part::kOwn).size() == op.accepting_count());
    CHECK(u.accepting_of(Part::kInherited).size() == ip.accepting_count());
  }
}

TEST_CASE("depot: every bridge joins bordering regions and respects the entered task") {
  const Built& b = depot();
  const std::size_t collectors = b.group("collectors");
  const auto steps = workspace_steps(b.scenario);
  for (const char* name : {"belt_t", "belt_m"}) {
    INFO(name);
    const std::size_t own = b.group(name);
    REQUIRE(g_store.build(b.images[own], b.images[collectors]) == Status::kOk);
    const model::UnionModel u = g_store.model();
    const auto got = bridges_of(u);
    REQUIRE(!got.empty());
    for (const UEdge& e : got) {
      const std::uint32_t gu = u.region_global[u.state_region[e.from]];
      const std::uint32_t gv = u.region_global[u.state_region[e.to]];
      INFO(b.scenario.workspace.regions[gu].id << " -> " << b.scenario.workspace.regions[gv].id);
      CHECK(steps.count({gu, gv}) == 1);
      // The weight is the workspace edge's distance.
      double w = -1.0;
      for (const auto& we : b.scenario.workspace.edges)
        if ((we.from == gu && we.to == gv) || (!we.directed && we.from == gv && we.to == gu))
          w = we.weight;
      CHECK(std::fabs(e.weight - w) < 1e-4);
      // The target's Büchi state follows an edge from the entered task's initial state whose
      // guard holds on the label being left (plus τ on a couple-edge, and only with it).
      const bool in = u.part(e.to) == Part::kInherited;
      const auto& A = b.models.groups[in ? own : collectors];
      const auto& B = b.models.groups[in ? collectors : own];
      const PropSet label = label_over(b.scenario, gu, B.nba.props, A.nba.props);
      PropSet tau_local = 0;
      for (std::size_t p = 0; p < B.nba.props.size(); ++p)
        if (to_global(b, B.nba.props, PropSet{1} << p) & e.tau) tau_local |= PropSet{1} << p;
      CHECK((tau_local & ~B.fts.remote) == 0);
      bool found = false;
      for (const auto& be : B.nba.edges[B.nba.initial]) {
        if (be.target != u.state_q[e.to]) continue;
        found = true;
        CHECK(guard_holds(be.guard, label | tau_local));
        if (e.tau != 0) CHECK_FALSE(guard_holds(be.guard, label));
      }
      CHECK(found);
    }
    // And exactly the bridges the host's own types call for.
    const auto want = expected_bridges(b, own, collectors);
    REQUIRE(got.size() == want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].from == want[k].from);
      CHECK(got[k].to == want[k].to);
      CHECK(std::fabs(got[k].weight - want[k].weight) < 1e-4);
      CHECK(got[k].tau == want[k].tau);
    }
  }
}

TEST_CASE("depot: every belt agent inherits the collectors' task and can return to its own") {
  const Built& b = depot();
  const std::size_t collectors = b.group("collectors");
  const double alpha = b.scenario.run.suffix_weight;
  const auto ws = g_storage.workspace();
  int planned = 0;
  for (const char* name : {"belt_t", "belt_m"}) {
    const std::size_t own = b.group(name);
    REQUIRE(g_store.build(b.images[own], b.images[collectors]) == Status::kOk);
    const model::UnionModel u = g_store.model();
    const auto& img = b.images[own];
    for (std::uint32_t k = 0; k < img.start_count(); ++k) {
      const auto& agent = b.scenario.groups[own].agents[k];
      INFO(agent.id);
      const StateId from = u.union_state(Part::kOwn, img.start_state(k));
      const auto r = model::plan_inheritance(u, from, alpha, ws, g_plan);
      REQUIRE(r.ok());
      ++planned;
      // The prefix starts at the agent's current region, from one of its own states there.
      CHECK(u.part(g_plan.state(0)) == Part::kOwn);
      CHECK(u.region_global[u.state_region[g_plan.state(0)]] == agent.start);
      CHECK(r->source == g_plan.state(0));
      CHECK(r->sources == u.states_at(u.state_region[from]).size());
      check_plan(b, u, g_plan, *r, own, collectors, Part::kInherited, alpha);
      CHECK(near(r->cost, reference_union_plan(u, from, Part::kInherited, alpha)));
      if (k == 0) {
        std::string route;
        for (std::uint32_t i = 0; i < g_plan.size(); ++i) {
          if (i == g_plan.gamma()) route += "| ";
          route +=
              b.scenario.workspace.regions[u.region_global[u.state_region[g_plan.state(i)]]].id;
          route += u.part(g_plan.state(i)) == Part::kOwn ? "' " : " ";
        }
        MESSAGE(agent.id << " route (' = own part): " << route);
      }
      MESSAGE(agent.id << " inherits: bid " << r->cost << " (prefix " << r->prefix_cost
                       << ", suffix " << r->suffix_cost << ", " << g_plan.gamma() << "+"
                       << g_plan.suffix_length() << " states)");

      // Return from where the inherited lasso cycles, and from its entry into the collectors'
      // product: back into the own product and on to the agent's own lasso.
      for (const StateId back_from : {r->accepting, r->entry}) {
        const auto back = model::plan_return(u, back_from, alpha, ws, g_back);
        REQUIRE(back.ok());
        CHECK(u.part(g_back.state(0)) == Part::kInherited);
        CHECK(u.state_region[g_back.state(0)] == u.state_region[back_from]);
        check_plan(b, u, g_back, *back, own, collectors, Part::kOwn, alpha);
        CHECK(near(back->cost, reference_union_plan(u, back_from, Part::kOwn, alpha)));
      }
    }
  }
  CHECK(planned == 10);
}

TEST_CASE("depot: a union store too small says so, and how much it needed") {
  const Built& b = depot();
  const std::size_t collectors = b.group("collectors");
  const std::size_t own = b.group("belt_t");
  REQUIRE(g_store.build(b.images[own], b.images[collectors]) == Status::kOk);
  const model::UnionStats full = g_store.stats();

  SUBCASE("states") {
    static model::UnionStore<64, 4096> small;
    CHECK(small.build(b.images[own], b.images[collectors]) == Status::kCapacityExceeded);
    CHECK(small.stats().states == full.states);
    CHECK(small.state_count() == 0);
    CHECK(small.view().state_count == 0);
  }
  SUBCASE("edges: the products fit, the bridges do not") {
    constexpr std::size_t kEdges = 785;  // between the depot products (779) and the union
    REQUIRE(full.own_edges + full.inherited_edges <= kEdges);
    REQUIRE(full.edges > kEdges);
    static model::UnionStore<model::kMaxUnionStates, kEdges> small;
    CHECK(small.build(b.images[own], b.images[collectors]) == Status::kCapacityExceeded);
    CHECK(small.stats().edges == full.edges);
    CHECK(small.state_count() == 0);
  }
  SUBCASE("regions") {
    static model::UnionStore<model::kMaxUnionStates, model::kMaxUnionEdges, 16> small;
    CHECK(small.build(b.images[own], b.images[collectors]) == Status::kCapacityExceeded);
    CHECK(small.stats().regions == full.regions);
  }
  SUBCASE("bridge links") {
    static model::UnionStore<model::kMaxUnionStates, model::kMaxUnionEdges, model::kMaxUnionRegions,
                             2>
        small;
    CHECK(small.build(b.images[own], b.images[collectors]) == Status::kCapacityExceeded);
    CHECK(small.stats().links >= full.links);
  }
  SUBCASE("a failed build empties a store that held a model") {
    // Room for belt_t's union, not for belt_m's (a larger product).
    constexpr std::size_t kStates = 250;
    const std::size_t belt_m = b.models.groups[b.group("belt_m")].product.state_count() +
                               b.models.groups[collectors].product.state_count();
    REQUIRE(full.states <= kStates);
    REQUIRE(belt_m > kStates);
    static model::UnionStore<kStates> store;
    REQUIRE(store.build(b.images[own], b.images[collectors]) == Status::kOk);
    CHECK(store.state_count() == full.states);
    CHECK(store.build(b.images[b.group("belt_m")], b.images[collectors]) ==
          Status::kCapacityExceeded);
    CHECK(store.state_count() == 0);
    CHECK(store.model().state_count() == 0);
  }
}

TEST_CASE("depot: the searches refuse bad arguments and small storage with error values") {
  const Built& b = depot();
  const std::size_t collectors = b.group("collectors");
  const std::size_t own = b.group("belt_m");
  REQUIRE(g_store.build(b.images[own], b.images[collectors]) == Status::kOk);
  const model::UnionModel u = g_store.model();
  const auto ws = g_storage.workspace();
  const StateId start = b.images[own].start_state(0);
  const StateId inherited_state = u.union_state(Part::kInherited, 0);

  CHECK(model::plan_inheritance(u, inherited_state, 1.0, ws, g_plan).status() ==
        Status::kInvalidArgument);
  CHECK(model::plan_return(u, start, 1.0, ws, g_plan).status() == Status::kInvalidArgument);
  CHECK(model::plan_inheritance(u, u.state_count(), 1.0, ws, g_plan).status() ==
        Status::kOutOfRange);
  CHECK(model::plan_inheritance(u, start, -1.0, ws, g_plan).status() == Status::kInvalidArgument);
  CHECK(model::plan_inheritance(u, start, std::nan(""), ws, g_plan).status() ==
        Status::kInvalidArgument);
  static planner::PlannerStorage<64> tiny;
  CHECK(model::plan_inheritance(u, start, 1.0, tiny.workspace(), g_plan).status() ==
        Status::kCapacityExceeded);
  planner::PlanBuffer<4> short_plan;
  CHECK(model::plan_inheritance(u, start, 1.0, ws, short_plan).status() ==
        Status::kCapacityExceeded);
  CHECK(short_plan.size() == 0);
  // The same call with room succeeds.
  CHECK(model::plan_inheritance(u, start, 1.0, ws, g_plan).ok());

  model::UnionOptions bad;
  bad.couple_weight = -1.0f;
  CHECK(g_store.build(b.images[own], b.images[collectors], bad) == Status::kInvalidArgument);
  CHECK(g_store.state_count() == 0);
}

namespace {

// A worker (a0, a1, m) next to a boss (m, b0, b1); m belongs to both. The boss may leave a
// k-region only while o holds: o labels only the worker's a0, so it is remote for the boss, and
// entering the boss's task from a1 (labelled k) is a couple-edge needing o.
const char* const kWorkerBoss = R"({
  "name": "worker-boss",
  "workspace": {
    "regions": [
      {"id": "a0", "pos": [0, 0], "labels": ["o", "w"]},
      {"id": "a1", "pos": [1, 0], "labels": ["k"]},
      {"id": "m", "pos": [0, 1]},
      {"id": "b0", "pos": [2, 0], "labels": ["x"]},
      {"id": "b1", "pos": [1, 1], "labels": ["k"]},
      {"id": "far", "pos": [5, 5], "labels": ["y"]}
    ],
    "edges": [["a0", "a1"], ["a1", "b0"], ["a0", "m"], ["m", "b1"], ["b0", "b1"], ["b0", "far"]]
  },
  "groups": [
    {"name": "boss", "workspace": ["m", "b0", "b1"], "task": "[](k -> o) && []<> x",
     "importance": 2, "agents": [{"id": "B", "start": "b1"}]},
    {"name": "worker", "workspace": ["a0", "a1", "m"], "task": "[]<> w && []<> k",
     "importance": 1, "inherits": ["boss"], "agents": [{"id": "W", "start": "a1"}]},
    {"name": "loner", "workspace": ["far"], "task": "[]<> y",
     "agents": [{"id": "L", "start": "far"}]}
  ]
})";

}  // namespace

TEST_CASE("worker-boss: a coupled bridge, a shared region, and exactly the expected bridges") {
  const auto b = from_text(kWorkerBoss);
  const std::size_t boss = b->group("boss");
  const std::size_t worker = b->group("worker");
  for (const float cw : {0.0f, 2.5f}) {
    INFO("couple weight " << cw);
    model::UnionOptions options;
    options.couple_weight = cw;
    REQUIRE(g_store.build(b->images[worker], b->images[boss], options) == Status::kOk);
    const model::UnionModel u = g_store.model();
    const auto got = bridges_of(u);
    const auto want = expected_bridges(*b, worker, boss, cw);
    REQUIRE(got.size() == want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].from == want[k].from);
      CHECK(got[k].to == want[k].to);
      CHECK(std::fabs(got[k].weight - want[k].weight) < 1e-4);
      CHECK(got[k].tau == want[k].tau);
    }
    const auto& ws_ = b->scenario.workspace;
    const auto o_bit = PropSet{1} << (std::find(b->models.global_props.begin(),
                                                b->models.global_props.end(), "o") -
                                      b->models.global_props.begin());
    bool coupled_from_a1 = false, shared_m = false, back_to_a0 = false;
    for (const UEdge& e : got) {
      const std::string from = ws_.regions[u.region_global[u.state_region[e.from]]].id;
      const std::string to = ws_.regions[u.region_global[u.state_region[e.to]]].id;
      if (from == "a1" && to == "b0") {
        CHECK(e.tau == o_bit);  // leaving k needs o, which only the worker's area provides
        CHECK(std::fabs(e.weight - (1.0 + cw)) < 1e-4);
        coupled_from_a1 = true;
      }
      if (from == "m" && to == "m" && u.part(e.from) == Part::kOwn) {
        CHECK(e.tau == 0);
        CHECK(e.weight == 0.0);  // the same place: the boss's waiting loop
        shared_m = true;
      }
      if (from == "m" && to == "a0") back_to_a0 = true;
      CHECK(from != "far");
      CHECK(to != "far");
    }
    CHECK(coupled_from_a1);
    CHECK(shared_m);
    CHECK(back_to_a0);
    CHECK(u.stats.couple_bridges > 0);
    CHECK(u.stats.requirements >= 1);

    // The worker inherits from a1 and comes back.
    const auto ws = g_storage.workspace();
    const StateId from = u.union_state(Part::kOwn, b->images[worker].start_state(0));
    const auto r = model::plan_inheritance(u, from, 1.0, ws, g_plan);
    REQUIRE(r.ok());
    check_plan(*b, u, g_plan, *r, worker, boss, Part::kInherited, 1.0);
    CHECK(near(r->cost, reference_union_plan(u, from, Part::kInherited, 1.0)));
    const auto back = model::plan_return(u, r->accepting, 1.0, ws, g_back);
    REQUIRE(back.ok());
    check_plan(*b, u, g_back, *back, worker, boss, Part::kOwn, 1.0);
    CHECK(near(back->cost, reference_union_plan(u, r->accepting, Part::kOwn, 1.0)));
  }
}

TEST_CASE("worker-boss: no bordered pair means no inheritance, and images must share a workspace") {
  const auto b = from_text(kWorkerBoss);
  const std::size_t boss = b->group("boss");
  const std::size_t loner = b->group("loner");
  // The loner's region borders b0 only through the boss; the boss's partial workspace and the
  // loner's do touch (b0 - far), but the worker's and the loner's do not.
  REQUIRE(g_store.build(b->images[b->group("worker")], b->images[loner]) == Status::kOk);
  const model::UnionModel u = g_store.model();
  CHECK(u.stats.bridges() == 0);
  CHECK(model::plan_inheritance(u, 0, 1.0, g_storage.workspace(), g_plan).status() ==
        Status::kNotFound);
  CHECK(g_plan.size() == 0);

  // The loner and the boss border: the loner can take the boss's task.
  REQUIRE(g_store.build(b->images[loner], b->images[boss]) == Status::kOk);
  CHECK(g_store.stats().bridges_in > 0);
  CHECK(model::plan_inheritance(g_store.model(), 0, 1.0, g_storage.workspace(), g_plan).ok());

  // Images of two deployments (different workspaces) do not make a union.
  const Built& d = depot();
  CHECK(g_store.build(b->images[loner], d.images[d.group("collectors")]) ==
        Status::kInvalidArgument);
  CHECK(g_store.state_count() == 0);
}
