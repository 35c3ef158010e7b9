// The union agent model Ũ_ij of Sec. VI (Algorithm 4): an inheritor j's own product and a broken
// agent i's product side by side, joined by bridge edges between bordering regions that are
// checked against the task being entered, in fixed storage; and the inheritance and return
// searches on it (Algorithm 4, lines 18-19).
//
// Numbering. Union state u < own_states is state u of j's own product (Part::kOwn); u ≥
// own_states is state u − own_states of i's product (Part::kInherited). Regions are numbered the
// same way (own regions first), so each union region belongs to one part.
//
// Bridges (Algorithm 4, lines 6-18, docs/design.md §3.6 and §3.10). For every bordered position
// pair (π_a, π_b), π_a a region of part A and π_b a region of the other part B — a border edge
// π_a → π_b of A's FTS whose target is B's region with that global id, or one region shared by
// both partial workspaces (then π_b = π_a, weight = B's waiting loop) — and every state ⟨π_a, q_a⟩
// of A (any Büchi state: entering B deposits A's automaton state, Sec. VI), the union has
//     ⟨π_a, q_a⟩ → ⟨π_b, q_b⟩   for every NBA edge q_0^B → q_b of B's automaton
// whose guard holds on L_B(π_a), the label of the region being left, when ⟨π_b, q_b⟩ is a state
// of B's product. Entering B's product from its *initial* Büchi state is the faithful reading of
// "c̃_pj|F composed with Q_0^{pi,*}|B": the inheritor starts the inherited task afresh at π_a, and
// the search then reaches B's accepting states through B's own edges. (Entering from any Büchi
// state of B would let a bridge skip obligations the broken agent had not met.) A guard that
// holds only with remote propositions of B's task gives a couple-edge with τ =
// smallest_requirement; a guard that cannot hold gives no bridge. A target pair ⟨π_b, q_b⟩ that
// B's product does not hold (it keeps only states reachable from B's starts) gives no bridge
// either; UnionStats::unmatched counts them.
// Bridges own → inherited serve the inheritance, inherited → own the return ("reversing above
// method"). Weight: the border edge's distance (+ UnionOptions::couple_weight on a couple-edge).
//
// The label L_B(π_a). A region of A's partial workspace is labelled, in A's image, over A's
// propositions only; it is read over B's propositions through the deployment's global ids, so a
// proposition of B's task that A's task does not mention reads false at π_a. That is exact for
// every proposition both tasks use, and safe for B's remote propositions (they occur only
// positively, docs/design.md §3.3: a false reading can only turn an edge into a couple-edge or drop
// it). It is not exact for a local proposition of B's that labels π_a but is unknown to A's task
// (in the depot there is none: the collectors share only b with the belt areas, and the belt tasks
// use b). For a region both partial workspaces hold, B's own label is used.
//
// Capacities (firmware rules: fixed, checked, errors as values). The depot (configs/
// warehouse.json) needs: belt_t ∪ collectors 204 states (105 + 99), 775 edges (331 + 418 + 26
// bridges); belt_m ∪ collectors 282 states (183 + 99), 952 edges (509 + 418 + 25 bridges); 6
// bridge links each (see `couplet bench union`). The paper reports union models of 402–476
// states. The defaults hold 2048 states (4× the paper's largest, 7× the depot's), 16384 edges (8
// per state: a 4-connected grid product has at most 5, plus bridges), 2048 regions (two full
// partial workspaces) and 2048 bridge links (border edge × entered Büchi state): 413 KiB. A union
// model that fits also fits the agent's PlannerStorage<kMaxProductStates> for its searches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/capacity.h"
#include "shared/core/region_id.h"
#include "shared/core/status.h"
#include "shared/image/reader.h"
#include "shared/logic/guard.h"
#include "shared/planner/graph.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::model {

inline constexpr std::size_t kMaxUnionStates = 2048;
inline constexpr std::size_t kMaxUnionEdges = 16384;
inline constexpr std::size_t kMaxUnionRegions = 2 * kMaxRegions;
inline constexpr std::size_t kMaxUnionLinks = 2048;
static_assert(kMaxUnionStates <= kMaxProductStates,
              "the agent's planner storage must hold a union model");

enum class Part : std::uint8_t {
  kOwn = 0,        // j: the inheritor's own product
  kInherited = 1,  // i: the broken agent's product (the inherited group's image)
};

struct UnionOptions {
  // Added to the distance of every coupled bridge. The products' couple-edges carry
  // run.couple_weight + build::kCoupleEdgeCost (the image does not record it): pass that to price
  // a coupled bridge alike; 0 = the plain border distance.
  float couple_weight = 0.0f;
};

// Sizes of one union model. After build() fails with kCapacityExceeded, the sizes it needed
// (those it got far enough to count; 0 for the rest).
struct UnionStats {
  std::uint32_t own_states = 0;
  std::uint32_t inherited_states = 0;
  std::uint32_t states = 0;  // own + inherited
  std::uint32_t regions = 0;
  std::uint32_t own_edges = 0;        // j's product edges
  std::uint32_t inherited_edges = 0;  // i's product edges
  std::uint32_t bridges_in = 0;       // own → inherited (inheritance)
  std::uint32_t bridges_out = 0;      // inherited → own (return)
  std::uint32_t couple_bridges = 0;   // bridges that are couple-edges (both directions)
  std::uint32_t edges = 0;            // own + inherited + bridges
  std::uint32_t border_pairs_in = 0;  // bordered position pairs own → inherited
  std::uint32_t border_pairs_out = 0;
  std::uint32_t links = 0;      // distinct (source region, target state) pairs; over capacity:
                                // before duplicates are dropped
  std::uint32_t unmatched = 0;  // guard holds, but the product has no such target state
  std::uint32_t requirements = 0;

  [[nodiscard]] std::uint32_t bridges() const { return bridges_in + bridges_out; }
};

// Read-only spans over a UnionStore (the union model as the searches see it).
struct UnionModel {
  planner::GraphView graph;     // Ũ_ij: both products and the bridges
  planner::GraphView products;  // both products side by side, no bridges (suffix searches)
  std::uint32_t own_states = 0;
  std::uint32_t own_regions = 0;
  std::span<const std::uint32_t> state_region;         // union region of each union state
  std::span<const std::uint8_t> state_q;               // Büchi state (of its part's automaton)
  std::span<const std::uint8_t> accepting;             // 1 = accepting in its part's product
  std::span<const planner::StateId> accepting_states;  // own ones, then inherited, ascending
  std::uint32_t own_accepting = 0;                     // how many of them are own
  std::span<const RegionId> region_global;             // global region id of each union region
  std::span<const PropSet> region_labels;  // global propositions of each union region (its part's)
  std::span<const std::uint32_t> region_begin;      // union regions + 1: offsets into region_states
  std::span<const planner::StateId> region_states;  // union states grouped by region, ascending
  std::span<const PropSet> requirements;  // τ of each union requirement index, global bits
  std::uint8_t own_group = 0;
  std::uint8_t inherited_group = 0;
  float own_speed = 1.0f;  // m/s
  float inherited_speed = 1.0f;
  UnionStats stats;

  [[nodiscard]] std::uint32_t state_count() const { return graph.state_count; }
  [[nodiscard]] std::uint32_t region_count() const {
    return static_cast<std::uint32_t>(region_global.size());
  }
  [[nodiscard]] Part part(planner::StateId u) const {
    return u < own_states ? Part::kOwn : Part::kInherited;
  }
  // The state's index in its own product.
  [[nodiscard]] planner::StateId local_state(planner::StateId u) const {
    return u < own_states ? u : u - own_states;
  }
  [[nodiscard]] planner::StateId union_state(Part p, planner::StateId local) const {
    return p == Part::kOwn ? local : own_states + local;
  }
  [[nodiscard]] std::uint32_t union_region(Part p, std::uint32_t local_region) const {
    return p == Part::kOwn ? local_region : own_regions + local_region;
  }
  [[nodiscard]] Part region_part(std::uint32_t r) const {
    return r < own_regions ? Part::kOwn : Part::kInherited;
  }
  // The union states at union region r (one per Büchi state the product reached there).
  [[nodiscard]] std::span<const planner::StateId> states_at(std::uint32_t r) const {
    return region_states.subspan(region_begin[r], region_begin[r + 1] - region_begin[r]);
  }
  [[nodiscard]] std::span<const planner::StateId> accepting_of(Part p) const {
    return p == Part::kOwn ? accepting_states.first(own_accepting)
                           : accepting_states.subspan(own_accepting);
  }
  // An edge between the two parts.
  [[nodiscard]] bool is_bridge(planner::StateId from, planner::StateId to) const {
    return part(from) != part(to);
  }
};

namespace detail {

// One bridge target: every state at union region `from` gets an edge to union state `to`.
struct BridgeLink {
  std::uint32_t from = 0;  // union region
  planner::StateId to = 0;
  float weight = 0.0f;
  std::uint8_t requirement = planner::kNoRequirement;  // union requirement index
};

// The store's arrays, size-erased, so the construction is not a template.
struct UnionArrays {
  std::span<std::uint32_t> state_region;
  std::span<std::uint8_t> state_q;
  std::span<std::uint8_t> accepting;
  std::span<planner::StateId> accepting_states;
  std::span<std::uint32_t> bridge_begin;  // states + 1: bridges before each state
  std::span<RegionId> region_global;
  std::span<PropSet> region_labels;
  std::span<std::uint32_t> region_begin;
  std::span<planner::StateId> region_states;
  std::span<BridgeLink> links;
  std::span<std::uint32_t> link_begin;  // regions + 1
  std::span<PropSet> requirements;
  std::span<std::uint8_t> own_requirement;        // image requirement index → union index
  std::span<std::uint8_t> inherited_requirement;  // (kMaxRequirements each)
};

struct UnionLayout {
  std::uint32_t own_states = 0;
  std::uint32_t own_regions = 0;
  std::uint32_t own_accepting = 0;
  std::uint32_t accepting = 0;
  std::uint32_t requirements = 0;
  std::uint32_t product_edges = 0;  // own + inherited
  UnionStats stats;
};

// Everything but the two graphs: per-state and per-region tables, the requirement table and the
// bridge links, checked against the arrays' sizes and `edge_capacity`. Errors as
// UnionStore::build.
[[nodiscard]] Status prepare_union(const image::ImageView& own, const image::ImageView& inherited,
                                   const UnionOptions& options, std::size_t edge_capacity,
                                   const UnionArrays& a, UnionLayout& out);

// Edge e of the bridge-less CSR (own product edges, then inherited ones, retargeted).
struct ProductEdgeSource {
  const image::ImageView& own;
  const image::ImageView& inherited;
  const UnionLayout& layout;
  std::span<const std::uint8_t> own_requirement;
  std::span<const std::uint8_t> inherited_requirement;

  [[nodiscard]] std::uint32_t offset(planner::StateId v) const {
    if (v < layout.own_states) return own.product_begin(v);
    return own.product_edge_count() + inherited.product_begin(v - layout.own_states);
  }
  [[nodiscard]] planner::StateId target(std::uint32_t e) const {
    const std::uint32_t m = own.product_edge_count();
    return e < m ? own.product_target(e) : layout.own_states + inherited.product_target(e - m);
  }
  [[nodiscard]] float weight(std::uint32_t e) const {
    const std::uint32_t m = own.product_edge_count();
    return e < m ? own.product_weight(e) : inherited.product_weight(e - m);
  }
  [[nodiscard]] std::uint8_t requirement(std::uint32_t e) const {
    const std::uint32_t m = own.product_edge_count();
    const std::uint8_t r =
        e < m ? own.product_requirement(e) : inherited.product_requirement(e - m);
    if (r == planner::kNoRequirement) return r;
    return e < m ? own_requirement[r] : inherited_requirement[r];
  }
};

// Edge e of the union CSR: each state's product edges (read from the bridge-less graph, already
// decoded), then the links of its region. Resolving e walks a cursor, so the sequential reads of
// assign_csr cost O(1) each (any order stays correct).
class UnionEdgeSource {
 public:
  UnionEdgeSource(const planner::GraphView& products, std::span<const std::uint32_t> bridge_begin,
                  std::span<const std::uint32_t> state_region, std::span<const BridgeLink> links,
                  std::span<const std::uint32_t> link_begin)
      : p_(products),
        bridge_begin_(bridge_begin),
        state_region_(state_region),
        links_(links),
        link_begin_(link_begin) {}

  [[nodiscard]] std::uint32_t offset(planner::StateId v) const {
    return p_.offsets[v] + bridge_begin_[v];
  }
  [[nodiscard]] planner::StateId target(std::uint32_t e) const {
    resolve(e);
    return link_ ? links_[index_].to : p_.targets[index_];
  }
  [[nodiscard]] float weight(std::uint32_t e) const {
    resolve(e);
    return link_ ? links_[index_].weight : p_.weights[index_];
  }
  [[nodiscard]] std::uint8_t requirement(std::uint32_t e) const {
    resolve(e);
    return link_ ? links_[index_].requirement : p_.requirement[index_];
  }

 private:
  void resolve(std::uint32_t e) const;

  planner::GraphView p_;
  std::span<const std::uint32_t> bridge_begin_;
  std::span<const std::uint32_t> state_region_;
  std::span<const BridgeLink> links_;
  std::span<const std::uint32_t> link_begin_;
  mutable planner::StateId v_ = 0;  // state whose edge range holds the last resolved edge
  mutable std::uint32_t e_ = 0xFFFFFFFFu;
  mutable bool link_ = false;
  mutable std::uint32_t index_ = 0;  // product edge or link index
};

}  // namespace detail

// Owns a union model in fixed storage (static storage in the firmware). kV states, kE edges
// (products and bridges), kR regions (both partial workspaces), kL bridge links.
template <std::size_t kV = kMaxUnionStates, std::size_t kE = kMaxUnionEdges,
          std::size_t kR = kMaxUnionRegions, std::size_t kL = kMaxUnionLinks>
class UnionStore {
 public:
  static_assert(kV > 0 && kE > 0 && kR > 0 && kL > 0, "capacities must be positive");
  [[nodiscard]] static constexpr std::size_t bytes() { return sizeof(UnionStore); }
  [[nodiscard]] static constexpr std::size_t state_capacity() { return kV; }
  [[nodiscard]] static constexpr std::size_t edge_capacity() { return kE; }

  // Builds Ũ_ij from j's own image and i's image (both validated, of one deployment); the images
  // may go away afterwards. Allocates nothing. Returns
  //   kCapacityExceeded  states, edges, regions, links or requirements above the capacities (or
  //                      more than kMaxRequirements distinct τ sets); stats() then says what was
  //                      needed
  //   kInvalidArgument   the images disagree on the workspace size (not one deployment), or
  //                      options.couple_weight is negative or not finite, or makes a bridge
  //                      heavier than the planner's weights go
  //   kCorrupt           a proposition's global id ≥ 64
  // On error the store is empty (state_count() == 0).
  [[nodiscard]] Status build(const image::ImageView& own, const image::ImageView& inherited,
                             const UnionOptions& options = {}) {
    built_ = false;
    layout_ = {};
    const Status prepared = detail::prepare_union(own, inherited, options, kE, arrays(), layout_);
    if (prepared != Status::kOk) return fail(prepared);
    const detail::ProductEdgeSource products{own, inherited, layout_, own_req_, inherited_req_};
    const std::uint32_t n = layout_.stats.states;
    Status st = products_.assign_csr(
        n, layout_.product_edges, [&](planner::StateId v) { return products.offset(v); },
        [&](std::uint32_t e) { return products.target(e); },
        [&](std::uint32_t e) { return products.weight(e); },
        [&](std::uint32_t e) { return products.requirement(e); });
    if (st != Status::kOk) return fail(st);
    const detail::UnionEdgeSource all(products_.view(), {bridge_begin_, n + 1}, {state_region_, n},
                                      {links_, layout_.stats.links},
                                      {link_begin_, layout_.stats.regions + 1});
    st = graph_.assign_csr(
        n, layout_.stats.edges, [&](planner::StateId v) { return all.offset(v); },
        [&](std::uint32_t e) { return all.target(e); },
        [&](std::uint32_t e) { return all.weight(e); },
        [&](std::uint32_t e) { return all.requirement(e); });
    if (st != Status::kOk) return fail(st);
    own_group_ = static_cast<std::uint8_t>(own.group_index());
    inherited_group_ = static_cast<std::uint8_t>(inherited.group_index());
    own_speed_ = own.speed();
    inherited_speed_ = inherited.speed();
    built_ = true;
    return Status::kOk;
  }

  [[nodiscard]] bool built() const { return built_; }
  [[nodiscard]] std::uint32_t state_count() const { return built_ ? layout_.stats.states : 0; }
  [[nodiscard]] const UnionStats& stats() const { return layout_.stats; }

  // Ũ_ij as the planner's graph: both products and the bridges.
  [[nodiscard]] planner::GraphView view() const { return graph_.view(); }
  // Both products without the bridges: a search from a state stays in its part.
  [[nodiscard]] planner::GraphView products_view() const { return products_.view(); }

  [[nodiscard]] UnionModel model() const {
    UnionModel m;
    m.graph = graph_.view();
    m.products = products_.view();
    const std::uint32_t n = state_count();
    const std::uint32_t nr = built_ ? layout_.stats.regions : 0;
    m.own_states = built_ ? layout_.own_states : 0;
    m.own_regions = built_ ? layout_.own_regions : 0;
    m.state_region = {state_region_, n};
    m.state_q = {state_q_, n};
    m.accepting = {accepting_, n};
    m.accepting_states = {accepting_states_, built_ ? layout_.accepting : 0};
    m.own_accepting = built_ ? layout_.own_accepting : 0;
    m.region_global = {region_global_, nr};
    m.region_labels = {region_labels_, nr};
    m.region_begin = {region_begin_, nr + 1};
    m.region_states = {region_states_, n};
    m.requirements = {requirements_, built_ ? layout_.requirements : 0};
    m.own_group = own_group_;
    m.inherited_group = inherited_group_;
    m.own_speed = own_speed_;
    m.inherited_speed = inherited_speed_;
    m.stats = layout_.stats;
    return m;
  }

 private:
  [[nodiscard]] detail::UnionArrays arrays() {
    return {state_region_,  state_q_,       accepting_,    accepting_states_, bridge_begin_,
            region_global_, region_labels_, region_begin_, region_states_,    links_,
            link_begin_,    requirements_,  own_req_,      inherited_req_};
  }
  [[nodiscard]] Status fail(Status s) {
    built_ = false;
    (void)products_.build(0, {});
    (void)graph_.build(0, {});
    return s;
  }

  planner::StaticGraph<kV, kE> graph_;
  planner::StaticGraph<kV, kE> products_;
  std::uint32_t state_region_[kV] = {};
  std::uint8_t state_q_[kV] = {};
  std::uint8_t accepting_[kV] = {};
  planner::StateId accepting_states_[kV] = {};
  std::uint32_t bridge_begin_[kV + 1] = {};
  RegionId region_global_[kR] = {};
  PropSet region_labels_[kR] = {};
  std::uint32_t region_begin_[kR + 1] = {};
  planner::StateId region_states_[kV] = {};
  detail::BridgeLink links_[kL] = {};
  std::uint32_t link_begin_[kR + 1] = {};
  PropSet requirements_[kMaxRequirements] = {};
  std::uint8_t own_req_[kMaxRequirements] = {};
  std::uint8_t inherited_req_[kMaxRequirements] = {};
  detail::UnionLayout layout_{};
  std::uint8_t own_group_ = 0;
  std::uint8_t inherited_group_ = 0;
  float own_speed_ = 1.0f;
  float inherited_speed_ = 1.0f;
  bool built_ = false;
};

// A plan on the union model (Algorithm 4, lines 18-19): R+^{ϖ,p} from the agent's current region
// into the target part, ⊕ the cycle R−^{ϖ,s} through an accepting state of that part, which stays
// in that part's product. States are union ids; `req` marks are union requirement indices.
struct UnionPlan {
  double cost = 0.0;               // prefix + α·suffix: the inheritance bid (Sec. VI)
  double prefix_cost = 0.0;        // R+^{ϖ,p}
  double suffix_cost = 0.0;        // R−^{ϖ,s}
  planner::StateId source = 0;     // first state (at the agent's current region)
  planner::StateId entry = 0;      // first state in the target part (after the last bridge)
  std::uint32_t entry_index = 0;   // its index in the plan
  planner::StateId accepting = 0;  // states[γ]: the accepting state the suffix cycles through
  std::uint32_t sources = 0;       // states the search started from
  std::uint32_t cycle_searches = 0;
};

// Inheritance (Algorithm 4, lines 18-19; docs/design.md §3.10): from every own state at the region
// of `from` (a union state in the own part: j's Büchi state no longer restricts it) to the broken
// agent's accepting states, then the cheapest cycle from the accepting state reached within the
// inherited product. Of all accepting states, the one minimising cost(prefix) + α·cost(cycle)
// wins (docs/design.md §3.7; ties: lower prefix cost, then lower state id), as the plain
// nearest-target search of line 18 could pick one that lies on no cycle. Writes the lasso into
// `out` (γ = the accepting state's index). Works in `ws` (first: prefix search, second: cycle
// searches, scratch: target order); allocates nothing. Returns
//   kInvalidArgument   `from` is not an own state, or α is negative or not finite
//   kOutOfRange        `from` ≥ the union's states
//   kCapacityExceeded  the workspace holds fewer states than the union, more than
//                      kMaxBuchiStates states share the region, or the plan does not fit `out`
//   kNotFound          no accepting state of the inherited product lying on a cycle is
//                      reachable
[[nodiscard]] Result<UnionPlan> plan_inheritance(const UnionModel& u, planner::StateId from,
                                                 double alpha, const planner::PlannerWorkspace& ws,
                                                 planner::Plan& out);

// Return ("reversing above method", Sec. VI): from every inherited state at the region of `from`
// (a union state in the inherited part) back into the own product and on to the inheritor's own
// lasso: a cycle through one of its own accepting states, within its own product. As
// plan_inheritance with the parts swapped (kInvalidArgument when `from` is an own state).
[[nodiscard]] Result<UnionPlan> plan_return(const UnionModel& u, planner::StateId from,
                                            double alpha, const planner::PlannerWorkspace& ws,
                                            planner::Plan& out);

}  // namespace couplet::model
