#include "shared/model/union_model.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include "shared/core/csr.h"
#include "shared/planner/dijkstra.h"
#include "shared/planner/lasso.h"

namespace couplet::model {
namespace {

using planner::StateId;

// Local proposition bits of one image ↔ the deployment's global ids.
struct PropMap {
  PropSet to_global[kMaxPropositions] = {};
  PropSet from_global[kMaxPropositions] = {};  // global bit g → this image's local bit, or 0
  std::uint32_t count = 0;

  [[nodiscard]] Status load(const image::ImageView& img) {
    count = img.prop_count();
    if (count > static_cast<std::uint32_t>(kMaxPropositions)) return Status::kCorrupt;
    for (std::uint32_t p = 0; p < count; ++p) {
      const std::uint8_t g = img.prop_global(p);
      if (g >= kMaxPropositions) return Status::kCorrupt;
      to_global[p] = PropSet{1} << g;
      from_global[g] = PropSet{1} << p;
    }
    return Status::kOk;
  }
  [[nodiscard]] PropSet global(PropSet local) const {
    PropSet out = 0;
    for (std::uint32_t p = 0; p < count; ++p)
      if ((local >> p) & 1u) out |= to_global[p];
    return out;
  }
  // Propositions this image does not know are dropped.
  [[nodiscard]] PropSet local(PropSet global_bits) const {
    PropSet out = 0;
    while (global_bits != 0) {
      const int g = std::countr_zero(global_bits);
      out |= from_global[g];
      global_bits &= global_bits - 1;
    }
    return out;
  }
};

// Global region id → local region of one image (binary search when the image lists its regions
// by ascending global id, as the host writes them; a linear scan otherwise).
class RegionIndex {
 public:
  explicit RegionIndex(const image::ImageView& img) : img_(img) {
    for (std::uint32_t r = 1; r < img.region_count(); ++r)
      if (img.region_global(r - 1) >= img.region_global(r)) sorted_ = false;
  }
  [[nodiscard]] std::optional<std::uint32_t> find(std::uint32_t global) const {
    const std::uint32_t n = img_.region_count();
    if (!sorted_) {
      for (std::uint32_t r = 0; r < n; ++r)
        if (img_.region_global(r) == global) return r;
      return std::nullopt;
    }
    std::uint32_t lo = 0, hi = n;
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      if (img_.region_global(mid) < global)
        lo = mid + 1;
      else
        hi = mid;
    }
    if (lo < n && img_.region_global(lo) == global) return lo;
    return std::nullopt;
  }

 private:
  const image::ImageView& img_;
  bool sorted_ = true;
};

// The index of τ in the union's requirement table, appending it when new.
Status intern_requirement(PropSet tau, const detail::UnionArrays& a, std::uint32_t& count,
                          std::uint8_t& index) {
  for (std::uint32_t k = 0; k < count; ++k)
    if (a.requirements[k] == tau) {
      index = static_cast<std::uint8_t>(k);
      return Status::kOk;
    }
  if (count >= a.requirements.size() || count >= planner::kNoRequirement)
    return Status::kCapacityExceeded;
  a.requirements[count] = tau;
  index = static_cast<std::uint8_t>(count++);
  return Status::kOk;
}

// What one side of the union needs while links are made.
struct Side {
  const image::ImageView& img;
  const PropMap& props;
  const RegionIndex& regions;
  std::uint32_t region_offset;  // union region of local region 0
};

class LinkBuilder {
 public:
  LinkBuilder(const detail::UnionArrays& a, detail::UnionLayout& layout,
              const UnionOptions& options)
      : a_(a), layout_(layout), options_(options) {}

  // Links from union region `from` into region rb of side `to`, reading `label` (local bits of
  // `to`'s task) as the label of the region being left: one per edge q_0 → q_b of `to`'s NBA
  // whose guard holds on it, possibly with remote propositions (Algorithm 4, lines 9-18).
  [[nodiscard]] Status add(std::uint32_t from, const Side& to, std::uint32_t rb, PropSet label,
                           float distance) {
    const image::ImageView& b = to.img;
    const std::uint32_t q0 = b.buchi_initial();
    const std::span<const StateId> entered = states_at(to.region_offset + rb);
    for (std::uint32_t e = b.buchi_begin(q0); e < b.buchi_end(q0); ++e) {
      bool possible = false;
      PropSet missing = 0;
      int best = kMaxPropositions + 1;
      for (std::uint32_t c = b.guard_begin(e); c < b.guard_end(e); ++c) {
        const Cube cube = b.cube(c);
        const Requirement r = smallest_requirement({&cube, 1}, label, b.remote());
        if (!r.possible) continue;
        const int size = std::popcount(r.props);
        if (size < best) {  // ties: the cube listed first, as smallest_requirement
          best = size;
          possible = true;
          missing = r.props;
        }
        if (size == 0) break;
      }
      if (!possible) continue;
      const std::uint32_t qb = b.buchi_target(e);
      std::optional<StateId> target;
      for (const StateId s : entered)
        if (a_.state_q[s] == qb) {
          target = s;
          break;
        }
      if (!target) {
        ++layout_.stats.unmatched;
        continue;
      }
      std::uint8_t req = planner::kNoRequirement;
      float w = distance;
      if (missing != 0) {
        COUPLET_TRY(intern_requirement(to.props.global(missing), a_, layout_.requirements, req));
        w += options_.couple_weight;
      }
      if (count_ < a_.links.size()) a_.links[count_] = {from, *target, w, req};
      ++count_;
    }
    return Status::kOk;
  }

  // Every bordered position pair from side `from` into side `to`: border edges of `from`'s FTS
  // ending in a region of `to`, and regions both partial workspaces hold.
  [[nodiscard]] Status add_side(const Side& from, const Side& to, std::uint32_t& pairs) {
    const image::ImageView& a = from.img;
    for (std::uint32_t i = 0; i < a.border_edge_count(); ++i) {
      const std::optional<std::uint32_t> rb = to.regions.find(a.border_to_global(i));
      if (!rb) continue;
      ++pairs;
      const std::uint32_t ra = a.border_from(i);
      const PropSet label = to.props.local(from.props.global(a.region_labels(ra)));
      COUPLET_TRY(add(from.region_offset + ra, to, *rb, label, a.border_weight(i)));
    }
    for (std::uint32_t ra = 0; ra < a.region_count(); ++ra) {
      const std::optional<std::uint32_t> rb = to.regions.find(a.region_global(ra));
      if (!rb) continue;
      ++pairs;
      // The same place: staying is the target FTS's waiting loop.
      const image::ImageView& b = to.img;
      float wait = 0.0f;
      bool have = false;
      for (std::uint32_t e = b.fts_begin(*rb); e < b.fts_end(*rb); ++e)
        if (b.fts_target(e) == *rb && (!have || b.fts_weight(e) < wait)) {
          wait = b.fts_weight(e);
          have = true;
        }
      COUPLET_TRY(add(from.region_offset + ra, to, *rb, b.region_labels(*rb), wait));
    }
    return Status::kOk;
  }

  [[nodiscard]] std::uint32_t count() const { return count_; }

 private:
  [[nodiscard]] std::span<const StateId> states_at(std::uint32_t r) const {
    return {a_.region_states.data() + a_.region_begin[r],
            a_.region_begin[r + 1] - a_.region_begin[r]};
  }

  const detail::UnionArrays& a_;
  detail::UnionLayout& layout_;
  const UnionOptions& options_;
  std::uint32_t count_ = 0;
};

// Sorts the links by source region (then target, cheapest and ordinary first) and keeps one per
// (source region, target).
std::uint32_t sort_links(std::span<detail::BridgeLink> links) {
  const auto rank = [](std::uint8_t req) { return req == planner::kNoRequirement ? 0 : 1 + req; };
  std::sort(links.begin(), links.end(),
            [&](const detail::BridgeLink& x, const detail::BridgeLink& y) {
              if (x.from != y.from) return x.from < y.from;
              if (x.to != y.to) return x.to < y.to;
              if (x.weight != y.weight) return x.weight < y.weight;
              return rank(x.requirement) < rank(y.requirement);
            });
  std::uint32_t kept = 0;
  for (std::uint32_t k = 0; k < links.size(); ++k) {
    if (kept > 0 && links[kept - 1].from == links[k].from && links[kept - 1].to == links[k].to)
      continue;
    links[kept++] = links[k];
  }
  return kept;
}

}  // namespace

namespace detail {

Status prepare_union(const image::ImageView& own, const image::ImageView& inherited,
                     const UnionOptions& options, std::size_t edge_capacity, const UnionArrays& a,
                     UnionLayout& out) {
  out = {};
  UnionStats& st = out.stats;
  if (!(options.couple_weight >= 0.0f) || !std::isfinite(options.couple_weight))
    return Status::kInvalidArgument;
  if (own.workspace_regions() != inherited.workspace_regions()) return Status::kInvalidArgument;
  PropMap own_props, inherited_props;
  COUPLET_TRY(own_props.load(own));
  COUPLET_TRY(inherited_props.load(inherited));

  const std::uint32_t no = own.product_state_count();
  const std::uint32_t ni = inherited.product_state_count();
  const std::uint32_t nro = own.region_count();
  const std::uint32_t nri = inherited.region_count();
  st.own_states = no;
  st.inherited_states = ni;
  st.states = no + ni;
  st.regions = nro + nri;
  st.own_edges = own.product_edge_count();
  st.inherited_edges = inherited.product_edge_count();
  st.edges = st.own_edges + st.inherited_edges;
  const std::uint32_t n = st.states;
  const std::uint32_t nr = st.regions;
  if (n > a.state_region.size() || n > a.state_q.size() || n > a.accepting.size() ||
      n > a.accepting_states.size() || n + 1 > a.bridge_begin.size() ||
      n > a.region_states.size() || nr > a.region_global.size() || nr > a.region_labels.size() ||
      nr + 1 > a.region_begin.size() || nr + 1 > a.link_begin.size() || st.edges > edge_capacity)
    return Status::kCapacityExceeded;
  out.own_states = no;
  out.own_regions = nro;
  out.product_edges = st.edges;

  // Regions, then states, in union numbering.
  for (std::uint32_t r = 0; r < nro; ++r) {
    a.region_global[r] = own.region_global(r);
    a.region_labels[r] = own_props.global(own.region_labels(r));
  }
  for (std::uint32_t r = 0; r < nri; ++r) {
    a.region_global[nro + r] = inherited.region_global(r);
    a.region_labels[nro + r] = inherited_props.global(inherited.region_labels(r));
  }
  for (std::uint32_t s = 0; s < no; ++s) {
    a.state_region[s] = own.state_region(s);
    a.state_q[s] = static_cast<std::uint8_t>(own.state_buchi(s));
    a.accepting[s] = own.accepting(s) ? 1 : 0;
  }
  for (std::uint32_t s = 0; s < ni; ++s) {
    a.state_region[no + s] = nro + inherited.state_region(s);
    a.state_q[no + s] = static_cast<std::uint8_t>(inherited.state_buchi(s));
    a.accepting[no + s] = inherited.accepting(s) ? 1 : 0;
  }
  for (std::uint32_t s = 0; s < n; ++s)
    if (a.accepting[s] != 0) {
      a.accepting_states[out.accepting++] = s;
      if (s < no) ++out.own_accepting;
    }

  // States by region, ascending state ids within a region.
  scatter_csr(
      nr, a.region_begin.data(),
      [&](const auto& f) {
        for (std::uint32_t s = 0; s < n; ++s) f(a.state_region[s], s);
      },
      [&](std::uint32_t slot, std::uint32_t s) { a.region_states[slot] = s; });

  // The products' own requirement tables, translated to global bits.
  const std::uint32_t own_reqs = own.requirement_count();
  const std::uint32_t inherited_reqs = inherited.requirement_count();
  if (own_reqs > a.own_requirement.size() || inherited_reqs > a.inherited_requirement.size())
    return Status::kCapacityExceeded;
  for (std::uint32_t k = 0; k < own_reqs; ++k)
    COUPLET_TRY(intern_requirement(own_props.global(own.requirement(k)), a, out.requirements,
                                   a.own_requirement[k]));
  for (std::uint32_t k = 0; k < inherited_reqs; ++k)
    COUPLET_TRY(intern_requirement(inherited_props.global(inherited.requirement(k)), a,
                                   out.requirements, a.inherited_requirement[k]));

  // Bridges both ways (Algorithm 4, lines 3-18).
  const RegionIndex own_index(own), inherited_index(inherited);
  const Side own_side{own, own_props, own_index, 0};
  const Side inherited_side{inherited, inherited_props, inherited_index, nro};
  LinkBuilder links(a, out, options);
  const Status in = links.add_side(own_side, inherited_side, st.border_pairs_in);
  st.requirements = out.requirements;
  COUPLET_TRY(in);
  COUPLET_TRY(links.add_side(inherited_side, own_side, st.border_pairs_out));
  st.requirements = out.requirements;
  st.links = links.count();
  if (st.links > a.links.size()) return Status::kCapacityExceeded;
  st.links = sort_links(a.links.first(st.links));

  for (std::uint32_t r = 0; r <= nr; ++r) a.link_begin[r] = 0;
  for (std::uint32_t k = 0; k < st.links; ++k) {
    const BridgeLink& l = a.links[k];
    ++a.link_begin[l.from + 1];
    const std::uint32_t sources = a.region_begin[l.from + 1] - a.region_begin[l.from];
    if (l.from < nro)
      st.bridges_in += sources;
    else
      st.bridges_out += sources;
    if (l.requirement != planner::kNoRequirement) st.couple_bridges += sources;
  }
  for (std::uint32_t r = 0; r < nr; ++r) a.link_begin[r + 1] += a.link_begin[r];
  a.bridge_begin[0] = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    const std::uint32_t r = a.state_region[s];
    a.bridge_begin[s + 1] = a.bridge_begin[s] + (a.link_begin[r + 1] - a.link_begin[r]);
  }
  st.edges += st.bridges();
  if (st.edges > edge_capacity) return Status::kCapacityExceeded;
  return Status::kOk;
}

void UnionEdgeSource::resolve(std::uint32_t e) const {
  if (e == e_) return;
  const std::uint32_t n = p_.state_count;
  if (v_ >= n || e < offset(v_) || e >= offset(v_ + 1)) {
    if (v_ < n && e >= offset(v_ + 1)) {
      while (v_ < n && e >= offset(v_ + 1)) ++v_;  // the next edges, as assign_csr reads them
    } else {
      std::uint32_t lo = 0, hi = n;  // the first v with offset(v + 1) > e
      while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (offset(mid + 1) <= e)
          lo = mid + 1;
        else
          hi = mid;
      }
      v_ = lo;
    }
  }
  e_ = e;
  const std::uint32_t k = e - offset(v_);
  const std::uint32_t own = p_.offsets[v_ + 1] - p_.offsets[v_];
  link_ = k >= own;
  index_ = link_ ? link_begin_[state_region_[v_]] + (k - own) : p_.offsets[v_] + k;
}

}  // namespace detail

namespace {

Result<UnionPlan> plan_into(const UnionModel& u, StateId from, Part from_part, double alpha,
                            const planner::PlannerWorkspace& ws, planner::Plan& out) {
  out.clear();
  const std::uint32_t n = u.state_count();
  if (from >= n) return Status::kOutOfRange;
  if (u.part(from) != from_part) return Status::kInvalidArgument;
  if (!(alpha >= 0.0 && alpha < planner::kInfinity)) return Status::kInvalidArgument;
  if (ws.capacity() < n) return Status::kCapacityExceeded;
  const Part to = from_part == Part::kOwn ? Part::kInherited : Part::kOwn;

  // Every state at the current region: the automaton state of the part being left no longer
  // restricts the motion (Sec. VI).
  const std::span<const StateId> here = u.states_at(u.state_region[from]);
  if (here.size() > kMaxBuchiStates) return Status::kCapacityExceeded;
  planner::Source sources[kMaxBuchiStates];
  for (std::size_t k = 0; k < here.size(); ++k) sources[k] = {here[k], 0.0};
  const std::span<const planner::Source> source_span(sources, here.size());
  const std::span<const StateId> targets = u.accepting_of(to);

  UnionPlan result;
  result.sources = static_cast<std::uint32_t>(here.size());
  COUPLET_TRY(
      planner::dijkstra(u.graph,
                        planner::SearchRequest{source_span, targets, planner::StopWhen::kAllTargets,
                                               planner::kInfinity},
                        ws.first));

  // The lasso objective over the reached accepting states, every cycle searched in the
  // bridge-less products so that it stays in the target part.
  planner::LassoChoice choice;
  COUPLET_TRY(planner::complete_lasso(u.graph, u.products, targets, alpha, ws, out, choice));
  result.cycle_searches = choice.cycle_searches;
  const StateId best = choice.accepting;
  result.prefix_cost = out.prefix_cost();
  result.suffix_cost = out.suffix_cost();
  result.cost = out.total_cost(alpha);
  result.source = out.state(0);
  result.accepting = best;
  std::uint32_t entry = out.gamma();
  while (entry > 0 && u.part(out.state(entry - 1)) == to) --entry;
  result.entry_index = entry;
  result.entry = out.state(entry);
  return result;
}

}  // namespace

Result<UnionPlan> plan_inheritance(const UnionModel& u, StateId from, double alpha,
                                   const planner::PlannerWorkspace& ws, planner::Plan& out) {
  return plan_into(u, from, Part::kOwn, alpha, ws, out);
}

Result<UnionPlan> plan_return(const UnionModel& u, StateId from, double alpha,
                              const planner::PlannerWorkspace& ws, planner::Plan& out) {
  return plan_into(u, from, Part::kInherited, alpha, ws, out);
}

}  // namespace couplet::model
