#include "host/verify/whole.h"

#include <map>
#include <utility>

#include "host/util/text.h"

namespace couplet::verify {
namespace {

// Why nothing can be verified, or "".
std::string why_not_verified(const std::vector<trace::Event>& events, const trace::End* end) {
  if (end != nullptr && !end->booted) return "not every agent booted";
  if (end != nullptr && end->ticks == 0) return "the run ran no tick";
  for (const auto& e : events)
    if (std::holds_alternative<trace::Boot>(e.body)) return "";
  return "no agent booted in the trace";
}

void sum_losses(const std::vector<trace::Event>& events, Report& report) {
  std::map<std::pair<std::string, std::string>, std::uint64_t> sums;
  for (const auto& e : events) {
    if (const auto* l = std::get_if<trace::Loss>(&e.body))
      sums[{e.agent, wire::to_string(l->what)}] += l->count;
    if (const auto* d = std::get_if<trace::Dropped>(&e.body))
      sums[{e.agent, std::string("dropped ") + wire::to_string(d->reason)}] += d->count;
  }
  for (const auto& [key, n] : sums) {
    if (n == 0) continue;
    report.losses.push_back({key.first, key.second, n});
    report.degraded = true;
  }
}

}  // namespace

void check_whole(const std::vector<trace::Event>& events, Report& report) {
  const trace::Run* run = events.empty() ? nullptr : std::get_if<trace::Run>(&events.front().body);
  const trace::End* end = events.empty() ? nullptr : std::get_if<trace::End>(&events.back().body);
  sum_losses(events, report);
  report.verdict = "ok";
  const std::string not_verified = why_not_verified(events, end);
  if (run != nullptr && end == nullptr) {
    report.verdict = "partial";
    report.why = "the trace ends at t=" + format_seconds(report.duration) +
                 " without its end line: the run stopped before it finished (killed)";
  } else if (!not_verified.empty()) {
    report.verdict = "not_verified";
    report.why = not_verified;
  }
  if (end != nullptr && !end->ok)
    report.notes.push_back(
        "the run itself reported errors (its end line says ok: false; see "
        "summary.json)");
  if (report.protocol_violations > 0) {
    if (!report.why.empty()) report.notes.push_back(report.verdict + ": " + report.why);
    report.verdict = "violated";
  }
  report.ok = report.verdict == "ok";
}

}  // namespace couplet::verify
