#include "host/verify/report_io.h"

#include <algorithm>
#include <sstream>

#include "host/util/text.h"
#include "host/verify/text.h"

namespace couplet::verify {

using Json = nlohmann::json;

namespace {

Json opt(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

std::optional<double> opt_number(const Json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

ViolationKind kind_of(const Json& v) {
  const std::string name = v.value("kind", "");
  const auto kind = violation_kind(name);
  if (!kind) throw Json::type_error::create(302, "no violation kind \"" + name + "\"", &v);
  return *kind;
}

}  // namespace

Json to_json(const Report& r) {
  Json j;
  j["ok"] = r.ok;
  j["verdict"] = r.verdict;
  j["why"] = r.why;
  j["degraded"] = r.degraded;
  j["losses"] = Json::array();
  for (const auto& l : r.losses)
    j["losses"].push_back({{"agent", l.agent}, {"what", l.what}, {"count", l.count}});
  j["duration"] = r.duration;
  j["bound"] = r.bound;
  j["protocol_violations"] = r.protocol_violations;
  j["failure_violations"] = r.failure_violations;
  j["violations"] = Json::array();
  for (const auto& v : r.violations)
    j["violations"].push_back({{"t", v.t},
                               {"agent", v.agent},
                               {"kind", to_string(v.kind)},
                               {"from", v.from},
                               {"to", v.to},
                               {"required", v.required},
                               {"held", v.held},
                               {"cause", v.cause},
                               {"by_failure", v.by_failure}});
  j["agents"] = Json::array();
  for (const auto& a : r.agents)
    j["agents"].push_back({{"id", a.id},
                           {"group", a.group},
                           {"transitions", a.transitions},
                           {"accepting_visits", a.accepting_visits},
                           {"inherited_visits", a.inherited_visits},
                           {"model_switches", a.model_switches},
                           {"restarts", a.restarts},
                           {"waiting_time", a.waiting_time},
                           {"locked_time", a.locked_time},
                           {"requests_sent", a.requests_sent},
                           {"requests_resent", a.requests_resent},
                           {"requests_answered", a.requests_answered},
                           {"requests_open", a.requests_open},
                           {"sent", a.sent}});
  j["failures"] = Json::array();
  for (const auto& f : r.failures) {
    Json inh = Json::array();
    for (const auto& x : f.inheritances)
      inh.push_back({{"agent", x.agent},
                     {"cost", opt(x.cost)},
                     {"t", x.t},
                     {"entered_t", opt(x.entered_t)},
                     {"return_t", opt(x.return_t)},
                     {"back_t", opt(x.back_t)},
                     {"visits", x.visits}});
    j["failures"].push_back(
        {{"agent", f.agent},
         {"kind", f.kind},
         {"t", f.t},
         {"id", f.id ? Json(*f.id) : Json(nullptr)},
         {"cause", f.cause},
         {"warning_t", opt(f.warning_t)},
         {"reporter", f.reporter},
         {"inheritances", inh},
         {"repair_t", opt(f.repair_t)},
         {"return_t", opt(f.return_t)},
         {"deliveries", {{"before", f.before}, {"during", f.during}, {"after", f.after}}},
         {"violations", f.violations}});
  }
  j["tasks"] = Json::object();
  for (const auto& [owner, t] : r.tasks)
    j["tasks"][owner] = {{"group", t.group}, {"visits", t.visits}, {"by", t.by}};
  j["messages"] = r.messages;
  j["locked_at_end"] = r.locked_at_end;
  if (!r.forged.empty()) j["forged"] = r.forged;  // an honest run's report stays as it was
  j["notes"] = r.notes;
  return j;
}

Report from_json(const Json& j) {
  Report r;
  r.ok = j.value("ok", true);
  r.verdict = j.value("verdict", r.ok ? "ok" : "violated");
  r.why = j.value("why", "");
  r.degraded = j.value("degraded", false);
  for (const auto& l : j.value("losses", Json::array()))
    r.losses.push_back(
        {l.value("agent", ""), l.value("what", ""), l.value("count", std::uint64_t{0})});
  r.duration = j.value("duration", 0.0);
  r.bound = j.value("bound", 0.0);
  for (const auto& v : j.value("violations", Json::array())) {
    Violation x;
    x.t = v.value("t", 0.0);
    x.agent = v.value("agent", "");
    x.kind = kind_of(v);
    x.from = v.value("from", "");
    x.to = v.value("to", "");
    x.required = v.value("required", "");
    x.held = v.value("held", "");
    x.cause = v.value("cause", "");
    x.by_failure = v.value("by_failure", false);
    r.violations.push_back(std::move(x));
  }
  for (const auto& v : r.violations)
    (v.by_failure ? r.failure_violations : r.protocol_violations)++;
  for (const auto& a : j.value("agents", Json::array())) {
    AgentReport x;
    x.id = a.value("id", "");
    x.group = a.value("group", "");
    x.transitions = a.value("transitions", std::size_t{0});
    x.accepting_visits = a.value("accepting_visits", std::size_t{0});
    x.inherited_visits = a.value("inherited_visits", std::size_t{0});
    x.model_switches = a.value("model_switches", std::size_t{0});
    x.restarts = a.value("restarts", std::size_t{0});
    x.waiting_time = a.value("waiting_time", 0.0);
    x.locked_time = a.value("locked_time", 0.0);
    x.requests_sent = a.value("requests_sent", std::size_t{0});
    x.requests_resent = a.value("requests_resent", std::size_t{0});
    x.requests_answered = a.value("requests_answered", std::size_t{0});
    x.requests_open = a.value("requests_open", std::size_t{0});
    x.sent = a.value("sent", std::map<std::string, std::size_t>{});
    r.agents.push_back(std::move(x));
  }
  for (const auto& f : j.value("failures", Json::array())) {
    FailureReport x;
    x.agent = f.value("agent", "");
    x.kind = f.value("kind", "");
    x.t = f.value("t", 0.0);
    if (f.contains("id") && !f["id"].is_null()) x.id = f["id"].get<long long>();
    x.cause = f.value("cause", "");
    x.warning_t = opt_number(f, "warning_t");
    x.reporter = f.value("reporter", "");
    for (const auto& i : f.value("inheritances", Json::array())) {
      Inheritance y;
      y.agent = i.value("agent", "");
      y.cost = opt_number(i, "cost");
      y.t = i.value("t", 0.0);
      y.entered_t = opt_number(i, "entered_t");
      y.return_t = opt_number(i, "return_t");
      y.back_t = opt_number(i, "back_t");
      y.visits = i.value("visits", std::size_t{0});
      x.inheritances.push_back(std::move(y));
    }
    x.repair_t = opt_number(f, "repair_t");
    x.return_t = opt_number(f, "return_t");
    const Json d = f.value("deliveries", Json::object());
    x.before = d.value("before", std::size_t{0});
    x.during = d.value("during", std::size_t{0});
    x.after = d.value("after", std::size_t{0});
    x.violations = f.value("violations", std::size_t{0});
    r.failures.push_back(std::move(x));
  }
  const Json tasks = j.value("tasks", Json::object());
  for (const auto& [owner, t] : tasks.items()) {
    TaskProgress x;
    x.owner = owner;
    x.group = t.value("group", "");
    x.visits = t.value("visits", std::size_t{0});
    x.by = t.value("by", std::map<std::string, std::size_t>{});
    r.tasks[owner] = std::move(x);
  }
  r.messages = j.value("messages", std::map<std::string, std::size_t>{});
  r.locked_at_end = j.value("locked_at_end", std::size_t{0});
  r.forged = j.value("forged", std::map<std::string, std::size_t>{});
  r.notes = j.value("notes", std::vector<std::string>{});
  return r;
}

namespace {

std::string at(const std::optional<double>& t) {
  return t ? "t=" + format_seconds(*t) : "never";
}

std::string failure_block(const FailureReport& f) {
  std::ostringstream o;
  o << "  " << f.cause << "\n";
  o << "    warning:   ";
  if (f.warning_t)
    o << at(f.warning_t) << (f.reporter.empty() ? "" : ", broadcast by " + f.reporter) << "\n";
  else
    o << "none in the trace\n";
  if (f.inheritances.empty()) o << "    inherited: by nobody\n";
  for (const auto& x : f.inheritances) {
    o << "    inherited: by " << x.agent;
    if (x.cost) o << " (cost " << format_number(*x.cost, 2) << ")";
    o << " at " << at(x.t);
    if (x.entered_t)
      o << "; it entered " << f.agent << "'s task at " << at(x.entered_t);
    else
      o << "; it never entered " << f.agent << "'s task";
    o << "\n";
  }
  o << "    repaired:  " << (f.repair_t ? at(f.repair_t) : "not during the run");
  if (f.return_t) o << "; " << f.agent << " announced its return at " << at(f.return_t);
  o << "\n";
  for (const auto& x : f.inheritances) {
    if (!x.return_t && !x.back_t) continue;
    o << "    returned:  " << x.agent << " handed the task back at " << at(x.return_t)
      << ", in its own task again at " << at(x.back_t) << "\n";
  }
  o << "    deliveries of " << f.agent << "'s task: " << f.before << " before, " << f.during
    << " during";
  if (f.repair_t)
    o << ", " << f.after << " after the repair\n";
  else
    o << " (no repair)\n";
  for (const auto& x : f.inheritances)
    o << "    by " << x.agent << " while it held the task: " << x.visits << "\n";
  o << "    violations attributed to it: " << f.violations << "\n";
  return o.str();
}

// "forged messages refused: 7 (from c2 7)": beside the violations, since a refused message is
// the protocol holding, not failing.
std::string forged_line(const std::map<std::string, std::size_t>& by_sender) {
  std::size_t total = 0;
  std::vector<std::string> parts;
  for (const auto& [from, n] : by_sender) {
    total += n;
    parts.push_back(from + " " + std::to_string(n));
  }
  return "forged messages refused: " + std::to_string(total) + " (from " + join(parts, ", ") +
         ")\n";
}

// The verdict as the first line shows it.
std::string verdict_text(const Report& r) {
  if (r.verdict == "partial") return "PARTIAL";
  if (r.verdict == "not_verified") return "NOT VERIFIED";
  return r.ok ? "OK" : "VIOLATED";
}

std::string losses_text(const Report& r) {
  std::vector<std::string> parts;
  for (const auto& l : r.losses)
    parts.push_back(l.agent + " " + l.what + " " + std::to_string(l.count));
  return "losses (the run is degraded): " + join(parts, ", ") + "\n";
}

}  // namespace

std::string to_text(const Report& r) {
  std::ostringstream o;
  o << "verification: " << verdict_text(r) << " (";
  if (!r.why.empty() && r.verdict != "violated") o << r.why << "; ";
  o << r.violations.size() << (r.violations.size() == 1 ? " violation: " : " violations: ")
    << r.protocol_violations << " protocol, " << r.failure_violations
    << " attributed to failures, over " << format_number(r.duration, 1) << " s)\n";
  for (const auto& v : r.violations)
    o << "  t=" << format_number(v.t, 2) << " " << v.agent << " " << v.kind << " " << v.from
      << " -> " << v.to << ": needs " << v.required << ", held " << v.held << " [" << v.cause
      << "]\n";
  if (!r.forged.empty()) o << forged_line(r.forged);
  if (r.degraded) o << losses_text(r);
  if (!r.failures.empty()) {
    o << "failures (bound " << format_number(r.bound, 1) << " s):\n";
    for (const auto& f : r.failures) o << failure_block(f);
    o << "tasks (accepting visits across whoever ran them):\n";
    for (const auto& [owner, t] : r.tasks) {
      o << "  " << owner << " (" << t.group << "): " << t.visits;
      std::vector<std::string> parts;
      for (const auto& [who, n] : t.by) parts.push_back(who + " " + std::to_string(n));
      if (t.by.size() > 1 || (t.by.size() == 1 && t.by.begin()->first != owner))
        o << " = " << join(parts, " + ");
      o << "\n";
    }
  }
  o << "agent        group        accepting  waiting_s  locked_s  "
       "requests(sent/resent/answered/open)\n";
  for (const auto& a : r.agents) {
    std::string id = a.id, group = a.group;
    id.resize(std::max<std::size_t>(id.size(), 12), ' ');
    group.resize(std::max<std::size_t>(group.size(), 12), ' ');
    o << id << " " << group << " " << a.accepting_visits << "\t    "
      << format_number(a.waiting_time, 1) << "\t" << format_number(a.locked_time, 1) << "\t  "
      << a.requests_sent << "/" << a.requests_resent << "/" << a.requests_answered << "/"
      << a.requests_open << "\n";
  }
  if (!r.messages.empty()) {
    o << "messages:";
    for (const auto& [type, n] : r.messages) o << " " << type << "=" << n;
    o << "\n";
  }
  o << "helpers locked at end: " << r.locked_at_end << "\n";
  for (const auto& n : r.notes) o << "note: " << n << "\n";
  return o.str();
}

}  // namespace couplet::verify
