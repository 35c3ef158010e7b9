// `couplet bench run [SCENARIO]`: the depot mission as real processes in lockstep, repeated:
// wall time per tick (and per agent), messages per delivery, and the latency from a Request to
// the requester's arrival in the coupled region; medians over the repetitions.
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "host/build/pipeline.h"
#include "host/cli/bench.h"
#include "host/deploy/deploy.h"
#include "host/run/run.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/measure.h"
#include "host/util/text.h"
#include "host/verify/verifier.h"
#include "shared/core/capacity.h"

namespace couplet::cli {
namespace {

// Request (first send) → the requester's Confirm of it: it has crossed the couple-edge and left
// the coupled region.
std::vector<double> request_latencies(const std::vector<nlohmann::json>& events) {
  std::map<std::pair<std::string, long long>, double> sent;  // (agent, request id) → time
  std::vector<double> out;
  for (const auto& e : events) {
    const std::string ev = e.value("event", "");
    const auto key = std::make_pair(e.value("agent", std::string()), e.value("request", -1LL));
    if (ev == "request" && e.value("resend", 0) == 0 && !sent.count(key)) {
      sent[key] = e.value("t", 0.0);
    } else if (ev == "confirm") {
      auto it = sent.find(key);
      if (it != sent.end()) {
        out.push_back(e.value("t", 0.0) - it->second);
        sent.erase(it);
      }
    }
  }
  return out;
}

// The team scaled to about `n` agents, each group in proportion to its size; the copies start
// where the originals do (agents may share a start region).
scenario::Scenario scaled(scenario::Scenario s, std::size_t n) {
  const std::size_t base = s.agent_count();
  for (auto& g : s.groups) {
    const std::size_t want = std::max<std::size_t>(1, (g.agents.size() * n + base / 2) / base);
    const auto originals = g.agents;
    for (std::size_t k = originals.size(); k < want; ++k) {
      scenario::Agent a = originals[k % originals.size()];
      const std::string copy = std::to_string(k / originals.size() + 1);
      a.id.push_back('_');
      a.id.append(copy);
      g.agents.push_back(a);
    }
    g.agents.resize(want);
  }
  return s;
}

// Resident set size of a process in kB (/proc/PID/status VmRSS), 0 if unreadable.
long rss_kb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      long kb = 0;
      in >> kb;
      return kb;
    }
    std::getline(in, key);
  }
  return 0;
}

int run_bench_run(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario",
                        po::value<std::string>()->default_value("configs/warehouse.json"),
                        "scenario JSON file")("ticks", po::value<int>()->default_value(1200),
                                              "lockstep ticks per run")(
      "repeat", po::value<int>()->default_value(3), "runs")(
      "team", po::value<int>()->default_value(0),
      "scale the team to about N agents, groups in proportion (0: as in the scenario)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm =
      parse_args("couplet bench run [SCENARIO] [--ticks N] [--repeat K]",
                 "Runs the mission as real agent processes in lockstep K times and "
                 "prints medians: wall time per tick and per agent-tick, messages "
                 "per delivery, latency from a Request to the crossing (the requester's Confirm).",
                 options, positional, args);
  if (!vm) return kExitOk;
  const int ticks = (*vm)["ticks"].as<int>(), repeat = (*vm)["repeat"].as<int>();
  if (ticks < 1 || repeat < 1) throw UserError("--ticks and --repeat must be ≥ 1");
  const int team = (*vm)["team"].as<int>();
  if (team < 0 || team > static_cast<int>(kMaxAgents))
    throw UserError("--team must be between 1 and " + std::to_string(kMaxAgents));
  auto loaded = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  const auto s = team > 0 ? scaled(std::move(loaded), static_cast<std::size_t>(team)) : loaded;
  const auto models = build::build_models(s);
  const auto dir =
      std::filesystem::temp_directory_path() / ("couplet-bench-run-" + std::to_string(::getpid()));
  std::vector<image::ModelData> data;
  for (const auto& g : models.groups) data.push_back(g.data);

  std::vector<double> tick_ms, per_agent_us, per_delivery, latency, boot_s, rss_kb_median;
  std::size_t deliveries_last = 0, messages_last = 0, violations_last = 0;
  std::vector<automata::Buchi> nbas;
  for (const auto& g : models.groups) nbas.push_back(g.nba);
  for (int k = 0; k < repeat; ++k) {
    const auto dep = deploy::deploy_scenario(s, models, (dir / "agents").string(), {});
    run::RunOptions o;
    o.ticks = static_cast<std::uint32_t>(ticks);
    o.rundir = (dir / ("run" + std::to_string(k))).string();
    o.quiet = true;
    std::vector<double> rss;
    o.on_tick = [&](std::uint32_t t, const run::RunView& view) {
      if (t != static_cast<std::uint32_t>(ticks) / 2) return;
      for (int pid : view.pids) rss.push_back(static_cast<double>(rss_kb(pid)));
    };
    const auto r = run::run_deployment(s, data, dep.agents, o);
    rss_kb_median.push_back(median(rss));
    if (!r.ok)
      throw Infeasible("bench run: the run failed: " +
                       (r.errors.empty() ? std::string("?") : r.errors.front()));
    std::size_t deliveries = 0, messages = 0;
    for (const auto& a : r.agents)
      if (!models
               .propositions[std::find_if(s.groups.begin(), s.groups.end(),
                                          [&](const auto& g) { return g.name == a.group; }) -
                             s.groups.begin()]
               .remote.empty())
        deliveries += a.deliveries;
    for (const auto& [type, n] : r.messages) messages += n;
    tick_ms.push_back(r.tick_wall_ms_mean);
    per_agent_us.push_back(r.tick_wall_ms_mean * 1e3 / static_cast<double>(r.agents.size()));
    per_delivery.push_back(
        deliveries ? static_cast<double>(messages) / static_cast<double>(deliveries) : 0.0);
    const auto lat = request_latencies(r.events);
    violations_last = verify::verify_trace(s, nbas, r.events).violations.size();
    latency.push_back(median(lat));
    boot_s.push_back(r.boot_seconds);
    deliveries_last = deliveries;
    messages_last = messages;
    std::cerr << "run " << k + 1 << "/" << repeat << ": " << format_number(r.tick_wall_ms_mean, 3)
              << " ms per tick\n";
  }
  std::filesystem::remove_all(dir);
  std::cout << "scenario " << s.name << ": " << s.agent_count() << " agent processes, " << ticks
            << " lockstep ticks of " << format_number(s.run.tick) << " s, " << repeat << " runs\n"
            << "wall time per tick (median):        " << format_number(median(tick_ms), 3)
            << " ms\n"
            << "  per agent:                        " << format_number(median(per_agent_us), 1)
            << " µs\n"
            << "boot (median):                      " << format_number(median(boot_s), 2) << " s\n"
            << "resident memory per agent (median): "
            << format_number(median(rss_kb_median) / 1024.0, 1) << " MiB\n"
            << "deliveries (requesters' accepting visits, last run): " << deliveries_last << "\n"
            << "verification of the last run: " << violations_last << " violations\n"
            << "peer messages per delivery (median): " << format_number(median(per_delivery), 1)
            << " (" << messages_last << " messages in the last run)\n"
            << "Request → crossing done (its Confirm), median: "
            << format_number(median(latency), 2) << " s simulated\n";
  return kExitOk;
}

const bool bench_run_registered = register_benchmark(
    {"run", "the mission as agent processes: tick wall time, messages, request latency",
     &run_bench_run});

}  // namespace
}  // namespace couplet::cli
