#include "host/report/html.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <sstream>

#include <couplet/version.h>

#include "host/report/gantt_svg.h"
#include "host/report/map_svg.h"
#include "host/report/packed.h"
#include "host/report/replay_script.h"
#include "host/report/style.h"
#include "host/util/text.h"

namespace couplet::report {
namespace {

using Json = nlohmann::json;

constexpr const char* kCss = R"css(
:root { --ink:#1d2330; --muted:#5d6675; --line:#e2e5ea; --card:#fff; --bg:#eef0f3;
  --accent:#1f6fd1; --ok:#1e8a44; --bad:#c62828; }
* { box-sizing: border-box; }
body { margin:0; background:var(--bg); color:var(--ink);
  font:14px/1.45 "DejaVu Sans", "Segoe UI", Helvetica, Arial, sans-serif; }
header { background:#1d2330; color:#fff; padding:16px 24px 14px; display:flex; flex-wrap:wrap;
  align-items:center; gap:10px 24px; }
header h1 { margin:0; font-size:21px; font-weight:700; letter-spacing:.2px; }
header h1 small { font-weight:400; color:#aab3c2; font-size:14px; margin-left:8px; }
header .facts { color:#c9d1dd; font-size:13px; display:flex; flex-wrap:wrap; gap:4px 16px; }
header .facts b { color:#fff; font-weight:600; }
.verdict { margin-left:auto; padding:5px 12px; border-radius:16px; font-weight:700; font-size:13px; }
.verdict.ok { background:#d7f2df; color:#145c2e; }
.verdict.bad { background:#fbd9d9; color:#8e1b1b; }
.desc { max-width:1200px; margin:10px 24px 0; color:var(--muted); font-size:13px; }
main { padding:14px 24px 24px; display:grid; gap:16px;
  grid-template-columns:minmax(0,1fr) 300px; }
.card { background:var(--card); border-radius:10px; box-shadow:0 1px 3px rgba(20,30,50,.12);
  padding:14px 16px; min-width:0; }
.card h2 { margin:0 0 10px; font-size:15px; }
.replay { grid-column:1; }
.side { grid-column:2; grid-row:1 / span 1; font-size:13px; position:relative; min-height:420px; }
.side-inner { position:absolute; inset:14px 16px; overflow:auto; }
.wide { grid-column:1 / span 2; }
.map-wrap { display:flex; justify-content:center; background:#fafbfc; border:1px solid var(--line);
  border-radius:8px; padding:6px; }
.map-wrap svg { width:100%; height:auto; max-height:68vh; display:block; }
.cp-map .paths { opacity:.6; }
.cp-map.hide-paths .paths { display:none; }
.cp-map .links { display:none; }
.cp-map.show-links .links { display:inline; }
.cp-map.show-links .links line { stroke-opacity:.35; }
.controls { display:flex; align-items:center; gap:12px; margin-top:10px; flex-wrap:wrap; }
.controls button { background:var(--accent); color:#fff; border:0; border-radius:6px;
  padding:7px 14px; font:inherit; font-weight:600; cursor:pointer; min-width:92px; }
.controls button:hover { background:#1859aa; }
.controls input[type=range] { flex:1; min-width:220px; accent-color:var(--accent); }
.controls .time { font-variant-numeric:tabular-nums; min-width:150px; font-weight:600; }
.controls label { color:var(--muted); font-size:13px; }
.controls.filters { margin-top:6px; gap:8px 14px; }
.controls .kinds { display:flex; flex-wrap:wrap; gap:4px 10px; }
.legend { display:grid; grid-template-columns:26px 1fr; gap:5px 8px; align-items:center;
  margin-bottom:12px; }
.legend .sw { width:22px; height:12px; border-radius:3px; display:inline-block; }
.legend .line { height:4px; border-radius:2px; }
.legend h3, .side h3 { grid-column:1 / span 2; margin:6px 0 0; font-size:12px; color:var(--muted);
  text-transform:uppercase; letter-spacing:.6px; }
.live { width:100%; border-collapse:collapse; font-size:12.5px; }
.live td { padding:2px 4px; border-bottom:1px solid #f0f1f4; white-space:nowrap; }
.live td.where { color:var(--muted); overflow:hidden; text-overflow:ellipsis; max-width:90px; }
.dot { display:inline-block; width:10px; height:10px; border-radius:50%; vertical-align:-1px; }
.gantt-wrap { overflow-x:auto; border:1px solid var(--line); border-radius:8px; position:relative; }
.gantt-tip { position:absolute; display:none; pointer-events:none; background:#1d2330; color:#fff;
  font-size:12px; padding:4px 8px; border-radius:5px; white-space:pre; z-index:2; }
.gantt-wrap svg { display:block; cursor:crosshair; }
.hint { color:var(--muted); font-size:12.5px; margin:-4px 0 10px; }
table.data { border-collapse:collapse; font-size:13px; margin:4px 0 14px; }
table.data th, table.data td { padding:5px 10px; border-bottom:1px solid var(--line);
  text-align:right; white-space:nowrap; }
table.data th { background:#f6f7f9; font-weight:600; color:#3a4352; }
table.data th:first-child, table.data td:first-child,
table.data td.text, table.data th.text { text-align:left; }
table.data tr.total td { font-weight:700; border-top:2px solid #cfd4db; }
.tables { display:flex; flex-wrap:wrap; gap:8px 32px; align-items:flex-start; }
.ok-text { color:var(--ok); font-weight:700; } .bad-text { color:var(--bad); font-weight:700; }
footer { color:var(--muted); font-size:12px; padding:0 24px 20px; }
@media (max-width:1000px) { main { grid-template-columns:1fr; } .side, .wide, .replay { grid-column:1; grid-row:auto; } }
)css";

std::string td(const std::string& s, bool text = false) {
  return std::string(text ? "<td class=\"text\">" : "<td>") + xml_escape(s) + "</td>";
}
std::string td(std::size_t n) {
  return "<td>" + std::to_string(n) + "</td>";
}
std::string secs(double t) {
  return format_number(t, 1);
}

std::string messages_text(const std::map<std::string, std::size_t>& m) {
  std::vector<std::string> parts;
  for (const auto& [type, n] : m)
    if (n > 0) parts.push_back(type + " " + std::to_string(n));
  return parts.empty() ? "–" : join(parts, ", ");
}

std::string legend_html(const scenario::Scenario& s) {
  std::ostringstream o;
  o << "<div class=\"legend\"><h3>Agent state</h3>";
  for (std::size_t k = 0; k < kStateCount; ++k) {
    const auto st = static_cast<AgentState>(k);
    if (st == AgentState::kNormal) {
      o << "<span class=\"sw\" style=\"background:linear-gradient(90deg";
      for (std::size_t g = 0; g < s.groups.size(); ++g) o << "," << group_color(s, g);
      if (s.groups.size() == 1) o << "," << group_color(s, 0);
      o << ")\"></span><span>normal (the group's colour)</span>";
    } else {
      o << "<span class=\"sw\" style=\"background:" << state_color(s, 0, st) << "\"></span><span>"
        << state_label(st) << "</span>";
    }
  }
  o << "<h3>Links</h3><span class=\"sw line\" style=\"background:" << kLinkColor
    << "\"></span><span>helper has replied, requester engaged</span>"
    << "<span class=\"sw line\" style=\"background:repeating-linear-gradient(90deg," << kLinkColor
    << " 0 5px,transparent 5px 9px)\"></span><span>helper elected, on its way</span>";
  o << "<h3>Groups (tinted partial workspaces)</h3>";
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    o << "<span class=\"sw\" style=\"background:" << group_color(s, g)
      << ";opacity:.55\"></span><span><b>" << xml_escape(s.groups[g].name) << "</b> · "
      << s.groups[g].agents.size() << (s.groups[g].agents.size() == 1 ? " agent" : " agents")
      << "</span>";
  bool belt = false, door = false;
  for (const auto& r : s.workspace.regions)
    for (const auto& l : r.labels) {
      belt = belt || l == "b";
      door = door || l == "d";
    }
  o << "<h3>Map</h3>";
  if (belt)
    o << "<span class=\"sw\" style=\"background:repeating-linear-gradient(90deg,#2f6db5 0 5px,"
         "#8db8ec 5px 6px)\"></span><span>belt (b)</span>";
  if (door) o << "<span class=\"sw\" style=\"background:#c8864a\"></span><span>door (d)</span>";
  o << "<span class=\"sw\" style=\"background:#fff;border:1.5px solid #2b2b2b\"></span>"
       "<span>labelled region</span>";
  if (map_geometry(s.workspace).cells)
    o << "<span class=\"sw\" style=\"background:#3c4048\"></span><span>wall / blocked</span>";
  o << "<span class=\"sw\" style=\"border:2px dashed #888;border-radius:50%;width:14px;"
       "height:14px\"></span><span>start position</span>"
    << "</div>";
  return o.str();
}

std::string live_table(const scenario::Scenario& s, const Timeline& tl) {
  std::ostringstream o;
  o << "<h3>At the current time</h3><table class=\"live\" id=\"cp-live\">";
  for (const auto& a : tl.agents)
    o << "<tr data-agent=\"" << xml_escape(a.id)
      << "\"><td><span class=\"dot\" style=\"background:" << group_color(s, a.group)
      << "\"></span></td><td><b>" << xml_escape(a.id)
      << "</b></td><td class=\"state\">normal</td><td class=\"where\"></td></tr>";
  o << "</table>";
  return o.str();
}

// What the map shows of the run's history: marks, trails and Reply links of the last seconds
// (fading with age) or of the whole run, of the chosen kinds of mark and agents.
std::string filters_html(const scenario::Scenario& s, const Timeline& tl) {
  static constexpr std::pair<const char*, const char*> kSymbols[] = {
      {"break", "✕ break"},     {"crash", "✕ crash"},     {"repair", "◆ repair"},
      {"warning", "◆ warning"}, {"inherit", "◆ inherit"}, {"model", "◆ model"},
      {"return", "◆ return"}};
  std::set<std::string> present;
  for (const auto& a : tl.agents)
    for (const auto& m : a.marks) present.insert(m.kind);
  std::ostringstream o;
  o << "<div class=\"controls filters\"><label>history <select id=\"cp-window\">";
  for (int w : {10, 30, 60, 120, 300, 600})
    o << "<option value=\"" << w << "\"" << (w == 60 ? " selected" : "") << ">last " << w
      << " s</option>";
  o << "</select></label><label><input type=\"checkbox\" id=\"cp-whole-run\"> whole run</label>"
    << "<label>agents <select id=\"cp-agent-filter\"><option value=\"\">all</option>";
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    o << "<option value=\"g:" << g << "\">group " << xml_escape(s.groups[g].name) << "</option>";
  for (std::size_t i = 0; i < tl.agents.size(); ++i)
    o << "<option value=\"a:" << i << "\">" << xml_escape(tl.agents[i].id) << "</option>";
  o << "</select></label><span class=\"kinds\">";
  for (const auto& [kind, label] : kSymbols)
    if (present.count(kind))
      o << "<label style=\"color:" << mark_color(kind) << "\"><input type=\"checkbox\" "
        << "class=\"cp-kind\" data-kind=\"" << kind << "\" checked> " << label << "</label>";
  o << "</span></div>";
  return o.str();
}

std::string when(const std::optional<double>& t) {
  return t ? secs(*t) : "–";
}

// One row per injected failure (verify's failure timeline): what the team did about it and what
// became of the failed agent's task.
std::string failures_html(const verify::Report& v) {
  if (v.failures.empty()) return "";
  std::ostringstream o;
  o << "<table class=\"data\" id=\"cp-failures\"><tr><th class=\"text\">failure</th>"
       "<th>warning (s)</th><th class=\"text\">by</th><th class=\"text\">inherited by</th>"
       "<th>at (s)</th><th>cost</th><th>entered the task (s)</th><th>repaired (s)</th>"
       "<th>return (s)</th><th>inheritor back (s)</th><th>deliveries before</th><th>during</th>"
       "<th>after</th><th>violations</th></tr>";
  for (const auto& f : v.failures) {
    std::vector<std::string> who, at, cost, entered, back;
    for (const auto& x : f.inheritances) {
      who.push_back(x.agent);
      at.push_back(secs(x.t));
      cost.push_back(x.cost ? format_number(*x.cost, 2) : "–");
      entered.push_back(when(x.entered_t));
      back.push_back(when(x.back_t ? x.back_t : x.return_t));
    }
    const auto cell = [](const std::vector<std::string>& parts) {
      return parts.empty() ? std::string("–") : join(parts, ", ");
    };
    o << "<tr data-agent=\"" << xml_escape(f.agent) << "\" data-kind=\"" << xml_escape(f.kind)
      << "\">" << td(f.cause, true) << td(when(f.warning_t)) << td(f.reporter, true)
      << td(who.empty() ? "nobody" : join(who, ", "), true) << td(cell(at)) << td(cell(cost))
      << td(cell(entered)) << td(when(f.repair_t)) << td(when(f.return_t)) << td(cell(back))
      << td(f.before) << td(f.during) << td(f.after) << td(f.violations) << "</tr>";
  }
  o << "</table>";
  return o.str();
}

std::string summary_html(const scenario::Scenario& s, const Timeline& tl, const Summary& sum) {
  const verify::Report& v = sum.verification;
  std::ostringstream o;
  o << "<p>Verification (" << (sum.from_file ? "verify.json" : "computed from the trace") << "): "
    << (v.ok ? "<span class=\"ok-text\">OK</span>" : "<span class=\"bad-text\">VIOLATED</span>")
    << " — " << v.violations.size() << (v.violations.size() == 1 ? " violation" : " violations");
  if (!v.failures.empty() || v.failure_violations > 0)
    o << " (" << v.protocol_violations << " protocol, " << v.failure_violations
      << " attributed to injected failures)";
  o << " over " << secs(v.duration) << " s; helpers still locked at the end: " << v.locked_at_end
    << ".</p>";
  o << "<div class=\"tables\"><table class=\"data\" id=\"cp-summary\"><tr><th class=\"text\">agent"
       "</th><th class=\"text\">group</th><th>deliveries</th><th>waiting (s)</th><th>locked (s)"
       "</th><th>requests</th><th>resent</th><th>answered</th><th>open</th>"
       "<th class=\"text\">messages sent</th>";
  if (!sum.exits.empty()) o << "<th class=\"text\">exit</th>";
  o << "</tr>";
  std::size_t deliveries = 0, sent = 0, resent = 0, answered = 0, open = 0;
  double waiting = 0.0, locked = 0.0;
  for (const auto& a : v.agents) {
    std::string group = a.group;
    o << "<tr data-agent=\"" << xml_escape(a.id) << "\">" << td(a.id, true) << td(group, true)
      << td(a.accepting_visits) << td(secs(a.waiting_time)) << td(secs(a.locked_time))
      << td(a.requests_sent) << td(a.requests_resent) << td(a.requests_answered)
      << td(a.requests_open) << td(messages_text(a.sent), true);
    if (!sum.exits.empty()) {
      auto it = sum.exits.find(a.id);
      o << td(it == sum.exits.end() ? "" : it->second, true);
    }
    o << "</tr>";
    deliveries += a.accepting_visits;
    waiting += a.waiting_time;
    locked += a.locked_time;
    sent += a.requests_sent;
    resent += a.requests_resent;
    answered += a.requests_answered;
    open += a.requests_open;
  }
  o << "<tr class=\"total\">" << td("all", true) << td("", true) << td(deliveries)
    << td(secs(waiting)) << td(secs(locked)) << td(sent) << td(resent) << td(answered) << td(open)
    << td(messages_text(v.messages), true) << (sum.exits.empty() ? "" : "<td></td>") << "</tr>";
  o << "</table>";
  o << failures_html(v);
  o << "<table class=\"data\" id=\"cp-messages\"><tr><th class=\"text\">message</th><th>sent</th>"
       "</tr>";
  std::size_t total = 0;
  for (const auto& [type, n] : v.messages) {
    o << "<tr>" << td(type, true) << td(n) << "</tr>";
    total += n;
  }
  if (v.messages.empty())
    o << "<tr><td class=\"text\" colspan=\"2\">no stats in the trace</td></tr>";
  o << "<tr class=\"total\">" << td("all", true) << td(total) << "</tr></table>";
  std::size_t engagements = 0;
  for (const auto& g : tl.engagements) engagements += g.t_reply != kNever ? 1 : 0;
  o << "<table class=\"data\"><tr><th class=\"text\">collaboration</th><th></th></tr>"
    << "<tr>" << td("helper engagements", true) << td(tl.engagements.size()) << "</tr>"
    << "<tr>" << td("… answered with a Reply", true) << td(engagements) << "</tr>";
  std::size_t marks = 0;
  for (const auto& a : tl.agents)
    for (const auto& m : a.marks)
      if (m.kind == "break" || m.kind == "crash" || m.kind == "repair" || m.kind == "inherit" ||
          m.kind == "return")
        ++marks;
  o << "<tr>" << td("failures, repairs, inheritances, returns", true) << td(marks) << "</tr>";
  if (sum.wall_seconds)
    o << "<tr>" << td("wall time (s)", true) << td(secs(*sum.wall_seconds)) << "</tr>";
  o << "</table></div>";
  o << "<h2>Violations</h2>";
  if (v.violations.empty()) {
    o << "<p>None: every agent's executed run is a run of its true product on the global labels."
         "</p>";
  } else {
    o << "<table class=\"data\" id=\"cp-violations\"><tr><th>t (s)</th><th class=\"text\">agent"
         "</th><th class=\"text\">kind</th><th class=\"text\">transition</th><th class=\"text\">"
         "needs</th><th class=\"text\">held</th><th class=\"text\">cause</th></tr>";
    for (const auto& x : v.violations)
      o << "<tr>" << td(format_number(x.t, 2)) << td(x.agent, true)
        << td(std::string(verify::to_string(x.kind)), true) << td(x.from + " → " + x.to, true)
        << td(x.required, true) << td(x.held, true) << td(x.cause, true) << "</tr>";
    o << "</table>";
  }
  if (!v.notes.empty()) {
    o << "<ul>";
    for (const auto& n : v.notes) o << "<li>" << xml_escape(n) << "</li>";
    o << "</ul>";
  }
  (void)s;
  return o.str();
}

// JSON inside <script>: "</" or "<!--" in a name would end or confuse the element; "<" only
// occurs inside JSON strings, where \u003c means the same.
std::string script_safe(const Json& j) {
  const std::string text = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string report_html(const RunData& run, const Timeline& tl, const Summary& sum) {
  const scenario::Scenario& s = run.scenario;
  const bool ok = sum.verification.ok;
  const double speed_hint = tl.duration / 60.0;
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>couplet report: " << xml_escape(s.name) << "</title>\n<style>" << kCss
    << "</style>\n</head>\n<body>\n";
  o << "<header><h1>" << xml_escape(s.name) << "<small>couplet run report</small></h1>"
    << "<div class=\"facts\"><span><b>" << secs(tl.duration) << " s</b> simulated</span><span><b>"
    << tl.agents.size() << "</b> agents in <b>" << s.groups.size() << "</b> groups</span><span>"
    << "tick <b>" << format_number(s.run.tick, 3) << " s</b></span><span><b>" << run.trace.size()
    << "</b> trace events</span>";
  if (!sum.clock.empty()) o << "<span>clock <b>" << xml_escape(sum.clock) << "</b></span>";
  o << "</div><div class=\"verdict " << (ok ? "ok" : "bad") << "\" id=\"cp-verdict\">"
    << (ok ? (sum.verification.violations.empty()
                  ? std::string("verified: 0 violations")
                  : "verified: 0 protocol violations, " +
                        std::to_string(sum.verification.failure_violations) +
                        " attributed to failures")
           : "violated: " + std::to_string(sum.verification.protocol_violations) +
                 (sum.verification.protocol_violations == 1 ? " violation" : " violations"))
    << "</div></header>\n";
  if (!s.description.empty()) o << "<p class=\"desc\">" << xml_escape(s.description) << "</p>\n";
  o << "<main>\n<section class=\"card replay\"><h2>Workspace, motion paths and replay</h2>"
    << "<div class=\"map-wrap\">";
  MapOptions mo;
  mo.standalone = false;
  mo.timeline = &tl;
  mo.replay = true;
  o << map_svg(s, mo);
  o << "</div><div class=\"controls\"><button id=\"cp-play\" type=\"button\">▶ Play</button>"
    << "<input type=\"range\" id=\"cp-slider\" min=\"0\" max=\"" << num(tl.duration) << "\" step=\""
    << num(tl.tick > 0.0 ? tl.tick : 1.0)
    << "\" value=\"0\" aria-label=\"time\"><span class=\"time\" id=\"cp-time\">t = 0 s</span>"
    << "<label>speed <select id=\"cp-speed\">";
  bool chosen = false;
  for (double sp : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0}) {
    const bool sel = !chosen && (sp >= speed_hint || sp == 200.0);
    chosen = chosen || sel;
    o << "<option value=\"" << num(sp) << "\"" << (sel ? " selected" : "") << ">" << num(sp)
      << "×</option>";
  }
  o << "</select></label><label><input type=\"checkbox\" id=\"cp-show-paths\" checked> paths"
    << "</label><label><input type=\"checkbox\" id=\"cp-show-links\"> Reply links</label></div>"
    << filters_html(s, tl) << "</section>\n";
  o << "<aside class=\"card side\"><div class=\"side-inner\"><h2>Legend</h2>" << legend_html(s)
    << live_table(s, tl) << "</div></aside>\n";
  o << "<section class=\"card wide\"><h2>Agent states over time</h2><p class=\"hint\">One row "
       "per agent. On a replying/locked bar the requester it serves is written at its start, on a "
       "requesting bar the helpers that replied; red ticks tie a helper's Reply to its requester. "
       "✕ failure, △ warning, ✓ repair, ▲ inherits a task, ◆ enters another model, ▼ returns. "
       "Click to move the replay.</p>"
    << "<div class=\"gantt-wrap\" id=\"cp-gantt-wrap\">";
  GanttOptions go;
  go.standalone = false;
  go.replay = true;
  o << gantt_svg(s, tl, go)
    << "<div class=\"gantt-tip\" id=\"cp-gantt-tip\"></div></div></section>\n";
  o << "<section class=\"card wide\"><h2>Summary</h2>" << summary_html(s, tl, sum)
    << "</section>\n</main>\n";
  o << "<footer>couplet " << kVersion << " · run directory " << xml_escape(run.dir)
    << "</footer>\n";
  o << "<script id=\"cp-data\" type=\"application/json\">" << script_safe(replay_data(s, tl))
    << "</script>\n<script>" << replay_script() << "</script>\n</body>\n</html>\n";
  return o.str();
}

}  // namespace couplet::report
