#include "host/run/run.h"

#include <unistd.h>

#include <algorithm>
#include <boost/asio.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include "host/run/control_port.h"
#include "host/run/deployment_info.h"
#include "host/run/journal.h"
#include "host/run/process.h"
#include "host/run/rundir.h"
#include "host/run/trace_json.h"
#include "host/util/error.h"
#include "host/util/measure.h"
#include "host/util/text.h"
#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"

namespace couplet::run {
namespace {

// What each agent's control handshake must prove: its public key from the peer table.
std::vector<wire::PublicKey> agent_public_keys(const DeploymentInfo& info) {
  std::vector<wire::PublicKey> keys;
  for (const auto& a : info.agents) keys.push_back(a.public_key);
  return keys;
}

namespace asio = boost::asio;
using Tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr auto kPollPeriod = std::chrono::milliseconds(20);
constexpr auto kProgressPeriod = std::chrono::milliseconds(200);
constexpr std::int64_t kRealtimeLeadMs = 300;  // Start → simulated time 0
constexpr double kEofGrace = 1.0;  // seconds to wait for the last bytes after a process ended

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The last non-empty line of an agent's log: a refusal at boot says there why.
std::string last_log_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string join_ids(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

// One injection: a failure or its repair, before Tick(tick) in lockstep.
struct FailureEvent {
  std::size_t failure = 0;  // index into the schedule
  bool repair = false;
  std::uint16_t agent = 0;
  std::uint32_t tick = 0;
  double at = 0.0;  // seconds (realtime)
};

struct AgentState {
  AgentProcess process;
  AgentOutcome outcome;
  ControlLink* connection = nullptr;
  bool eof = false;  // its control connection ended
  std::optional<Clock::time_point> ended_at;
  std::uint32_t done_tick = 0;  // last TickDone
  bool done_current = false;
  std::optional<RegionId> region;  // where its last boot or arrival (or crash) was
  bool down = false;               // killed by an injected crash, not restarted (yet)
  bool restarting = false;         // restarted, its TickDone(0) not in yet
};

enum class Phase { kBoot, kRunning, kStopping, kDone };

class Orchestrator {
 public:
  Orchestrator(const scenario::Scenario& sc, DeploymentInfo info, TraceContext trace_ctx,
               const RunOptions& options, std::uint32_t ticks, double duration)
      : sc_(sc),
        info_(std::move(info)),
        trace_ctx_(std::move(trace_ctx)),
        options_(options),
        ticks_(ticks),
        duration_(duration),
        control_(
            io_, info_.host_identity, agent_public_keys(info_),
            {[this](ControlLink* c) { on_link(c); },
             [this](ControlLink* c, const wire::Received& m) { on_agent_message(*c->agent, m); },
             [this](ControlLink* c) { on_link_closed(c); }}),
        poll_timer_(io_),
        signals_(io_, SIGINT, SIGTERM, SIGHUP),
        encoder_(wire::kHostSender),
        journal_(trace_ctx_, options.trace_bound) {
    agents_.resize(info_.agents.size());
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      AgentOutcome& o = agents_[i].outcome;
      o.id = info_.agents[i].id;
      o.group = info_.agents[i].group_name;
      o.index = static_cast<std::uint16_t>(i);
    }
    expected_.assign(agents_.size(), 0);
    next_expected_.assign(agents_.size(), 0);
    progress_ = !options.quiet && ::isatty(STDERR_FILENO) == 1;
    const double tick_s = trace_ctx_.tick_seconds;
    for (std::size_t f = 0; f < sc_.failures.size(); ++f) {
      const scenario::Failure& x = sc_.failures[f];
      ExecutedFailure e;
      e.agent = x.agent;
      e.kind = x.kind;
      e.at = x.at;
      e.repair_at = x.repair_at;
      executed_.push_back(e);
      std::uint16_t agent = 0;
      while (agent < info_.agents.size() && info_.agents[agent].id != x.agent) ++agent;
      if (agent == info_.agents.size()) continue;  // validated before: cannot happen
      failure_events_.push_back({f, false, agent, event_tick(x.at, tick_s), x.at});
      if (x.repair_at)
        failure_events_.push_back({f, true, agent, event_tick(*x.repair_at, tick_s), *x.repair_at});
    }
    // Failures before repairs within a tick: a restarted agent then knows who else is down.
    std::stable_sort(failure_events_.begin(), failure_events_.end(),
                     [](const FailureEvent& a, const FailureEvent& b) {
                       if (a.tick != b.tick) return a.tick < b.tick;
                       if (a.repair != b.repair) return !a.repair;
                       return a.agent < b.agent;
                     });
  }

  RunResult run();

 private:
  void listen();
  void spawn_all();
  void on_link(ControlLink* c);
  void on_link_closed(ControlLink* c);
  // An agent gives up booting a little after the host would: no orphan outlives a dead host.
  [[nodiscard]] std::vector<std::string> boot_bound_args() const {
    return {"--boot-timeout", std::to_string(static_cast<long>(std::ceil(boot_timeout_)) + 5)};
  }
  void send(ControlLink* c, std::uint32_t tick, const wire::Message& m) {
    control_.send(c, tick, m);
  }
  void on_agent_message(std::uint16_t agent, const wire::Received& m);
  void all_booted();
  void send_tick();
  void dispatch_tick();
  void apply_failures(std::uint32_t tick, double sim_seconds);
  void inject(const FailureEvent& e, std::uint32_t tick, double sim_seconds);
  void crash(std::uint16_t agent, std::uint32_t stamp, std::uint32_t time_ms);
  void restart(std::uint16_t agent, std::uint32_t tick);
  void on_restarted(std::uint16_t agent);
  [[nodiscard]] RegionId last_region(std::uint16_t agent) const;
  [[nodiscard]] std::size_t live_count() const;
  void begin_stop(const std::string& error);
  void on_poll();
  void check_processes();
  void show_progress(bool final);
  [[nodiscard]] RunView view() const;
  void open_journal();
  void collect_counters(RunResult& r);
  RunResult finish();

  const scenario::Scenario& sc_;
  DeploymentInfo info_;
  TraceContext trace_ctx_;
  const RunOptions& options_;
  std::uint32_t ticks_;
  double duration_;

  asio::io_context io_;
  ControlPort control_;
  asio::steady_timer poll_timer_;
  asio::signal_set signals_;
  wire::FrameEncoder encoder_;
  TraceJournal journal_;
  std::vector<AgentState> agents_;
  std::vector<FailureEvent> failure_events_;  // sorted by (tick, failures first, agent)
  std::size_t next_failure_ = 0;
  std::vector<ExecutedFailure> executed_;
  wire::Start start_;           // as sent at the start, again to every restarted agent
  Clock::time_point sim_zero_;  // realtime: wall time at simulated time 0
  double boot_timeout_ = 0.0;
  Clock::time_point restart_deadline_;
  std::size_t restarting_ = 0;  // restarted agents whose TickDone(0) is not in yet

  Phase phase_ = Phase::kBoot;
  Clock::time_point started_;
  Clock::time_point boot_deadline_;
  Clock::time_point tick_sent_;
  Clock::time_point stop_deadline_;
  Clock::time_point realtime_end_;
  Clock::time_point last_progress_;
  std::uint32_t tick_ = 0;  // last Tick sent (lockstep)
  std::uint32_t done_count_ = 0;
  std::vector<std::uint32_t> expected_;       // for the Tick being answered
  std::vector<std::uint32_t> next_expected_;  // summed from TickDone(tick_)
  double tick_wall_total_ = 0.0;
  std::uint32_t ticks_timed_ = 0;
  double boot_seconds_ = 0.0;
  std::vector<std::string> errors_;
  bool progress_ = false;
  bool progress_shown_ = false;
};

void Orchestrator::listen() {
  boost::system::error_code ec;
  const Tcp::endpoint at(
      asio::ip::make_address(info_.control_host.empty() ? "127.0.0.1" : info_.control_host, ec),
      info_.control_port);
  if (ec) throw UserError("control host '" + info_.control_host + "' is not a numeric address");
  control_.listen(at);
}

void Orchestrator::spawn_all() {
  const std::filesystem::path logs = std::filesystem::path(options_.rundir) / "logs";
  // Highest index first: an agent dials only higher ones, which are then already listening, so a
  // large team boots without a storm of refused connections and retries.
  for (std::size_t i = agents_.size(); i-- > 0;) {
    AgentState& a = agents_[i];
    a.outcome.log_path = (logs / (a.outcome.id + ".log")).string();
    a.process.spawn(info_.agents[i].path, a.outcome.log_path, boot_bound_args());
    a.outcome.pid = a.process.pid();
    a.outcome.exit = "running";
  }
}

void Orchestrator::on_link(ControlLink* c) {
  AgentState& a = agents_[*c->agent];
  a.connection = c;  // the port closes the link it replaces
  a.eof = false;
  a.outcome.connected = true;
}

void Orchestrator::on_link_closed(ControlLink* c) {
  AgentState& a = agents_[*c->agent];
  if (a.connection == c) a.eof = true;
}

void Orchestrator::on_agent_message(std::uint16_t agent, const wire::Received& m) {
  AgentState& a = agents_[agent];
  if (const auto* t = std::get_if<wire::Trace>(&m.message)) {
    const bool placed =
        t->event == wire::TraceEvent::kArrive || t->event == wire::TraceEvent::kBoot;
    if (t->agent == agent && placed) a.region = t->region;
    journal_.add(agent, m.header.tick, *t);  // an agent speaks for itself only: checked there
    return;
  }
  const auto* done = std::get_if<wire::TickDone>(&m.message);
  if (done == nullptr) return;
  if (a.restarting) {
    if (done->t == 0 && phase_ == Phase::kRunning) on_restarted(agent);
    return;
  }
  if (phase_ == Phase::kBoot) {
    if (done->t != 0 || a.outcome.booted) return;
    a.outcome.booted = true;
    if (std::all_of(agents_.begin(), agents_.end(),
                    [](const AgentState& s) { return s.outcome.booted; }))
      all_booted();
    return;
  }
  if (phase_ != Phase::kRunning || options_.clock != wire::ClockMode::kLockstep) return;
  if (done->t != tick_ || a.done_current) {
    errors_.push_back(a.outcome.id + " answered tick " + std::to_string(done->t) + " while tick " +
                      std::to_string(tick_) + " was running");
    begin_stop("");
    return;
  }
  if (a.down) return;
  a.done_current = true;
  a.done_tick = done->t;
  for (const auto& pc : done->sent)
    if (pc.peer < next_expected_.size()) next_expected_[pc.peer] += pc.count;
  if (++done_count_ < live_count()) return;
  tick_wall_total_ += seconds_since(tick_sent_) * 1000.0;
  ++ticks_timed_;
  if (tick_ >= ticks_) {
    begin_stop("");
    return;
  }
  send_tick();
}

void Orchestrator::all_booted() {
  boot_seconds_ = seconds_since(started_);
  phase_ = Phase::kRunning;
  wire::Start start;
  start.clock = options_.clock;
  start.seed = options_.seed;
  start.tick_ms = trace_ctx_.tick_ms;
  start.scale_milli = static_cast<std::uint32_t>(std::llround(options_.scale * 1000.0));
  if (start.scale_milli == 0) start.scale_milli = 1;
  if (options_.clock == wire::ClockMode::kRealtime) {
    start.start_time_ms = static_cast<std::uint64_t>(unix_ms() + kRealtimeLeadMs);
    realtime_end_ = Clock::now() + std::chrono::milliseconds(kRealtimeLeadMs) +
                    std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(duration_ / options_.scale));
  }
  start_ = start;
  sim_zero_ = Clock::now() + std::chrono::milliseconds(kRealtimeLeadMs);
  for (AgentState& a : agents_) send(a.connection, 0, start);
  if (options_.clock == wire::ClockMode::kRealtime) {
    if (options_.on_tick) options_.on_tick(0, view());
    return;
  }
  send_tick();
}

void Orchestrator::send_tick() {
  ++tick_;
  expected_ = next_expected_;
  std::fill(next_expected_.begin(), next_expected_.end(), 0);
  apply_failures(tick_, tick_ * trace_ctx_.tick_seconds);
  if (phase_ != Phase::kRunning) return;  // a restart could not be started
  if (restarting_ > 0) {
    // The clock stands still until the restarted agents have booted (on_restarted).
    restart_deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(boot_timeout_));
    return;
  }
  dispatch_tick();
}

void Orchestrator::dispatch_tick() {
  // Every agent has answered the ticks before: their lines are complete.
  journal_.write_before(tick_);
  done_count_ = 0;
  for (AgentState& a : agents_) a.done_current = false;
  if (options_.on_tick) options_.on_tick(tick_, view());
  tick_sent_ = Clock::now();
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    if (agents_[k].down) continue;
    wire::Tick t;
    t.t = tick_;
    t.expected = static_cast<std::uint16_t>(std::min<std::uint32_t>(expected_[k], 0xFFFF));
    send(agents_[k].connection, tick_, t);
  }
}

std::size_t Orchestrator::live_count() const {
  return static_cast<std::size_t>(
      std::count_if(agents_.begin(), agents_.end(), [](const AgentState& a) { return !a.down; }));
}

void Orchestrator::apply_failures(std::uint32_t tick, double sim_seconds) {
  const bool lockstep = options_.clock == wire::ClockMode::kLockstep;
  while (next_failure_ < failure_events_.size() && phase_ == Phase::kRunning) {
    const FailureEvent& e = failure_events_[next_failure_];
    if (lockstep ? e.tick > tick : e.at > sim_seconds) break;
    ++next_failure_;
    inject(e, tick, sim_seconds);
  }
}

void Orchestrator::inject(const FailureEvent& e, std::uint32_t tick, double sim_seconds) {
  const scenario::Failure& f = sc_.failures[e.failure];
  AgentState& a = agents_[e.agent];
  ExecutedFailure& x = executed_[e.failure];
  const bool lockstep = options_.clock == wire::ClockMode::kLockstep;
  // Break / Repair are stamped with the tick they precede; realtime agents act on arrival.
  const std::uint32_t stamp = lockstep ? tick : 0;
  if (!e.repair) {
    x.tick = tick;
    if (f.kind == scenario::FailureKind::kBreak) {
      send(a.connection, stamp, wire::Break{e.agent});
    } else {
      const auto ms = static_cast<std::uint32_t>(std::llround(sim_seconds * 1000.0));
      crash(e.agent, lockstep ? tick : ms, ms);
    }
    return;
  }
  x.repair_tick = tick;
  if (f.kind == scenario::FailureKind::kBreak)
    send(a.connection, stamp, wire::Repair{e.agent});
  else
    restart(e.agent, tick);
}

RegionId Orchestrator::last_region(std::uint16_t agent) const {
  if (agents_[agent].region) return *agents_[agent].region;
  // No trace yet (a realtime crash right after Start): it still stands at its start.
  for (const auto& g : sc_.groups)
    for (const auto& x : g.agents)
      if (x.id == agents_[agent].outcome.id) return x.start;
  return 0;
}

void Orchestrator::crash(std::uint16_t agent, std::uint32_t stamp, std::uint32_t time_ms) {
  AgentState& a = agents_[agent];
  const RegionId region = last_region(agent);
  // Everything it sent before its last TickDone is in: the host read that TickDone after them.
  const ExitStatus st = a.process.kill_and_reap();
  a.ended_at = Clock::now();
  a.outcome.exit = "crashed (injected)";
  a.outcome.exit_code = st.code;
  a.outcome.exit_signal = st.signal;
  if (a.connection != nullptr) control_.close(a.connection);
  a.connection = nullptr;
  a.eof = false;
  a.down = true;
  a.done_current = false;
  a.region = region;
  journal_.add_crash(agent, stamp, region, time_ms);
}

void Orchestrator::restart(std::uint16_t agent, std::uint32_t tick) {
  AgentState& a = agents_[agent];
  std::string dead;
  for (std::size_t k = 0; k < agents_.size(); ++k)
    if (k != agent && agents_[k].down) dead += (dead.empty() ? "" : ",") + std::to_string(k);
  std::vector<std::string> args = {"--restart", "--at", std::to_string(last_region(agent))};
  if (!dead.empty()) {
    args.push_back("--dead");
    args.push_back(dead);
  }
  for (const auto& x : boot_bound_args()) args.push_back(x);
  {
    std::ofstream log(a.outcome.log_path, std::ios::app);
    log << "--- couplet run: restarted before tick " << tick << ":";
    for (const auto& x : args) log << " " << x;
    log << "\n";
  }
  try {
    a.process.spawn(info_.agents[agent].path, a.outcome.log_path, args, /*append=*/true);
  } catch (const UserError& e) {
    begin_stop(std::string("cannot restart agent ") + a.outcome.id + ": " + e.what());
    return;
  }
  a.outcome.pid = a.process.pid();
  a.outcome.exit = "running";
  a.outcome.exit_code = -1;
  a.outcome.exit_signal = 0;
  ++a.outcome.restarts;
  a.ended_at.reset();
  a.eof = false;
  a.down = false;
  a.restarting = true;
  // Messages peers sent it while it was down are lost with the old process.
  expected_[agent] = 0;
  ++restarting_;
}

void Orchestrator::on_restarted(std::uint16_t agent) {
  AgentState& a = agents_[agent];
  a.restarting = false;
  send(a.connection, 0, start_);
  if (restarting_ > 0) --restarting_;
  if (options_.clock == wire::ClockMode::kLockstep && restarting_ == 0) dispatch_tick();
}

void Orchestrator::begin_stop(const std::string& error) {
  if (!error.empty()) errors_.push_back(error);
  if (phase_ == Phase::kStopping || phase_ == Phase::kDone) return;
  phase_ = Phase::kStopping;
  stop_deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options_.stop_grace));
  const std::uint32_t stamp = options_.clock == wire::ClockMode::kLockstep ? tick_ : 0;
  for (AgentState& a : agents_) send(a.connection, stamp, wire::Stop{});
}

RunView Orchestrator::view() const {
  RunView v;
  v.control_port = info_.control_port;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    v.agent_ids.push_back(info_.agents[i].id);
    v.agent_ports.push_back(info_.agents[i].port);
    v.pids.push_back(agents_[i].process.pid());
    v.down.push_back(agents_[i].down);
  }
  return v;
}

void Orchestrator::check_processes() {
  for (AgentState& a : agents_) {
    if (a.ended_at || !a.process.running()) continue;
    const auto st = a.process.poll();
    if (!st) continue;
    a.ended_at = Clock::now();
    a.outcome.exit_code = st->code;
    a.outcome.exit_signal = st->signal;
    const bool clean = phase_ == Phase::kStopping && st->code == 0 && st->signal == 0 &&
                       a.outcome.exit != "killed";
    if (a.outcome.exit != "killed") a.outcome.exit = clean ? "ok" : "crashed";
    if (!clean && phase_ != Phase::kStopping) {
      std::string when = phase_ == Phase::kBoot ? "during boot"
                         : a.restarting ? "while restarting before tick " + std::to_string(tick_)
                                        : "during tick " + std::to_string(tick_);
      const std::string said = last_log_line(a.outcome.log_path);
      begin_stop("agent " + a.outcome.id + " died unexpectedly " + when + " (" + describe(*st) +
                 (said.empty() ? "" : ": " + said) + "); its log: " + a.outcome.log_path);
    } else if (!clean && a.outcome.exit == "crashed") {
      errors_.push_back("agent " + a.outcome.id + " did not stop cleanly (" + describe(*st) +
                        "); its log: " + a.outcome.log_path);
    }
  }
}

void Orchestrator::on_poll() {
  const auto now = Clock::now();
  check_processes();
  if (phase_ == Phase::kBoot && now >= boot_deadline_) {
    std::vector<std::string> never, incomplete;
    for (const AgentState& a : agents_) {
      if (!a.outcome.connected)
        never.push_back(a.outcome.id);
      else if (!a.outcome.booted)
        incomplete.push_back(a.outcome.id);
    }
    std::string msg = "boot timeout after " +
                      std::to_string(static_cast<int>(std::lround(seconds_since(started_)))) +
                      " s:";
    if (!never.empty()) msg += " agents that never connected: " + join_ids(never) + ";";
    if (!incomplete.empty())
      msg += " agents connected but without a complete mesh: " + join_ids(incomplete) + ";";
    msg.pop_back();
    begin_stop(msg);
  }
  if (phase_ == Phase::kRunning && restarting_ > 0 && now >= restart_deadline_) {
    std::vector<std::string> late;
    for (const AgentState& a : agents_)
      if (a.restarting) late.push_back(a.outcome.id);
    begin_stop("restart timeout: " + join_ids(late) + " did not report TickDone(0) within " +
               format_number(boot_timeout_, 1) + " s of its restart before tick " +
               std::to_string(tick_));
  }
  if (phase_ == Phase::kRunning && options_.clock == wire::ClockMode::kLockstep &&
      restarting_ == 0 && seconds_since(tick_sent_) > options_.tick_timeout) {
    std::vector<std::string> silent;
    for (const AgentState& a : agents_)
      if (!a.done_current && !a.down) silent.push_back(a.outcome.id);
    begin_stop("tick " + std::to_string(tick_) + " timed out after " +
               std::to_string(static_cast<int>(options_.tick_timeout)) +
               " s; agents that did not answer: " + join_ids(silent));
  }
  if (phase_ == Phase::kRunning && options_.clock == wire::ClockMode::kRealtime) {
    // Best effort: each failure when the simulated clock has passed its time.
    const double sim =
        std::max(0.0, std::chrono::duration<double>(now - sim_zero_).count()) * options_.scale;
    const auto tick = static_cast<std::uint32_t>(sim / trace_ctx_.tick_seconds);
    const std::size_t before = restarting_;
    // Realtime traces come as the agents step: a tick is written a simulated second after it.
    const auto lag = static_cast<std::uint32_t>(std::ceil(1.0 / trace_ctx_.tick_seconds));
    journal_.write_before(tick > lag ? tick - lag : 0);
    apply_failures(tick, sim);
    if (restarting_ > before)
      restart_deadline_ = now + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(boot_timeout_));
    if (now >= realtime_end_) begin_stop("");
  }
  if (phase_ == Phase::kStopping) {
    if (now >= stop_deadline_)
      for (AgentState& a : agents_)
        if (a.process.running()) {
          a.outcome.exit = "killed";
          const ExitStatus st = a.process.kill_and_reap();
          a.ended_at = now;
          a.outcome.exit_code = st.code;
          a.outcome.exit_signal = st.signal;
          errors_.push_back("agent " + a.outcome.id + " did not exit within " +
                            std::to_string(options_.stop_grace) + " s of Stop; killed");
        }
    const bool all_done = std::all_of(agents_.begin(), agents_.end(), [&](const AgentState& a) {
      if (a.process.running()) return false;
      const bool waited =
          a.ended_at && std::chrono::duration<double>(now - *a.ended_at).count() > kEofGrace;
      return a.connection == nullptr || a.eof || waited;
    });
    if (all_done) {
      phase_ = Phase::kDone;
      control_.stop_accepting();
      io_.stop();
      return;
    }
  }
  if (progress_ && now - last_progress_ >= kProgressPeriod) {
    last_progress_ = now;
    show_progress(false);
  }
  poll_timer_.expires_after(kPollPeriod);
  poll_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec) on_poll();
  });
}

void Orchestrator::show_progress(bool final) {
  if (final) {
    if (progress_shown_) std::fprintf(stderr, "\r\033[K");
    return;
  }
  std::size_t booted = 0;
  for (const AgentState& a : agents_) booted += a.outcome.booted ? 1 : 0;
  char line[160];
  if (phase_ == Phase::kBoot) {
    std::snprintf(line, sizeof line, "couplet run: booting %zu/%zu agents", booted, agents_.size());
  } else if (options_.clock == wire::ClockMode::kLockstep) {
    std::snprintf(line, sizeof line, "couplet run: tick %u/%u (%.0f%%), %zu agents, %.1f s", tick_,
                  ticks_, 100.0 * tick_ / std::max<std::uint32_t>(ticks_, 1), agents_.size(),
                  seconds_since(started_));
  } else {
    const double left =
        std::max(0.0, std::chrono::duration<double>(realtime_end_ - Clock::now()).count());
    std::snprintf(line, sizeof line, "couplet run: realtime x%.3g, %.1f s left, %zu agents",
                  options_.scale, left, agents_.size());
  }
  std::fprintf(stderr, "\r\033[K%s", line);
  std::fflush(stderr);
  progress_shown_ = true;
}

RunResult Orchestrator::run() {
  started_ = Clock::now();
  boot_timeout_ = options_.boot_timeout > 0.0 ? options_.boot_timeout
                                              : 10.0 + 0.1 * static_cast<double>(agents_.size());
  boot_deadline_ = started_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(boot_timeout_));
  open_journal();
  listen();
  signals_.async_wait([this](const boost::system::error_code& ec, int sig) {
    if (!ec) begin_stop(std::string("interrupted by signal ") + std::to_string(sig));
  });
  try {
    spawn_all();
    if (options_.on_spawned) options_.on_spawned(view());
  } catch (const UserError& e) {
    errors_.push_back(e.what());
    begin_stop("");
  }
  on_poll();
  io_.run();
  // Anything still alive (an early exit of io.run) is not left behind.
  for (AgentState& a : agents_)
    if (a.process.running()) {
      a.outcome.exit = "killed";
      const ExitStatus st = a.process.kill_and_reap();
      a.outcome.exit_code = st.code;
      a.outcome.exit_signal = st.signal;
    }
  if (progress_) show_progress(true);
  return finish();
}

void Orchestrator::open_journal() {
  trace::Run header;
  header.scenario = sc_.name;
  header.digest = options_.scenario_digest;
  header.clock = options_.clock == wire::ClockMode::kLockstep ? "lockstep" : "realtime";
  header.ticks = ticks_;
  header.agents = static_cast<std::uint32_t>(agents_.size());
  journal_.open((std::filesystem::path(options_.rundir) / "trace.jsonl").string(),
                std::move(header));
}

// The agents' end-of-run counters, as their stats events brought them, and what they lost.
void Orchestrator::collect_counters(RunResult& r) {
  for (std::uint16_t i = 0; i < agents_.size(); ++i) {
    AgentOutcome& o = agents_[i].outcome;
    o.deliveries = journal_.deliveries(i);
    o.lost = journal_.lost(i);
    for (const auto& [what, n] : o.lost) r.lost[what] += n;
    const AgentCounters& c = journal_.counters(i);
    if (!c.seen) continue;
    o.stats_received = true;
    o.allocations_after_boot = c.allocations_after_boot;
    o.handler_fallbacks = c.handler_fallbacks;
    o.handler_bytes = c.handler_bytes;
    o.steps = c.steps;
    o.step_us_mean =
        c.steps ? static_cast<double>(c.step_micros) / static_cast<double>(c.steps) : 0.0;
    o.step_us_max = c.step_micros_max;
    o.connect_failures = c.connect_failures;
    o.core_errors = c.errors;
    o.dropped = c.dropped;
    for (const auto& [type, n] : c.sent) r.messages[type] += n;
  }
}

RunResult Orchestrator::finish() {
  RunResult r;
  r.clock = options_.clock == wire::ClockMode::kLockstep ? "lockstep" : "realtime";
  r.wall_seconds = seconds_since(started_);
  r.boot_seconds = boot_seconds_;
  r.tick_wall_ms_mean = ticks_timed_ ? tick_wall_total_ / ticks_timed_ : 0.0;
  r.ticks = options_.clock == wire::ClockMode::kLockstep ? (phase_ == Phase::kBoot ? 0 : tick_)
                                                         : journal_.last_tick();
  r.sim_seconds = r.ticks * trace_ctx_.tick_seconds;
  r.booted = std::all_of(agents_.begin(), agents_.end(),
                         [](const AgentState& a) { return a.outcome.booted; });
  for (AgentState& a : agents_) {
    if (!a.outcome.booted && errors_.empty())
      errors_.push_back("agent " + a.outcome.id + " never booted");
  }
  // The stats lines are in once every agent has ended.
  collect_counters(r);
  for (AgentState& a : agents_) {
    if (a.outcome.exit == "ok" && !a.outcome.stats_received)
      errors_.push_back("agent " + a.outcome.id + " stopped without sending its stats");
    r.agents.push_back(a.outcome);
  }
  // An agent left down by an injected crash ended as scheduled.
  const bool all_ok = std::all_of(r.agents.begin(), r.agents.end(), [](const AgentOutcome& o) {
    return o.exit == "ok" || o.exit == "crashed (injected)";
  });
  r.failures = executed_;
  if (options_.clock == wire::ClockMode::kLockstep && tick_ < ticks_ && errors_.empty())
    errors_.push_back("the run ended at tick " + std::to_string(tick_) + " of " +
                      std::to_string(ticks_));
  r.degraded = !r.lost.empty() || std::any_of(r.agents.begin(), r.agents.end(), [](const auto& o) {
    return std::any_of(o.dropped.begin(), o.dropped.end(),
                       [](const auto& d) { return d.second > 0; });
  });
  r.ok = errors_.empty() && all_ok;
  trace::End end;
  end.ticks = r.ticks;
  end.booted = r.booted;
  end.ok = r.ok;
  journal_.close(std::move(end));
  if (!journal_.error().empty()) {
    errors_.push_back(journal_.error());
    r.ok = false;
  }
  r.errors = errors_;
  r.events = journal_.lines();
  r.trace_path = (std::filesystem::path(options_.rundir) / "trace.jsonl").string();
  r.summary_path = (std::filesystem::path(options_.rundir) / "summary.json").string();
  try {
    write_file_atomically(r.summary_path, json_text(summary_json(sc_, r), 2) + "\n");
  } catch (const UserError& e) {
    r.errors.push_back(e.what());
    r.ok = false;
  }
  return r;
}

}  // namespace

nlohmann::json summary_json(const scenario::Scenario& scenario, const RunResult& r) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["ticks"] = r.ticks;
  j["duration"] = r.sim_seconds;
  j["clock"] = r.clock;
  j["ok"] = r.ok;
  j["booted"] = r.booted;
  j["degraded"] = r.degraded;
  j["lost"] = r.lost;
  j["errors"] = r.errors;
  j["agents"] = nlohmann::ordered_json::array();
  for (const auto& a : r.agents) {
    nlohmann::ordered_json o;
    o["id"] = a.id;
    o["group"] = a.group;
    o["deliveries"] = a.deliveries;
    o["exit"] = a.exit;
    o["exit_code"] = a.exit_code;
    if (a.exit_signal != 0) o["signal"] = a.exit_signal;
    o["allocations_after_boot"] =
        a.allocations_after_boot ? nlohmann::ordered_json(*a.allocations_after_boot) : nullptr;
    o["handler_fallbacks"] = a.handler_fallbacks;
    o["steps"] = a.steps;
    o["step_us_mean"] = a.step_us_mean;
    o["step_us_max"] = a.step_us_max;
    o["connect_failures"] = a.connect_failures;
    o["core_errors"] = a.core_errors;
    o["dropped"] = a.dropped;
    o["lost"] = a.lost;
    o["log"] = a.log_path;
    o["restarts"] = a.restarts;
    j["agents"].push_back(o);
  }
  j["failures"] = nlohmann::ordered_json::array();
  for (const auto& f : r.failures) {
    nlohmann::ordered_json o;
    o["agent"] = f.agent;
    o["kind"] = to_string(f.kind);
    o["at"] = f.at;
    o["repair_at"] = f.repair_at ? nlohmann::ordered_json(*f.repair_at) : nullptr;
    o["tick"] = f.tick ? nlohmann::ordered_json(*f.tick) : nullptr;
    o["repair_tick"] = f.repair_tick ? nlohmann::ordered_json(*f.repair_tick) : nullptr;
    j["failures"].push_back(o);
  }
  j["wall_seconds"] = r.wall_seconds;
  j["boot_seconds"] = r.boot_seconds;
  j["tick_wall_ms_mean"] = r.tick_wall_ms_mean;
  j["messages"] = r.messages;
  // A path that is not UTF-8 (the run directory's name) is written with U+FFFD for its bad bytes.
  return nlohmann::json::parse(json_text(j, -1));
}

RunSpan run_span(const scenario::Scenario& scenario, const RunOptions& options) {
  RunSpan span;
  span.tick = scenario.run.tick > 0 ? scenario.run.tick : 0.5;
  span.ticks = 100;
  if (options.ticks) {
    span.ticks = *options.ticks;
  } else if (options.duration) {
    if (!(*options.duration > 0.0)) throw UserError("run: the duration must be positive");
    span.ticks = static_cast<std::uint32_t>(std::ceil(*options.duration / span.tick - 1e-9));
  }
  if (span.ticks == 0) throw UserError("run: the run needs at least one tick");
  return span;
}

RunResult run_deployment(const scenario::Scenario& scenario,
                         const std::vector<image::ModelData>& models,
                         const std::vector<deploy::AgentBinary>& agents,
                         const RunOptions& options) {
  if (options.rundir.empty()) throw UserError("run: no run directory given");
  if (options.clock == wire::ClockMode::kRealtime && !(options.scale > 0.0))
    throw UserError("run: --scale must be positive");
  if (options.ticks && options.duration)
    throw UserError("run: give either a number of ticks or a duration, not both");
  std::error_code fec;
  std::filesystem::create_directories(options.rundir, fec);
  if (fec) throw UserError(options.rundir + ": cannot create the run directory: " + fec.message());
  // An earlier run's results never sit beside this one's (its agents and scenario.json are the
  // caller's, set aside by it before it wrote the new ones).
  (void)set_aside_previous(options.rundir,
                           {"trace.jsonl", "summary.json", "verify.json", "report.html", "logs"});
  std::filesystem::create_directories(std::filesystem::path(options.rundir) / "logs", fec);
  if (fec) throw UserError(options.rundir + ": cannot create the run directory: " + fec.message());

  DeploymentInfo info = read_deployment(agents);
  // The deployment must be the scenario's: same agents, groups by name, a model for each.
  if (info.agents.size() != scenario.agent_count())
    throw UserError("run: the deployment has " + std::to_string(info.agents.size()) +
                    " agents, the scenario " + std::to_string(scenario.agent_count()));
  TraceContext ctx;
  ctx.scenario = &scenario;
  ctx.prop_names = global_prop_names(models);
  ctx.tick_seconds = scenario.run.tick;
  ctx.tick_ms = static_cast<std::uint32_t>(std::lround(info.tick * 1000.0));
  ctx.realtime = options.clock == wire::ClockMode::kRealtime;
  for (const auto& a : info.agents) {
    const auto g = std::find_if(scenario.groups.begin(), scenario.groups.end(),
                                [&](const scenario::Group& x) { return x.name == a.group_name; });
    if (g == scenario.groups.end())
      throw UserError("run: agent " + a.id + " belongs to group '" + a.group_name +
                      "', which the scenario does not have");
    if (std::none_of(g->agents.begin(), g->agents.end(),
                     [&](const scenario::Agent& x) { return x.id == a.id; }))
      throw UserError("run: agent " + a.id + " is not in group '" + a.group_name +
                      "' of the scenario");
    const auto m = std::find_if(models.begin(), models.end(),
                                [&](const image::ModelData& x) { return x.group == a.group_name; });
    if (m == models.end()) throw UserError("run: no model for group '" + a.group_name + "'");
    ctx.agents.push_back({a.id, a.group_name, &*m});
  }

  for (std::size_t g = 0; g < info.groups.size(); ++g) {
    const auto m = std::find_if(models.begin(), models.end(), [&](const image::ModelData& x) {
      return x.group == info.groups[g];
    });
    ctx.groups.push_back({info.groups[g], m == models.end() ? nullptr : &*m});
  }

  const RunSpan span = run_span(scenario, options);
  const std::uint32_t ticks = span.ticks;
  const double duration =
      options.duration && !options.ticks ? *options.duration : ticks * span.tick;
  validate_schedule(scenario, scenario.failures, span);

  if (options.assign_ports) {
    const auto ports = pick_free_ports(info.agents.size() + 1);
    assign_loopback_ports(info, std::vector<std::uint16_t>(ports.begin(), ports.end() - 1),
                          ports.back());
  }
  if (info.control_port == 0) throw UserError("run: the deployment names no host control port");
  Orchestrator o(scenario, std::move(info), std::move(ctx), options, ticks, duration);
  return o.run();
}

}  // namespace couplet::run
