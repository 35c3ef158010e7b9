#include "host/verify/product.h"

#include "host/verify/text.h"

namespace couplet::verify {
namespace {

using scenario::RegionId;

class ProductChecker {
 public:
  ProductChecker(const ProductInput& in, Replay& replay, Report& report)
      : in_(in), sc_(in.scenario), replay_(replay), report_(report) {}

  std::vector<Visit> run() {
    for (std::size_t i = 0; i < replay_.agents.size(); ++i) check_agent(i);
    return std::move(visits_);
  }

 private:
  void check_agent(std::size_t i);
  void check_start(std::size_t i, const Stay& s, bool first);
  void check_step(std::size_t i, const Stay& s, const Stay& n);
  void check_step_from_any(std::size_t i, const GroupModel& m, const Stay& s, const Stay& n);
  void check_guard(std::size_t i, const GroupModel& m, const Stay& s, const Stay& n,
                   const std::vector<Cube>& guard);
  void check_bridge(std::size_t i, const Stay& s, const Stay& n);
  [[nodiscard]] std::size_t attribute(std::size_t agent, double from, double to,
                                      PropSet needed) const;
  [[nodiscard]] bool borders(RegionId from, RegionId to) const;
  [[nodiscard]] const GroupModel& model(const AgentRun& a, const Stay& s) const {
    return in_.props.models[a.segments[s.segment].group];
  }
  [[nodiscard]] std::string state(const Stay& s) const { return state_text(sc_, s.region, s.q); }

  const ProductInput& in_;
  const scenario::Scenario& sc_;
  Replay& replay_;
  Report& report_;
  std::vector<Visit> visits_;
};

void ProductChecker::check_agent(std::size_t i) {
  const AgentRun& a = replay_.agents[i];
  AgentReport& ar = report_.agents[i];
  const auto& st = a.stays;
  std::vector<bool> bad(st.size(), false);  // q outside its automaton
  for (std::size_t k = 0; k < st.size(); ++k) {
    const Stay& s = st[k];
    const Segment& seg = a.segments[s.segment];
    const automata::Buchi& nba = *in_.props.models[seg.group].nba;
    if (s.q >= nba.state_count()) {
      bad[k] = true;
      replay_.record(
          report_, Violation::unknown_state(s.t, ar.id, state(s), sc_.groups[seg.group].name, s.q));
      continue;
    }
    if (nba.accepting[s.q]) {
      if (seg.task == i)
        ++ar.accepting_visits;
      else
        ++ar.inherited_visits;
      visits_.push_back({s.t, i, seg.task});
    }
    const bool first_of_segment = k == 0 || st[k - 1].segment != s.segment;
    if (first_of_segment && seg.start != SegmentStart::kModel) check_start(i, s, k == 0);
  }
  for (std::size_t k = 0; k + 1 < st.size(); ++k) {
    const Stay& s = st[k];
    const Stay& n = st[k + 1];
    const Segment& sn = a.segments[n.segment];
    if (n.segment != s.segment && sn.start != SegmentStart::kModel) continue;  // a restart
    if (bad[k] || bad[k + 1]) continue;
    ++ar.transitions;
    if (n.segment != s.segment)
      check_bridge(i, s, n);
    else
      check_step(i, s, n);
  }
}

void ProductChecker::check_start(std::size_t i, const Stay& s, bool first) {
  const AgentRun& a = replay_.agents[i];
  const GroupModel& m = model(a, s);
  const automata::Buchi& nba = *m.nba;
  if (first && s.region != a.start) {
    replay_.record(report_,
                   Violation::start(s.t, a.id, state(s), state_text(sc_, a.start, nba.initial)));
    return;
  }
  // A restart in a foreign area stands outside its own product until its return bridge.
  if (!m.in_workspace[s.region]) return;
  if (s.q == nba.initial) return;
  // A restart starts its task afresh where it stands: the initial state, or one step of the
  // automaton from it on the label there (a zero-length wait, as a bridge enters a task).
  if (!first)
    for (const auto& be : nba.edges[nba.initial])
      if (be.target == s.q && !in_.label.guard_failure(m, s.region, s.t, s.t, be.guard)) return;
  // A robot restarted where no fresh start of its task exists (inside a coupled region, say)
  // stands there because it crashed: the crash is the cause.
  const std::size_t f = first ? kNone : replay_.latest_failure(i, s.t);
  replay_.record(report_,
                 Violation::start(s.t, a.id, state(s),
                                  state_text(sc_, s.region, nba.initial) +
                                      (first ? "" : " or a successor of it on the label there")),
                 f);
}

void ProductChecker::check_step(std::size_t i, const Stay& s, const Stay& n) {
  const AgentRun& a = replay_.agents[i];
  const GroupModel& m = model(a, s);
  // The FTS edge (docs/design.md §3.2: induced subgraph plus waiting self-loops).
  bool fts_ok = m.in_workspace[s.region] && m.in_workspace[n.region];
  if (fts_ok && s.region != n.region) fts_ok = borders(s.region, n.region);
  if (!fts_ok) {
    replay_.record(report_, Violation::edge(n.t, a.id, state(s), state(n),
                                            "a workspace edge inside the partial workspace"));
    return;
  }
  if (s.q_free) {
    check_step_from_any(i, m, s, n);
    return;
  }
  const automata::BuchiEdge* edge = nullptr;
  for (const auto& be : m.nba->edges[s.q])
    if (be.target == n.q) edge = &be;
  if (edge == nullptr) {
    replay_.record(report_, Violation::edge(n.t, a.id, state(s), state(n),
                                            "an automaton transition q" + std::to_string(s.q) +
                                                " → q" + std::to_string(n.q)));
    return;
  }
  check_guard(i, m, s, n, edge->guard);
}

// Any automaton state at s.region may be the departure point: one of them must have an edge to
// n.q whose guard holds over the stay.
void ProductChecker::check_step_from_any(std::size_t i, const GroupModel& m, const Stay& s,
                                         const Stay& n) {
  const automata::Buchi& nba = *m.nba;
  const std::vector<Cube>* first = nullptr;
  for (std::uint32_t q = 0; q < nba.state_count(); ++q)
    for (const auto& be : nba.edges[q]) {
      if (be.target != n.q) continue;
      if (!in_.label.guard_failure(m, s.region, s.t, n.t, be.guard)) return;
      if (first == nullptr) first = &be.guard;
    }
  if (first != nullptr) {
    check_guard(i, m, s, n, *first);
    return;
  }
  replay_.record(report_, Violation::edge(n.t, replay_.agents[i].id, state(s), state(n),
                                          "an automaton transition into q" + std::to_string(n.q)));
}

// The guard must hold at every instant of the stay in s.region: [s.t, n.t), or at s.t for a
// zero-length stay.
void ProductChecker::check_guard(std::size_t i, const GroupModel& m, const Stay& s, const Stay& n,
                                 const std::vector<Cube>& guard) {
  const auto fail = in_.label.guard_failure(m, s.region, s.t, n.t, guard);
  if (!fail) return;
  const std::size_t f = attribute(i, s.since, fail->first, needed_props(m, guard));
  replay_.record(
      report_,
      Violation::guard(fail->first, replay_.agents[i].id, state(s), state(n),
                       guard_text(guard, m.nba->props), props_text(fail->second, m.nba->props)),
      f);
}

// A `model` switch (Algorithm 4's bridge): the regions border (a workspace edge from the old
// model's region into the new model's, or one region both workspaces hold) and the new model's
// automaton has an edge from its initial state to the new q whose guard holds on the global
// label during the stay at the region left.
void ProductChecker::check_bridge(std::size_t i, const Stay& s, const Stay& n) {
  const AgentRun& a = replay_.agents[i];
  const Segment& old_seg = a.segments[s.segment];
  const Segment& new_seg = a.segments[n.segment];
  const GroupModel& from_m = in_.props.models[old_seg.group];
  const GroupModel& to_m = in_.props.models[new_seg.group];
  const std::string from_text = state(s) + " (" + sc_.groups[old_seg.group].name + ")";
  const std::string to_text = state(n) + " (" + sc_.groups[new_seg.group].name + ")";
  // A restart in a foreign area leaves from outside its own workspace.
  const bool left_ok = from_m.in_workspace[s.region] || old_seg.start == SegmentStart::kRestart;
  const bool border = s.region == n.region || borders(s.region, n.region);
  if (!left_ok || !to_m.in_workspace[n.region] || !border) {
    replay_.record(
        report_,
        Violation::bridge(n.t, a.id, from_text, to_text,
                          "bordering regions (a workspace edge, or one region of both workspaces)",
                          !border ? "not bordering" : "a region outside its model's workspace"));
    return;
  }
  const automata::Buchi& nba = *to_m.nba;
  const automata::BuchiEdge* edge = nullptr;
  for (const auto& be : nba.edges[nba.initial])
    if (be.target == n.q) edge = &be;
  if (edge == nullptr) {
    replay_.record(report_,
                   Violation::bridge(n.t, a.id, from_text, to_text,
                                     "an automaton transition from the initial state q" +
                                         std::to_string(nba.initial) + " → q" + std::to_string(n.q),
                                     "none"));
    return;
  }
  check_guard(i, to_m, s, n, edge->guard);
}

// Attribution (failures contract, Verifier): the latest injected failure in [from, to] of the
// violating agent itself, of an agent serving it, or of one standing on a region labelled with
// a proposition the guard needed (`needed`: run-wide bits). A helper serving it counts from
// one bound before the violation on, whatever the stay: a requester holding its Reply walks
// into the coupled region trusting it before the helper's crash can be detected, and the
// protocol has the bound to recover.
std::size_t ProductChecker::attribute(std::size_t agent, double from, double to,
                                      PropSet needed) const {
  const auto& failures = replay_.failures;
  for (std::size_t f = failures.size(); f-- > 0;) {
    const FailureRec& fr = failures[f];
    if (fr.rep.t > to + kEps) continue;
    if (fr.rep.t >= to - in_.bound - kEps && replay_.served(fr.agent, agent, fr.rep.t)) return f;
    if (fr.rep.t < from - kEps) continue;
    if (fr.agent == agent) return f;
    if (fr.region != kDead && (in_.props.region_bits[static_cast<std::size_t>(fr.region)] & needed))
      return f;
  }
  return kNone;
}

bool ProductChecker::borders(RegionId from, RegionId to) const {
  for (const auto& ed : sc_.workspace.edges)
    if ((ed.from == from && ed.to == to) || (!ed.directed && ed.to == from && ed.from == to))
      return true;
  return false;
}

}  // namespace

std::vector<Visit> check_products(const ProductInput& in, Replay& replay, Report& report) {
  return ProductChecker(in, replay, report).run();
}

}  // namespace couplet::verify
