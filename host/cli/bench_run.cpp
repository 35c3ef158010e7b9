// `couplet bench run [SCENARIO]`: the depot mission as real processes in lockstep, repeated:
// wall time per tick (and per agent), messages per delivery, and the latency from a Request to
// the requester's arrival in the coupled region; medians over the repetitions.
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "host/build/pipeline.h"
#include "host/cli/bench.h"
#include "host/deploy/deploy.h"
#include "host/run/run.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::cli {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Request (first send) → arrival of the requester in the region the request names.
std::vector<double> request_latencies(const std::vector<nlohmann::json>& events) {
  std::map<std::string, std::pair<double, std::string>> open;  // agent → (sent at, region)
  std::vector<double> out;
  for (const auto& e : events) {
    const std::string ev = e.value("event", "");
    const std::string agent = e.value("agent", "");
    if (ev == "request" && e.value("resend", 0) == 0 && !open.count(agent)) {
      open[agent] = {e.value("t", 0.0), e.value("region", "")};
    } else if (ev == "arrive") {
      auto it = open.find(agent);
      if (it != open.end() && e.value("region", "") == it->second.second) {
        out.push_back(e.value("t", 0.0) - it->second.first);
        open.erase(it);
      }
    }
  }
  return out;
}

int run_bench_run(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario",
                        po::value<std::string>()->default_value("configs/warehouse.json"),
                        "scenario JSON file")("ticks", po::value<int>()->default_value(1200),
                                              "lockstep ticks per run")(
      "repeat", po::value<int>()->default_value(3), "runs");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args("couplet bench run [SCENARIO] [--ticks N] [--repeat K]",
                             "Runs the mission as real agent processes in lockstep K times and "
                             "prints medians: wall time per tick and per agent-tick, messages "
                             "per delivery, Request-to-crossing latency.",
                             options, positional, args);
  if (!vm) return kExitOk;
  const int ticks = (*vm)["ticks"].as<int>(), repeat = (*vm)["repeat"].as<int>();
  if (ticks < 1 || repeat < 1) throw UserError("--ticks and --repeat must be ≥ 1");
  const auto s = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  const auto models = build::build_models(s);
  const auto dir =
      std::filesystem::temp_directory_path() / ("couplet-bench-run-" + std::to_string(::getpid()));
  std::vector<image::ModelData> data;
  for (const auto& g : models.groups) data.push_back(g.data);

  std::vector<double> tick_ms, per_agent_us, per_delivery, latency, boot_s;
  std::size_t deliveries_last = 0, messages_last = 0;
  for (int k = 0; k < repeat; ++k) {
    const auto dep = deploy::deploy_scenario(s, models, (dir / "agents").string(), {});
    run::RunOptions o;
    o.ticks = static_cast<std::uint32_t>(ticks);
    o.rundir = (dir / ("run" + std::to_string(k))).string();
    o.quiet = true;
    const auto r = run::run_deployment(s, data, dep.agents, o);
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
            << "deliveries (requesters' accepting visits, last run): " << deliveries_last << "\n"
            << "peer messages per delivery (median): " << format_number(median(per_delivery), 1)
            << " (" << messages_last << " messages in the last run)\n"
            << "Request → arrival in the coupled region (median): "
            << format_number(median(latency), 2) << " s simulated\n";
  return kExitOk;
}

const bool registered = register_benchmark(
    {"run", "the mission as agent processes: tick wall time, messages, request latency",
     &run_bench_run});

}  // namespace
}  // namespace couplet::cli
