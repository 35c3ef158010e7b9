// Failures in a whole team (Sec. VI, docs/design.md §3.10) on the in-process lockstep bus: a
// break and a crash of a collector, helpers failing while locked, several failures at once, a
// failure during an election and an inheritor failing, each checked against the agents' own
// view of who runs which task and against the trace.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <set>

#include "host/scenario/loader.h"
#include "host/verify/verifier.h"
#include "tests/support/sim.h"

using namespace couplet;

namespace {

struct Depot {
  scenario::Scenario s =
      scenario::load_scenario(std::string(COUPLET_SOURCE_DIR) + "/configs/warehouse.json");
  build::BuildResult m = build::build_models(s);
};

const Depot& depot() {
  static const Depot d;
  return d;
}

using Json = nlohmann::json;

std::vector<Json> events(const testing::Sim& sim, const std::string& event,
                         const std::string& agent = "") {
  std::vector<Json> out;
  for (const auto& e : sim.events())
    if (e["event"] == event && (agent.empty() || e["agent"] == agent)) out.push_back(e);
  return out;
}

// The region an agent stands at (or left last), by id.
std::string region_of(const Depot& d, const firmware::AgentCore& a) {
  const auto& m = a.model();
  return d.s.workspace.regions[m.region_global[m.state_region[a.state()]]].id;
}

// Accepting arrivals of `agent` in model `model` within [from, to) seconds.
std::size_t deliveries(const testing::Sim& sim, const std::string& agent, const std::string& model,
                       double from, double to) {
  std::string current;
  std::size_t n = 0;
  for (const auto& e : sim.events()) {
    if (e["agent"] != agent) continue;
    if (e["event"] == "boot" || e["event"] == "model") current = e["model"];
    if (e["event"] == "arrive" && current == model && e.value("accepting", false)) {
      const double t = e["t"];
      if (t >= from && t < to) ++n;
    }
  }
  return n;
}

// Accepting arrivals for `owner`'s task within [from, to) seconds, whoever ran it.
std::size_t task_deliveries(const testing::Sim& sim, const std::string& owner, double from,
                            double to) {
  std::map<std::string, std::string> task;  // agent → whose task it runs
  std::size_t n = 0;
  for (const auto& e : sim.events()) {
    const std::string a = e["agent"];
    if (e["event"] == "boot") task[a] = a;
    if (e["event"] == "model") task[a] = e["task"];
    if (e["event"] == "return" && e["role"] == "inheritor") task[a] = "";
    if (e["event"] == "arrive" && e.value("accepting", false) && task[a] == owner) {
      const double t = e["t"];
      if (t >= from && t < to) ++n;
    }
  }
  return n;
}

std::uint8_t group_of(const Depot& d, std::size_t agent) {
  std::size_t k = 0;
  for (std::size_t g = 0; g < d.s.groups.size(); ++g)
    for (std::size_t a = 0; a < d.s.groups[g].agents.size(); ++a, ++k)
      if (k == agent) return static_cast<std::uint8_t>(g);
  return 0xFF;
}

// No core errors, and the verifier finds no protocol fault in the trace (violations an injected
// failure causes are allowed: they are reported apart).
void no_errors(const testing::Sim& sim) {
  for (std::size_t i = 0; i < sim.size(); ++i) {
    INFO(sim.id(i));
    CHECK(sim.agent(i).status_errors() == 0);
  }
  const Depot& d = depot();
  std::vector<automata::Buchi> nbas;
  for (const auto& g : d.m.groups) nbas.push_back(g.nba);
  const verify::Report r = verify::verify_trace(d.s, nbas, sim.events());
  for (const auto& v : r.violations)
    if (v.cause == "protocol")
      MESSAGE(v.t << " " << v.agent << " " << v.kind << " " << v.from << " -> " << v.to << " needs "
                  << v.required << " held " << v.held);
  CHECK(r.protocol_violations == 0);
}

// Every agent's view of who runs `owner`'s task.
void all_agree(const testing::Sim& sim, std::size_t owner, std::uint16_t runner) {
  for (std::size_t i = 0; i < sim.size(); ++i) {
    if (sim.dead(i)) continue;
    INFO(sim.id(i) << " on the runner of " << sim.id(owner));
    CHECK(sim.agent(i).runner_of(static_cast<std::uint16_t>(owner)) == runner);
  }
}

std::size_t index_of(const testing::Sim& sim, const Json& id) {
  return sim.index(id.get<std::string>());
}

// What an heir does between learning that its owner is back and giving the task back, in a run
// where collector c2 breaks at tick 400 and is repaired at `repair_tick`.
struct GiveBack {
  bool inherited = false;          // somebody ran c2's task when c2 came back
  bool given_back = false;         // and gave it back
  bool on_edge = false;            // it learnt of the Return on an edge, still holding the task
  std::uint32_t window_ticks = 0;  // from the Return's arrival to the give-back
  std::size_t new_requests = 0;    // Requests it opened meanwhile (re-sends not counted)
  std::size_t confirms = 0;        // crossings it finished meanwhile (a request it had open)
};

GiveBack give_back_after_repair(const scenario::Scenario& s, const build::BuildResult& m,
                                std::uint32_t repair_tick) {
  using wire::TraceEvent;
  constexpr auto kRepaired = static_cast<std::int32_t>(wire::ReturnRole::kRepaired);
  constexpr auto kInheritor = static_cast<std::int32_t>(wire::ReturnRole::kInheritor);
  testing::Sim sim(s, m);
  const std::size_t c2 = sim.index("c2");
  const auto owner = static_cast<std::uint16_t>(c2);
  std::optional<std::size_t> heir;
  std::optional<std::uint32_t> back;  // the tick c2 sent its Return (the heir has it a tick later)
  GiveBack out;
  sim.before_tick = [&](std::uint32_t t) {
    if (t == 400) sim.break_agent(c2);
    if (t == repair_tick) sim.repair_agent(c2);
  };
  sim.after_tick = [&](std::uint32_t t) {
    for (std::size_t i = 0; i < sim.size() && !heir && !back; ++i)
      for (const wire::Trace& tr : sim.agent(i).traces())
        if (tr.event == TraceEvent::kInherit && tr.other == owner) heir = i;
    if (!back)
      for (const wire::Trace& tr : sim.agent(c2).traces())
        if (tr.event == TraceEvent::kReturn && tr.value == kRepaired) back = t;
    if (!heir || !back || t <= *back || out.given_back) return;
    const firmware::AgentCore& h = sim.agent(*heir);
    for (const wire::Trace& tr : h.traces()) {
      if (tr.event == TraceEvent::kReturn && tr.value == kInheritor) {
        out.given_back = true;
        break;  // what follows in this step belongs to its own task
      }
      if (tr.event == TraceEvent::kRequestSent) ++out.new_requests;
      if (tr.event == TraceEvent::kConfirmSent) ++out.confirms;
    }
    if (t == *back + 1) out.on_edge = !out.given_back && h.moving() && h.task() == owner;
    if (!out.given_back) ++out.window_ticks;
  };
  while (!out.given_back && sim.tick() < repair_tick + 800) sim.run(1);
  out.inherited = heir.has_value() && back.has_value();
  no_errors(sim);
  return out;
}

}  // namespace

TEST_CASE("a collector breaks mid-route: a belt agent inherits, deliveries go on, it returns") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  const std::size_t c2 = sim.index("c2");
  std::optional<std::uint16_t> runner_at_200;
  sim.before_tick = [&](std::uint32_t t) {
    if (t == 400) sim.break_agent(c2);
    if (t == 1600) sim.repair_agent(c2);
  };
  sim.after_tick = [&](std::uint32_t t) {
    if (t == 800) runner_at_200 = sim.agent(0).runner_of(static_cast<std::uint16_t>(c2));
  };
  sim.run(2400);
  no_errors(sim);

  // Every agent learnt of the break exactly once.
  const auto breaks = events(sim, "break", "c2");
  REQUIRE(breaks.size() == 1);
  const auto failure = breaks[0]["failure"];
  std::map<std::string, int> told;
  for (const auto& w : events(sim, "warning"))
    if (w["failure"] == failure && w["sent"] == false) ++told[w["agent"]];
  CHECK(told.size() == sim.size());
  for (const auto& [agent, n] : told) CHECK_MESSAGE(n == 1, agent);

  // One belt agent inherited c2's task, entered the collectors' product and delivered there.
  const auto inherits = events(sim, "inherit");
  REQUIRE(inherits.size() == 1);
  const std::string heir = inherits[0]["agent"];
  CHECK(inherits[0]["task"] == "c2");
  CHECK(inherits[0]["model"] == "collectors");
  CHECK(heir.rfind("b", 0) == 0);
  REQUIRE(runner_at_200);
  CHECK(*runner_at_200 == sim.index(heir));
  const auto models = events(sim, "model", heir);
  REQUIRE(models.size() == 2);
  CHECK(models[0]["model"] == "collectors");
  CHECK(models[0]["task"] == "c2");
  CHECK(models[0]["t"].get<double>() < 400.0);
  const double entered = models[0]["t"];
  const double left = models[1]["t"];
  CHECK(models[1]["model"] == d.s.groups[group_of(d, sim.index(heir))].name);
  CHECK(deliveries(sim, heir, "collectors", entered, left) >= 3);
  // c2 delivered before the break and after the repair, and stood still in between.
  CHECK(deliveries(sim, "c2", "collectors", 0, 100) >= 1);
  CHECK(deliveries(sim, "c2", "collectors", 400, 600) >= 2);
  for (const auto& e : events(sim, "depart", "c2")) {
    const double t = e["t"];
    CHECK_FALSE((t >= 100.0 && t < 400.0));
  }
  // The inheritor returned after the repair and visits its belt checkpoints again.
  const auto returns = events(sim, "return", heir);
  REQUIRE(returns.size() == 1);
  CHECK(returns[0]["role"] == "inheritor");
  CHECK(returns[0]["t"].get<double>() >= 400.0);
  CHECK(deliveries(sim, heir, models[1]["model"], left, 600) >= 1);
  // At the end every agent runs its own task, and everybody agrees.
  for (std::size_t i = 0; i < sim.size(); ++i) CHECK(sim.agent(i).task() == i);
  all_agree(sim, c2, static_cast<std::uint16_t>(c2));
}

TEST_CASE(
    "an heir whose owner is back makes no new request for the held task while it walks to a "
    "stand") {
  // The owner may be asking for the same door at once: until the heir gives the task back (the
  // moment it stands) it only finishes a request it had open. Two things keep it so: move()
  // gives the task back at the first arrival, before the next departure, and look_ahead opens
  // nothing while the give-back is pending (it alone holds when a step ends on kMaxStepsPerTick
  // edges at an arrival). The sweep fails when both are gone, not when only one is.
  const Depot& d = depot();
  std::size_t runs = 0, on_edge = 0, finished = 0, longest = 0;
  for (std::uint32_t repair = 440; repair < 1640; repair += 10) {
    const GiveBack g = give_back_after_repair(d.s, d.m, repair);
    if (!g.inherited) continue;
    INFO("c2 repaired at tick " << repair);
    ++runs;
    CHECK(g.given_back);
    CHECK(g.new_requests == 0);
    if (g.on_edge) ++on_edge;
    if (g.confirms > 0) ++finished;
    longest = std::max<std::size_t>(longest, g.window_ticks);
  }
  MESSAGE(runs << " repair moments: the heir was on an edge at " << on_edge << ", finished an open "
               << "request at " << finished << ", gave back after at most " << longest << " ticks");
  // The window was met: the heir often learnt of the Return on an edge, and finished a request of
  // the task it had open before giving the task back.
  CHECK(runs >= 100);
  CHECK(on_edge * 4 >= runs);
  CHECK(finished * 4 >= runs);
}

TEST_CASE(
    "a collector crashes: its group reports it within the bound, a belt agent inherits, "
    "and the restarted collector takes its task back") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  const std::size_t c2 = sim.index("c2");
  sim.before_tick = [&](std::uint32_t t) {
    if (t == 400) sim.crash(c2);
    if (t == 1600) sim.restart(c2);
  };
  sim.run(2400);
  no_errors(sim);
  std::vector<Json> sent;
  for (const auto& w : events(sim, "warning"))
    if (w["sent"] == true) sent.push_back(w);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0]["agent"] == "c1");  // the lowest-id live collector
  CHECK(sent[0]["kind"] == "crash");
  const double detected = sent[0]["t"];
  CHECK(detected > 100.0);
  CHECK(detected <= 100.0 + firmware::kHeartbeatMisses * firmware::kHeartbeatSeconds + 1.0);
  const auto inherits = events(sim, "inherit");
  REQUIRE(inherits.size() == 1);
  const std::string heir = inherits[0]["agent"];
  CHECK(inherits[0]["task"] == "c2");
  CHECK(deliveries(sim, heir, "collectors", 100, 400) >= 3);
  // The restart: boot at the region it crashed in, Return, and the heir goes back.
  const auto boots = events(sim, "boot", "c2");
  REQUIRE(boots.size() == 2);
  CHECK(boots[1]["restart"] == true);
  CHECK(boots[1]["region"] == events(sim, "crash", "c2").at(0)["region"]);
  CHECK(events(sim, "return", heir).size() == 1);
  CHECK(deliveries(sim, "c2", "collectors", 400, 600) >= 2);
  for (std::size_t i = 0; i < sim.size(); ++i) CHECK(sim.agent(i).task() == i);
}

TEST_CASE(
    "a collector crashes inside the door: the helpers locked for it unlock, the mission "
    "goes on") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  std::optional<std::size_t> victim;
  std::uint32_t crash_tick = 0;
  std::set<std::size_t> locked;
  sim.before_tick = [&](std::uint32_t t) {
    if (victim || t < 100) return;
    for (std::size_t i = 0; i < 4; ++i) {
      if (region_of(d, sim.agent(i)) != "d") continue;
      // Both switches held for this collector alone.
      std::set<std::size_t> l;
      for (std::size_t h = 4; h < sim.size(); ++h)
        if (sim.agent(h).serves(static_cast<std::uint16_t>(i)) && sim.agent(h).served_count() == 1)
          l.insert(h);
      if (l.size() < 2) continue;
      victim = i;
      crash_tick = t;
      locked = l;
      sim.crash(i);
      return;
    }
  };
  // (serves the victim, how many it serves) of each such helper once the bound has passed.
  std::map<std::size_t, std::pair<bool, std::size_t>> after_bound;
  const auto bound_ticks = static_cast<std::uint32_t>(
      (firmware::kHeartbeatMisses * firmware::kHeartbeatSeconds + 1.0) / d.s.run.tick);
  sim.after_tick = [&](std::uint32_t t) {
    if (victim && t == crash_tick + bound_ticks)
      for (std::size_t h : locked)
        after_bound[h] = {sim.agent(h).serves(static_cast<std::uint16_t>(*victim)),
                          sim.agent(h).served_count()};
  };
  sim.run(2000);
  REQUIRE(victim);
  no_errors(sim);
  const std::string id = sim.id(*victim);
  const double crashed = crash_tick * d.s.run.tick;
  // Every helper locked for it unlocked because its requester failed, within the bound.
  std::size_t unlocked = 0;
  for (const auto& u : events(sim, "unlock"))
    if (u["reason"] == "requester_failed") {
      ++unlocked;
      CHECK(u["t"].get<double>() - crashed <=
            firmware::kHeartbeatMisses * firmware::kHeartbeatSeconds + 1.0);
    }
  // Within the bound each helper let go of it: it unlocked, or it still serves live requesters
  // whose requests overlapped.
  REQUIRE(after_bound.size() == locked.size());
  for (const auto& [h, still] : after_bound) {
    INFO(sim.id(h));
    CHECK_FALSE(still.first);
    CHECK((still.second > 0 || unlocked > 0));
  }
  // Its task went to a belt agent, and the other collectors kept delivering.
  const auto inherits = events(sim, "inherit");
  REQUIRE(inherits.size() == 1);
  CHECK(inherits[0]["task"] == id);
  for (std::size_t c = 0; c < 4; ++c)
    if (c != *victim) CHECK(deliveries(sim, sim.id(c), "collectors", crashed, 500) >= 2);
}

TEST_CASE("a helper crashes while locked before the requester entered: it waits for a new one") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  std::optional<std::size_t> helper;
  std::uint32_t crash_tick = 0;
  sim.before_tick = [&](std::uint32_t t) {
    if (helper || t < 100) return;
    // A locked helper standing at its switch while some collector still waits outside.
    for (std::size_t h = 4; h < sim.size(); ++h) {
      if (sim.agent(h).mode() != firmware::AgentMode::kLocked || sim.agent(h).moving()) continue;
      bool waiting = false;
      for (std::size_t c = 0; c < 4; ++c)
        waiting = waiting || (sim.agent(c).mode() == firmware::AgentMode::kRequesting &&
                              region_of(d, sim.agent(c)) != "d" && !sim.agent(c).moving());
      if (!waiting) continue;
      helper = h;
      crash_tick = t;
      sim.crash(h);
      return;
    }
  };
  sim.run(1600);
  REQUIRE(helper);
  no_errors(sim);
  const double crashed = crash_tick * d.s.run.tick;
  const std::string hid = sim.id(*helper);
  // Each collector that later entered the door had every reply from a live helper first.
  for (std::size_t c = 0; c < 4; ++c) {
    const std::string cid = sim.id(c);
    std::optional<double> entered;
    for (const auto& e : events(sim, "arrive", cid))
      if (e["t"].get<double>() > crashed && e["region"] == "d") {
        entered = e["t"];
        break;
      }
    if (!entered) continue;
    std::set<std::string> props;
    for (const auto& r : events(sim, "replied", cid)) {
      const double t = r["t"];
      if (t > crashed - 60.0 && t <= *entered) props.insert(r["prop"].get<std::string>());
    }
    INFO(cid << " entered the door at " << *entered);
    CHECK(props.count("o") == 1);
    CHECK(props.count("o2") == 1);
  }
  // A crashed belt agent's task is not inherited by anybody (no group has that capacity).
  CHECK(events(sim, "inherit").empty());
  CHECK(events(sim, "warning").size() >= sim.size() - 1);
  (void)hid;
}

TEST_CASE("two collectors fail at once; each task gets its own inheritor") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  sim.before_tick = [&](std::uint32_t t) {
    if (t == 400) {
      sim.break_agent(sim.index("c1"));
      sim.crash(sim.index("c3"));
    }
  };
  sim.run(1600);
  no_errors(sim);
  const auto inherits = events(sim, "inherit");
  REQUIRE(inherits.size() == 2);
  std::set<std::string> tasks, heirs;
  for (const auto& e : inherits) {
    tasks.insert(e["task"]);
    heirs.insert(e["agent"]);
  }
  CHECK(tasks == std::set<std::string>{"c1", "c3"});
  CHECK(heirs.size() == 2);
  for (const auto& e : inherits) {
    CHECK(deliveries(sim, e["agent"], "collectors", 100, 400) >= 2);
    all_agree(sim, sim.index(e["task"]), static_cast<std::uint16_t>(index_of(sim, e["agent"])));
  }
}

TEST_CASE("a failure during an inheritance election, and an inheritor that fails itself") {
  const Depot& d = depot();
  // Who wins when nothing else happens.
  std::string first;
  {
    testing::Sim sim(d.s, d.m);
    sim.before_tick = [&](std::uint32_t t) {
      if (t == 400) sim.break_agent(sim.index("c2"));
    };
    sim.run(420);
    REQUIRE(events(sim, "inherit").size() == 1);
    first = events(sim, "inherit")[0]["agent"];
  }
  SUBCASE("the favourite breaks while the bids are out") {
    testing::Sim sim(d.s, d.m);
    sim.before_tick = [&](std::uint32_t t) {
      if (t == 400) sim.break_agent(sim.index("c2"));
      if (t == 402) sim.break_agent(sim.index(first));
    };
    sim.run(1200);
    no_errors(sim);
    const auto inherits = events(sim, "inherit");
    REQUIRE(inherits.size() == 1);
    CHECK(inherits[0]["task"] == "c2");
    CHECK(inherits[0]["agent"] != first);
    CHECK(deliveries(sim, inherits[0]["agent"], "collectors", 100, 300) >= 2);
  }
  SUBCASE("the inheritor crashes in the collectors' area; another takes over; it comes back") {
    testing::Sim sim(d.s, d.m);
    const std::size_t heir = sim.index(first);
    sim.before_tick = [&](std::uint32_t t) {
      if (t == 400) sim.break_agent(sim.index("c2"));
      if (t == 800) sim.crash(heir);
      if (t == 1400) sim.restart(heir);
    };
    sim.run(2200);
    no_errors(sim);
    const auto inherits = events(sim, "inherit");
    REQUIRE(inherits.size() == 2);
    CHECK(inherits[1]["task"] == "c2");
    CHECK(inherits[1]["agent"] != first);
    const std::string second = inherits[1]["agent"];
    CHECK(deliveries(sim, second, "collectors", 200, 550) >= 2);
    // The restarted first heir walks back from the collectors' area into its own task.
    const auto models = events(sim, "model", first);
    REQUIRE(!models.empty());
    CHECK(models.back()["task"] == first);
    CHECK(models.back()["t"].get<double>() > 350.0);
    CHECK(sim.agent(heir).task() == heir);
    CHECK(sim.agent(heir).model_group() == group_of(d, heir));
  }
}

TEST_CASE("soak: 60 random breaks, crashes and repairs; every task keeps progressing") {
  const Depot& d = depot();
  testing::Sim sim(d.s, d.m);
  std::mt19937_64 rng(7);
  struct Down {
    bool crashed = false;
    std::uint32_t until = 0;
  };
  std::map<std::size_t, Down> down;
  std::size_t injected = 0;
  sim.before_tick = [&](std::uint32_t t) {
    for (auto it = down.begin(); it != down.end();) {
      if (it->second.until == t) {
        if (it->second.crashed)
          sim.restart(it->first);
        else
          sim.repair_agent(it->first);
        ++injected;
        it = down.erase(it);
      } else {
        ++it;
      }
    }
    if (t % 97 != 0 || down.size() >= 2) return;
    const std::size_t a = rng() % sim.size();
    if (down.count(a)) return;
    // At most one agent of a group is down at a time.
    for (const auto& [b, x] : down)
      if (group_of(d, b) == group_of(d, a)) return;
    const bool crash = (rng() & 1u) != 0;
    if (crash)
      sim.crash(a);
    else
      sim.break_agent(a);
    down[a] = {crash, t + 80 + static_cast<std::uint32_t>(rng() % 400)};
    ++injected;
  };
  sim.run(12000);  // 3000 s
  no_errors(sim);
  CHECK(injected >= 50);
  // Every collector task progressed in every quarter of the run, whoever served it.
  for (std::size_t c = 0; c < 4; ++c) {
    const std::string owner = sim.id(c);
    for (int k = 0; k < 4; ++k) {
      const double from = k * 750.0, to = from + 750.0;
      const std::size_t n = task_deliveries(sim, owner, from, to);
      INFO(owner << " in [" << from << ", " << to << ")");
      CHECK(n >= 1);
    }
  }
  // No helper is left locked for a failed requester, and no collector waits for replies that
  // cannot come: whoever requests at the end started less than T_u + the heartbeat bound ago.
  for (std::size_t h = 0; h < sim.size(); ++h) {
    if (sim.dead(h)) continue;
    for (std::size_t r = 0; r < sim.size(); ++r) {
      if (!sim.agent(h).serves(static_cast<std::uint16_t>(r))) continue;
      INFO(sim.id(h) << " serves " << sim.id(r));
      CHECK_FALSE(sim.dead(r));
      CHECK_FALSE(sim.agent(r).broken());
    }
  }
  for (std::size_t c = 0; c < 4; ++c) {
    if (sim.dead(c) || sim.agent(c).mode() != firmware::AgentMode::kRequesting) continue;
    double since = 0.0;
    for (const auto& e : events(sim, "request", sim.id(c)))
      if (e["resend"] == 0) since = e["t"];
    INFO(sim.id(c) << " requesting since " << since);
    CHECK(3000.0 - since < d.s.run.ultimate_time * 4);
  }
}

namespace {

// What a requester does when it breaks on the edge into the door after its Replies (its request
// covered) and is repaired `repair_delay` ticks later: the helpers unlocked at the Warning, so
// its cover is gone. The requester is c2 on its own task, or (`heir`) the belt agent running
// c2's task after c2 broke at tick 400 for good.
struct EdgeBreak {
  bool hit = false;            // it broke on an edge into the door, its request covered
  std::string who;             // the requester that broke there
  bool held = false;           // after the repair it waited for replies short of the door
  bool entered_after = false;  // it reached the door after the repair
  std::size_t uncovered = 0;   // ticks it stood (or moved on) in the door without both switches
};

EdgeBreak break_on_door_edge(const scenario::Scenario& s, const build::BuildResult& m, bool heir,
                             std::uint32_t from_tick, std::uint32_t on_edge_ticks,
                             std::uint32_t repair_delay) {
  const Depot& d = depot();
  testing::Sim sim(s, m);
  const auto c2 = static_cast<std::uint16_t>(sim.index("c2"));
  EdgeBreak out;
  std::optional<std::size_t> victim;
  if (!heir) victim = c2;
  std::optional<std::uint32_t> break_at, repair_at;
  std::uint32_t moving_for = 0;
  sim.before_tick = [&](std::uint32_t t) {
    if (heir && t == 400) sim.break_agent(c2);
    if (break_at && t == *break_at) sim.break_agent(*victim);
    if (repair_at && t == *repair_at) sim.repair_agent(*victim);
  };
  sim.after_tick = [&](std::uint32_t t) {
    if (!victim)
      for (std::size_t i = 0; i < sim.size(); ++i)
        if (i != c2 && sim.agent(i).task() == c2) victim = i;
    if (!victim) return;
    const firmware::AgentCore& a = sim.agent(*victim);
    const auto self = static_cast<std::uint16_t>(*victim);
    if (!break_at && t >= from_tick && a.moving() && !a.on_detour() &&
        a.mode() == firmware::AgentMode::kRequesting && region_of(d, a) != "d" &&
        (!heir || a.task() == c2)) {
      const planner::Plan& p = a.plan();
      if (p.requirement(p.next(a.position_index())) != planner::kNoRequirement &&
          moving_for++ == on_edge_ticks) {
        // Broken from the next tick on, still on the edge.
        out.hit = true;
        out.who = sim.id(*victim);
        break_at = t + 1;
        repair_at = t + 1 + repair_delay;
      }
    }
    if (repair_at && t >= *repair_at && !out.entered_after)
      for (const wire::Trace& tr : a.traces())
        if (tr.event == wire::TraceEvent::kWaitBegin && a.moving()) out.held = true;
    if (a.broken() || region_of(d, a) != "d") return;
    if (repair_at && t >= *repair_at) out.entered_after = true;
    // In the door: each switch held by a live helper standing there that serves it.
    bool o = false, o2 = false;
    for (std::size_t h = 0; h < sim.size(); ++h) {
      const firmware::AgentCore& x = sim.agent(h);
      if (sim.dead(h) || x.broken() || x.moving() || !x.serves(self)) continue;
      const std::string r = region_of(d, x);
      o = o || r == "o";
      o2 = o2 || r == "o2";
    }
    if (!(o && o2)) ++out.uncovered;
  };
  sim.run(from_tick + 400);
  if (repair_at) sim.run(*repair_at + 400 - sim.tick());
  no_errors(sim);
  return out;
}

}  // namespace

TEST_CASE(
    "a requester broken on the edge into the door after its Replies enters it after the repair "
    "only when covered again") {
  // The helpers unlock at the break's Warning (the robot may stay broken long); the repaired
  // requester must not finish the edge into the door uncovered: it stops short of the door,
  // asks again and enters once both switches are held for it. A small horizon makes the
  // collectors ask late, so the switches are seldom held for somebody else by chance (the
  // verifier, which checks the labels, would not see the fault then; the helper check here does).
  const Depot& d = depot();
  scenario::Scenario s = d.s;
  s.run.horizon = 3.0;
  std::size_t runs = 0, held = 0, entered = 0;
  for (bool heir : {false, true})
    for (std::uint32_t from : {200u, 520u, 900u})
      for (std::uint32_t on_edge : {0u, 1u})
        for (std::uint32_t delay : {1u, 2u, 4u, 8u, 16u, 40u, 100u, 176u}) {
          INFO((heir ? "the heir" : "c2")
               << " breaks on the door edge after tick " << from << " (" << on_edge
               << " ticks on the edge), repaired " << delay << " ticks later");
          const EdgeBreak e =
              break_on_door_edge(s, d.m, heir, heir ? from + 400 : from, on_edge, delay);
          if (!e.hit) continue;
          INFO(e.who);
          ++runs;
          if (e.held) ++held;
          if (e.entered_after) ++entered;
          CHECK(e.uncovered == 0);
        }
  MESSAGE(runs << " breaks on the edge into the door, " << held << " held short of it after the "
               << "repair, " << entered << " entered it after the repair");
  CHECK(runs >= 64);
  CHECK(held * 4 >= runs * 3);
  CHECK(entered * 4 >= runs * 3);
}
