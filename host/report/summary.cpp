#include "host/report/summary.h"

#include <filesystem>

#include "host/build/pipeline.h"
#include "host/util/error.h"

namespace couplet::report {
namespace {
using Json = nlohmann::json;
}  // namespace

Summary summarize(const RunData& run) {
  namespace fs = std::filesystem;
  Summary out;
  if (run.verify) {
    try {
      out.verification = verify::from_json(*run.verify);
    } catch (const Json::exception& e) {
      throw UserError((fs::path(run.dir) / "verify.json").string() +
                      ": not what couplet verify writes (" + e.what() + ")");
    }
    out.from_file = true;
  } else {
    // The same NBAs the agents' images hold: the build pipeline's translation.
    const build::BuildResult models = build::build_models(run.scenario, false);
    std::vector<automata::Buchi> nbas;
    for (const auto& g : models.groups) nbas.push_back(g.nba);
    out.verification = verify::verify_trace(run.scenario, nbas, run.trace);
  }
  if (run.summary) {
    try {
      const Json& j = *run.summary;
      out.clock = j.value("clock", "");
      if (j.contains("wall_seconds") && j["wall_seconds"].is_number())
        out.wall_seconds = j["wall_seconds"].get<double>();
      if (j.contains("ticks") && j["ticks"].is_number_integer())
        out.ticks = j["ticks"].get<long long>();
      for (const auto& a : j.value("agents", Json::array()))
        if (a.contains("id") && a.contains("exit"))
          out.exits[a.at("id").get<std::string>()] = a.at("exit").get<std::string>();
    } catch (const Json::exception& e) {
      throw UserError((fs::path(run.dir) / "summary.json").string() +
                      ": not what couplet run writes (" + e.what() + ")");
    }
  }
  return out;
}

}  // namespace couplet::report
