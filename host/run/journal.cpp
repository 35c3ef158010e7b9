#include "host/run/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "host/run/rundir.h"
#include "host/trace/write.h"
#include "host/util/error.h"

namespace couplet::run {

TraceJournal::TraceJournal(TraceContext context, std::uint32_t bound)
    : converter_(context), ctx_(std::move(context)), bound_(bound) {
  const std::size_t n = ctx_.agents.size();
  deliveries_.assign(n, 0);
  lost_.resize(n);
  tick_of_count_.assign(n, std::numeric_limits<std::uint32_t>::max());
  count_.assign(n, 0);
}

TraceJournal::~TraceJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void TraceJournal::open(const std::string& path, trace::Run header) {
  path_ = path;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UserError(path + ": cannot write the trace: " + std::strerror(errno));
  write_lines({Line{0, 0, 0, trace::Event{0, 0.0, "", std::move(header)}}});
}

void TraceJournal::push(std::uint16_t agent, trace::Event event) {
  last_tick_ = std::max(last_tick_, event.tick);
  const std::uint32_t tick = event.tick;
  pending_.push_back({tick, agent, order_++, std::move(event)});
}

void TraceJournal::lose(std::uint16_t agent, std::uint32_t tick, std::uint32_t time_ms,
                        wire::LossKind what) {
  auto& [count, t] = host_losses_[{tick, agent, what}];
  if (count == 0) t = ctx_.realtime ? time_ms / 1000.0 : tick * ctx_.tick_seconds;
  ++count;
  ++lost_[agent][wire::to_string(what)];
}

void TraceJournal::add(std::uint16_t sender, std::uint32_t stamp, const wire::Trace& t) {
  if (sender >= count_.size()) return;  // the host's agents only
  const std::uint32_t tick = converter_.tick_of(stamp);
  if (t.event == wire::TraceEvent::kStats && t.agent == sender) {
    (void)converter_.convert_event(stamp, t);  // folded into the agent's `stats` line
    return;
  }
  if (tick_of_count_[sender] != tick) {
    tick_of_count_[sender] = tick;
    count_[sender] = 0;
  }
  if (++count_[sender] > bound_) return lose(sender, tick, t.time_ms, wire::LossKind::kHostBound);
  // An agent speaks for itself only, in events of the format.
  auto e = t.agent == sender ? converter_.convert_event(stamp, t) : std::nullopt;
  if (!e) return lose(sender, tick, t.time_ms, wire::LossKind::kHostRefused);
  if (const auto* a = std::get_if<trace::Arrive>(&e->body); a != nullptr && a->accepting)
    ++deliveries_[sender];
  if (const auto* l = std::get_if<trace::Loss>(&e->body))
    lost_[sender][wire::to_string(l->what)] += l->count;
  push(sender, std::move(*e));
}

void TraceJournal::add_crash(std::uint16_t agent, std::uint32_t stamp, RegionId region,
                             std::uint32_t time_ms) {
  push(agent, converter_.crash(stamp, agent, region, time_ms));
}

void TraceJournal::write_before(std::uint32_t tick) {
  std::vector<Line> due;
  std::vector<Line> later;
  for (Line& l : pending_) (l.tick < tick ? due : later).push_back(std::move(l));
  pending_ = std::move(later);
  // The host's loss lines follow the agent's own lines of their tick.
  for (auto it = host_losses_.begin(); it != host_losses_.end() && std::get<0>(it->first) < tick;) {
    const auto& [at, agent, what] = it->first;
    trace::Event e{at, it->second.second, ctx_.agents[agent].id,
                   trace::Loss{what, it->second.first}};
    due.push_back({at, agent, std::numeric_limits<std::uint64_t>::max(), std::move(e)});
    it = host_losses_.erase(it);
  }
  if (!due.empty()) write_lines(std::move(due));
}

void TraceJournal::close(trace::End end) {
  if (fd_ < 0) return;
  for (std::uint16_t i = 0; i < ctx_.agents.size(); ++i)
    if (converter_.counters(i).seen) push(i, converter_.stats(i));
  write_before(std::numeric_limits<std::uint32_t>::max());
  for (const auto& agent : lost_)
    for (const auto& [what, n] : agent) end.lost[what] += n;
  const double t = ctx_.realtime ? last_tick_ * ctx_.tick_seconds : end.ticks * ctx_.tick_seconds;
  const std::uint32_t tick = end.ticks;
  write_lines({Line{tick, 0, 0, trace::Event{tick, t, "", std::move(end)}}});
  if (::fsync(fd_) != 0 && error_.empty())
    error_ = path_ + ": cannot write the trace: " + std::strerror(errno);
  ::close(fd_);
  fd_ = -1;
}

void TraceJournal::write_lines(std::vector<Line> lines) {
  std::stable_sort(lines.begin(), lines.end(), [](const Line& x, const Line& y) {
    if (x.tick != y.tick) return x.tick < y.tick;
    if (x.agent != y.agent) return x.agent < y.agent;
    return x.order < y.order;
  });
  std::string text;
  for (const Line& l : lines) {
    const std::string s = trace::to_line(l.event);
    text += s;
    text += '\n';
    lines_.push_back(nlohmann::json::parse(s));
  }
  write_text(text);
}

void TraceJournal::write_text(const std::string& text) {
  if (fd_ >= 0 && !write_all(fd_, text) && error_.empty())
    error_ = path_ + ": cannot write the trace: " + std::strerror(errno);
}

}  // namespace couplet::run
