#include "host/run/schedule.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::run {
namespace {

using scenario::Failure;
using scenario::FailureKind;

constexpr std::uint32_t kNever = std::numeric_limits<std::uint32_t>::max();

// A number of seconds, all of `text`, finite and not negative.
std::optional<double> parse_seconds(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) || v < 0.0)
    return std::nullopt;
  return v;
}

// One failure of the merged list and where it came from, for messages.
struct Entry {
  Failure failure;
  std::string where;         // "file: /failures/0", "--fail c2@30"
  std::string at_where;      // the same, pointing at the time
  std::string repair_where;  // who gave the repair
};

struct Interval {
  std::size_t agent = 0;  // index into the flat agent list
  std::size_t group = 0;
  std::uint32_t from = 0;  // fail tick
  std::uint32_t to = 0;    // repair tick (kNever: not repaired)
};

struct TeamAgent {
  std::string id;
  std::size_t group = 0;
};

std::vector<TeamAgent> team(const scenario::Scenario& s) {
  std::vector<TeamAgent> out;
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (const auto& a : s.groups[g].agents) out.push_back({a.id, g});
  return out;
}

std::optional<std::size_t> find_agent(const std::vector<TeamAgent>& agents, const std::string& id) {
  for (std::size_t i = 0; i < agents.size(); ++i)
    if (agents[i].id == id) return i;
  return std::nullopt;
}

std::string scenario_where(const scenario::Scenario& s, std::size_t i) {
  return (s.path.empty() ? std::string("scenario") : s.path) + ": /failures/" + std::to_string(i);
}

void validate_entries(const scenario::Scenario& s, const std::vector<Entry>& entries,
                      const RunSpan& span) {
  const auto agents = team(s);
  const double end = span.duration();
  const std::string end_text =
      " (the run ends at " + format_seconds(end, 6) + ", tick " + std::to_string(span.ticks) + ")";
  // Per agent: the failures in time order, to find overlaps.
  std::map<std::string, std::vector<const Entry*>> by_agent;
  for (const Entry& e : entries) {
    const Failure& f = e.failure;
    if (!find_agent(agents, f.agent))
      throw UserError(e.where + ": unknown agent '" + f.agent + "'");
    if (!std::isfinite(f.at) || f.at < 0.0)
      throw UserError(e.at_where + ": expected a failure time of at least 0 s");
    if (f.at > end + 1e-9)
      throw UserError(e.at_where + ": the failure at " + format_seconds(f.at, 6) +
                      " is after the end of the run" + end_text);
    if (f.repair_at) {
      const double r = *f.repair_at;
      if (!(r > f.at))
        throw UserError(e.repair_where + ": expected a repair time after the failure (at " +
                        format_seconds(f.at, 6) + "), got " + format_seconds(r, 6));
      if (r > end + 1e-9)
        throw UserError(e.repair_where + ": the repair at " + format_seconds(r, 6) +
                        " is after the end of the run" + end_text);
      const std::uint32_t k = event_tick(f.at, span.tick), rk = event_tick(r, span.tick);
      if (rk <= k)
        throw UserError(e.repair_where + ": the repair at " + format_seconds(r, 6) +
                        " falls in the failure's tick " + std::to_string(k) +
                        "; expected it at least one tick (" + format_seconds(span.tick, 6) +
                        ") later");
    }
    by_agent[f.agent].push_back(&e);
  }
  for (auto& [id, list] : by_agent) {
    std::stable_sort(list.begin(), list.end(),
                     [](const Entry* a, const Entry* b) { return a->failure.at < b->failure.at; });
    for (std::size_t i = 1; i < list.size(); ++i) {
      const Failure& prev = list[i - 1]->failure;
      const Failure& next = list[i]->failure;
      const bool apart =
          prev.repair_at && event_tick(next.at, span.tick) > event_tick(*prev.repair_at, span.tick);
      if (apart) continue;
      throw UserError(list[i]->where + ": the failure of " + id + " at " +
                      format_seconds(next.at, 6) + " overlaps its failure at " +
                      format_seconds(prev.at, 6) + " (" +
                      (prev.repair_at ? "repaired at " + format_seconds(*prev.repair_at, 6)
                                      : std::string("never repaired")) +
                      "); expected each failure to start after the previous one's repair tick");
    }
  }
}

std::vector<Entry> scenario_entries(const scenario::Scenario& s,
                                    const std::vector<Failure>& failures) {
  std::vector<Entry> out;
  for (std::size_t i = 0; i < failures.size(); ++i) {
    const std::string w = scenario_where(s, i);
    out.push_back({failures[i], w + "/agent", w + "/at", w + "/repair_at"});
  }
  return out;
}

std::vector<Failure> sorted(std::vector<Entry> entries) {
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.failure.at != b.failure.at) return a.failure.at < b.failure.at;
    return a.failure.agent < b.failure.agent;
  });
  std::vector<Failure> out;
  out.reserve(entries.size());
  for (auto& e : entries) out.push_back(std::move(e.failure));
  return out;
}

// A time on whole ticks, rounded to microseconds so that it prints as written.
double tick_time(std::uint32_t k, double tick) {
  return std::round(static_cast<double>(k) * tick * 1e6) / 1e6;
}

}  // namespace

const char* to_string(scenario::FailureKind kind) {
  return kind == FailureKind::kCrash ? "crash" : "break";
}

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  // Reject the top partial block of the engine's range so every residue is equally likely.
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  for (;;) {
    const std::uint64_t x = rng();
    if (x < limit) return x % n;
  }
}

std::uint32_t event_tick(double t, double tick) {
  const double k = std::ceil(t / tick - 1e-9);
  if (!(k >= 1.0)) return 1;
  if (k >= static_cast<double>(kNever)) return kNever - 1;
  return static_cast<std::uint32_t>(k);
}

std::size_t default_chaos_events(const RunSpan& span) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(span.duration() / 60.0)));
}

std::size_t chaos_max_down(const scenario::Scenario& s) {
  return s.agent_count() / 4;
}

FailFlag parse_fail_flag(const std::string& text) {
  const auto bad = [&]() {
    return UserError("--fail '" + text +
                     "': expected AGENT@SECONDS[:break|crash], e.g. c2@120:crash");
  };
  const auto at = text.find('@');
  if (at == std::string::npos || at == 0) throw bad();
  FailFlag f;
  f.text = text;
  f.agent = text.substr(0, at);
  std::string time = text.substr(at + 1);
  const auto colon = time.find(':');
  if (colon != std::string::npos) {
    const std::string kind = time.substr(colon + 1);
    time.resize(colon);
    if (kind == "break")
      f.kind = FailureKind::kBreak;
    else if (kind == "crash")
      f.kind = FailureKind::kCrash;
    else
      throw UserError("--fail '" + text + "': expected the kind break or crash after ':', got '" +
                      kind + "'");
  }
  const auto t = parse_seconds(time);
  if (!t) throw bad();
  f.at = *t;
  return f;
}

RepairFlag parse_repair_flag(const std::string& text) {
  const auto at = text.find('@');
  const auto t = at == std::string::npos ? std::nullopt : parse_seconds(text.substr(at + 1));
  if (at == 0 || !t)
    throw UserError("--repair '" + text + "': expected AGENT@SECONDS, e.g. c2@300");
  return {text.substr(0, at), *t, text};
}

std::vector<Failure> chaos_schedule(const scenario::Scenario& s, std::uint64_t seed,
                                    std::size_t events, const RunSpan& span,
                                    const std::vector<Failure>& existing) {
  const std::string who = "--chaos " + std::to_string(seed);
  if (events == 0) return {};
  const auto agents = team(s);
  const std::size_t max_down = chaos_max_down(s);
  if (max_down == 0)
    throw UserError(who + ": the scenario has " + std::to_string(agents.size()) +
                    " agents; at most agents/4 (rounded down) may be down at once, so chaos "
                    "needs at least 4 agents");
  // Failures on ticks 1 .. ticks-1, so that every repair still happens within the run.
  if (span.ticks < 2 || events > span.ticks - 1)
    throw UserError(who + ": " + std::to_string(events) + " failures do not fit in a run of " +
                    std::to_string(span.ticks) + " ticks (one per tick at most)");
  const std::uint32_t first = 1, width = span.ticks - 1;
  const auto min_down = std::max<std::uint32_t>(
      1, static_cast<std::uint32_t>(std::ceil(kChaosMinDown / span.tick - 1e-9)));
  const auto max_down_ticks = std::max<std::uint32_t>(
      min_down, static_cast<std::uint32_t>(std::floor(kChaosMaxDown / span.tick + 1e-9)));

  std::vector<Interval> taken;
  for (const Failure& f : existing) {
    const auto a = find_agent(agents, f.agent);
    if (!a) continue;
    taken.push_back({*a, agents[*a].group, event_tick(f.at, span.tick),
                     f.repair_at ? event_tick(*f.repair_at, span.tick) : kNever});
  }
  const auto covering = [&](std::uint32_t j) {
    std::size_t n = 0;
    for (const Interval& iv : taken) n += iv.from <= j && j < iv.to ? 1 : 0;
    return n;
  };
  const auto fits = [&](std::size_t agent, std::uint32_t from, std::uint32_t to) {
    const std::size_t group = agents[agent].group;
    for (const Interval& iv : taken) {
      // The same agent again only after its repair tick; its group only after the repair.
      if (iv.agent == agent && iv.from <= to && from <= iv.to) return false;
      if (iv.group == group && iv.from < to && from < iv.to) return false;
    }
    // Intervals only start inside [from, to) at their own start ticks: check those and `from`.
    if (covering(from) + 1 > max_down) return false;
    for (const Interval& iv : taken)
      if (iv.from > from && iv.from < to && covering(iv.from) + 1 > max_down) return false;
    return true;
  };

  std::mt19937_64 rng(seed);
  std::vector<Failure> out;
  for (std::size_t i = 0; i < events; ++i) {
    // Slot i of `events` equal slots of the failure ticks; a uniform tick inside it.
    const auto lo =
        first + static_cast<std::uint32_t>(static_cast<std::uint64_t>(width) * i / events);
    const auto hi =
        first + static_cast<std::uint32_t>(static_cast<std::uint64_t>(width) * (i + 1) / events);
    std::uint32_t k = lo + static_cast<std::uint32_t>(uniform_below(rng, hi - lo));
    const auto down =
        min_down + static_cast<std::uint32_t>(uniform_below(rng, max_down_ticks - min_down + 1));
    const FailureKind kind = uniform_below(rng, 2) == 0 ? FailureKind::kBreak : FailureKind::kCrash;
    for (;;) {
      const std::uint32_t r = static_cast<std::uint32_t>(
          std::min<std::uint64_t>(static_cast<std::uint64_t>(k) + down, span.ticks));
      std::vector<std::size_t> eligible;
      for (std::size_t a = 0; a < agents.size(); ++a)
        if (fits(a, k, r)) eligible.push_back(a);
      if (!eligible.empty()) {
        const std::size_t a = eligible[uniform_below(rng, eligible.size())];
        taken.push_back({a, agents[a].group, k, r});
        Failure f;
        f.agent = agents[a].id;
        f.at = tick_time(k, span.tick);
        f.kind = kind;
        f.repair_at = tick_time(r, span.tick);
        out.push_back(std::move(f));
        break;
      }
      // Nobody may fail now: try again when the next failure ends (or just after, for the same
      // agent).
      std::uint32_t next = kNever;
      for (const Interval& iv : taken) {
        if (iv.to > k && iv.to < next) next = iv.to;
        if (iv.to != kNever && iv.to + 1 > k && iv.to + 1 < next) next = iv.to + 1;
      }
      if (next == kNever || next > span.ticks - 1)
        throw UserError(who + ": only " + std::to_string(out.size()) + " of " +
                        std::to_string(events) + " failures fit in the run under the bounds (" +
                        std::to_string(max_down) +
                        " agents down at once, one per group); ask for fewer with "
                        "--chaos-events or run longer");
      k = next;
    }
  }
  return out;
}

std::vector<Failure> merge_schedule(const scenario::Scenario& s, const ScheduleInput& input,
                                    const RunSpan& span) {
  std::vector<Entry> entries = scenario_entries(s, s.failures);
  for (const FailFlag& f : input.fails) {
    Failure x;
    x.agent = f.agent;
    x.at = f.at;
    x.kind = f.kind;
    const std::string w = "--fail " + f.text;
    entries.push_back({x, w, w, w});
  }
  std::vector<const RepairFlag*> repairs;
  for (const RepairFlag& r : input.repairs) repairs.push_back(&r);
  std::stable_sort(repairs.begin(), repairs.end(),
                   [](const RepairFlag* a, const RepairFlag* b) { return a->at < b->at; });
  for (const RepairFlag* r : repairs) {
    Entry* target = nullptr;
    for (Entry& e : entries)
      if (e.failure.agent == r->agent && e.failure.at < r->at && !e.failure.repair_at &&
          (target == nullptr || e.failure.at >= target->failure.at))
        target = &e;
    if (target == nullptr)
      throw UserError("--repair " + r->text + ": " + r->agent + " has no failure before " +
                      format_seconds(r->at, 6) + " without a repair");
    target->failure.repair_at = r->at;
    target->repair_where = "--repair " + r->text;
  }
  // The chaos events go around a valid schedule, so check that first.
  validate_entries(s, entries, span);
  if (input.chaos) {
    std::vector<Failure> existing;
    for (const Entry& e : entries) existing.push_back(e.failure);
    const std::size_t n = input.chaos->events.value_or(default_chaos_events(span));
    const auto chaos = chaos_schedule(s, input.chaos->seed, n, span, existing);
    for (std::size_t i = 0; i < chaos.size(); ++i) {
      const std::string w =
          "--chaos " + std::to_string(input.chaos->seed) + " failure " + std::to_string(i);
      entries.push_back({chaos[i], w, w, w});
    }
    validate_entries(s, entries, span);
  }
  return sorted(std::move(entries));
}

void validate_schedule(const scenario::Scenario& s, const std::vector<Failure>& failures,
                       const RunSpan& span) {
  validate_entries(s, scenario_entries(s, failures), span);
}

nlohmann::ordered_json failures_json(const std::vector<Failure>& failures) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Failure& f : failures) {
    nlohmann::ordered_json j;
    j["agent"] = f.agent;
    j["at"] = f.at;
    j["kind"] = to_string(f.kind);
    if (f.repair_at) j["repair_at"] = *f.repair_at;
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace couplet::run
