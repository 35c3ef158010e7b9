// Failure schedules of a run (docs/failures.md): the scenario's `failures`, the
// command line's --fail / --repair and a seeded --chaos schedule, merged into one sorted list,
// validated against the run's length, and mapped to the ticks at which the host injects them.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/scenario/scenario.h"

namespace couplet::run {

// `--fail ID@T[:break|crash]` as given (kind defaults to break).
struct FailFlag {
  std::string agent;
  double at = 0.0;
  scenario::FailureKind kind = scenario::FailureKind::kBreak;
  std::string text;  // the flag's value, for messages
};

// `--repair ID@T` as given.
struct RepairFlag {
  std::string agent;
  double at = 0.0;
  std::string text;
};

// Throw UserError naming the flag and what was expected.
[[nodiscard]] FailFlag parse_fail_flag(const std::string& text);
[[nodiscard]] RepairFlag parse_repair_flag(const std::string& text);

struct ChaosOptions {
  std::uint64_t seed = 0;
  std::optional<std::size_t> events;  // failures to inject; default_chaos_events() when unset
};

struct ScheduleInput {
  std::vector<FailFlag> fails;
  std::vector<RepairFlag> repairs;
  std::optional<ChaosOptions> chaos;
};

// How long a run is, as the schedule sees it.
struct RunSpan {
  std::uint32_t ticks = 0;
  double tick = 0.5;  // seconds
  [[nodiscard]] double duration() const { return ticks * tick; }
};

// The tick before which an event at `t` seconds happens: k = ceil(t / tick), at least 1.
[[nodiscard]] std::uint32_t event_tick(double t, double tick);

// One failure per started minute of the run, at least one.
[[nodiscard]] std::size_t default_chaos_events(const RunSpan& span);

// Chaos bounds (docs/failures.md): at most one agent per group and at most ⌊agents/4⌋
// agents down at once, never an agent twice at once.
[[nodiscard]] std::size_t chaos_max_down(const scenario::Scenario& s);

// Seconds a chaos failure lasts before its repair (unless the run ends first).
inline constexpr double kChaosMinDown = 20.0;
inline constexpr double kChaosMaxDown = 120.0;

// `events` random failures (break or crash, each with a repair 20–120 s later or at the end of
// the run) of random agents at times spread over the run, on whole ticks, deterministic from
// `seed` on every platform; they respect the chaos bounds together with `existing` (which they
// are not merged into). Throws UserError when the bounds leave no room for them.
[[nodiscard]] std::vector<scenario::Failure> chaos_schedule(
    const scenario::Scenario& s, std::uint64_t seed, std::size_t events, const RunSpan& span,
    const std::vector<scenario::Failure>& existing = {});

// The scenario's failures, the flags and the chaos schedule in one list sorted by (at, agent):
// each --repair attaches to that agent's latest failure before it that has no repair yet.
// Validated as by validate_schedule; errors name the flag or the scenario's JSON path.
[[nodiscard]] std::vector<scenario::Failure> merge_schedule(const scenario::Scenario& s,
                                                            const ScheduleInput& input,
                                                            const RunSpan& span);

// Throws UserError when a failure names an unknown agent, lies outside the run (or at tick 0
// for a repair), has its repair no later than its own tick, or overlaps another failure of the
// same agent (the next may start only after the repair's tick).
void validate_schedule(const scenario::Scenario& s, const std::vector<scenario::Failure>& failures,
                       const RunSpan& span);

// The `failures` array of the scenario format.
[[nodiscard]] nlohmann::ordered_json failures_json(const std::vector<scenario::Failure>& failures);

[[nodiscard]] const char* to_string(scenario::FailureKind kind);

// Uniform integer in [0, n) from a 64-bit engine by rejection: the same numbers on every
// standard library, unlike std::uniform_int_distribution. n > 0.
[[nodiscard]] std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

}  // namespace couplet::run
