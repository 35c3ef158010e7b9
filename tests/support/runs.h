// Test helpers for runs of real agent processes: a fresh scratch folder, lockstep options, and a
// trace with what a stranger's visit adds taken out (so an attacked run can equal a clean one).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/run/run.h"

namespace couplet::testing {

// An empty folder /tmp/<prefix>-<pid>-<name>.
inline std::string fresh_dir(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline run::RunOptions lockstep(const std::string& rundir, std::uint32_t ticks) {
  run::RunOptions opt;
  opt.ticks = ticks;
  opt.rundir = rundir;
  opt.quiet = true;
  return opt;
}

// The events without drop reports and the stats' drop counters.
inline std::vector<nlohmann::json> without_drops(const std::vector<nlohmann::json>& events) {
  std::vector<nlohmann::json> out;
  for (auto e : events) {
    if (e["event"] == "dropped") continue;
    if (e["event"] == "stats") e.erase("dropped");
    out.push_back(e);
  }
  return out;
}

}  // namespace couplet::testing
