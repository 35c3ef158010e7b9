// RUNDIR/trace.jsonl as an append-only journal (docs/trace-format.md, "The journal"): the `run`
// line first; then, as the run goes, each tick's lines once no agent can add to it, sorted by
// agent and then by the order the agent recorded them, written to the file in one piece; at the
// end every agent's `stats` and the `end` line. A run killed at any moment leaves the ticks
// written so far, which verify reads as a partial run. Events that cannot be recorded (over the
// bound per agent and tick, or not the sender's) are lost with a `loss` line saying how many.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/run/trace_json.h"
#include "host/trace/events.h"
#include "shared/wire/messages.h"
#include "shared/wire/run_stats.h"

namespace couplet::run {

class TraceJournal {
 public:
  // `bound`: trace events one agent may add in one tick (more are lost).
  TraceJournal(TraceContext context, std::uint32_t bound);
  TraceJournal(const TraceJournal&) = delete;
  TraceJournal& operator=(const TraceJournal&) = delete;
  ~TraceJournal();

  // Creates `path` (replacing a file there) and writes the `run` line. Throws UserError.
  void open(const std::string& path, trace::Run header);
  // A trace event `sender` sent, stamped `stamp`, as it arrives.
  void add(std::uint16_t sender, std::uint32_t stamp, const wire::Trace& t);
  // The host's `crash` line for an injected crash of `agent` standing at global region `region`.
  void add_crash(std::uint16_t agent, std::uint32_t stamp, RegionId region, std::uint32_t time_ms);
  // Writes the lines of every tick before `tick` not written yet.
  void write_before(std::uint32_t tick);
  // Writes the rest, every agent's `stats` line and the `end` line (its `lost` filled in here),
  // and closes the file.
  void close(trace::End end);

  [[nodiscard]] const AgentCounters& counters(std::uint16_t agent) const {
    return converter_.counters(agent);
  }
  [[nodiscard]] std::size_t deliveries(std::uint16_t agent) const { return deliveries_.at(agent); }
  // What was lost of an agent's, by wire::LossKind name, as its `loss` lines add up.
  [[nodiscard]] const trace::Counts& lost(std::uint16_t agent) const { return lost_.at(agent); }
  // The largest tick of any line so far.
  [[nodiscard]] std::uint32_t last_tick() const { return last_tick_; }
  // Every line written, in order.
  [[nodiscard]] const std::vector<nlohmann::json>& lines() const { return lines_; }
  // Why writing failed, if it did (the run goes on; the trace is then incomplete).
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  struct Line {
    std::uint32_t tick = 0;
    std::uint16_t agent = 0;
    std::uint64_t order = 0;  // arrival order: an agent's own order among its lines
    trace::Event event;
  };
  void push(std::uint16_t agent, trace::Event event);
  void lose(std::uint16_t agent, std::uint32_t tick, std::uint32_t time_ms, wire::LossKind what);
  void write_lines(std::vector<Line> lines);
  void write_text(const std::string& text);

  TraceConverter converter_;
  TraceContext ctx_;
  std::uint32_t bound_;
  int fd_ = -1;
  std::string path_;
  std::string error_;
  std::vector<Line> pending_;
  std::uint64_t order_ = 0;
  std::uint32_t last_tick_ = 0;
  std::vector<std::size_t> deliveries_;
  std::vector<trace::Counts> lost_;
  std::vector<std::uint32_t> tick_of_count_;  // per agent: the tick counted in count_
  std::vector<std::uint32_t> count_;          // per agent: events added in that tick
  // Host losses not written yet: (tick, agent, kind) → count, and the loss's time.
  std::map<std::tuple<std::uint32_t, std::uint16_t, wire::LossKind>,
           std::pair<std::uint32_t, double>>
      host_losses_;
  std::vector<nlohmann::json> lines_;
};

}  // namespace couplet::run
