#include <doctest/doctest.h>

#include <signal.h>

#include <filesystem>

#include "host/run/run.h"
#include "host/verify/verifier.h"
#include "tests/support/door.h"
#include "tests/support/process.h"

using namespace couplet;

namespace {

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("couplet-run-test-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("a lockstep run of the door deployment boots every agent and verifies") {
  const std::string dir = fresh_dir("lockstep");
  auto dep = testing::make_door_deployment(dir + "/agents");
  run::RunOptions opt;
  opt.ticks = 60;
  opt.rundir = dir + "/run";
  opt.quiet = true;
  const auto r = run::run_deployment(dep.scenario, dep.models, dep.binaries, opt);
  for (const auto& e : r.errors) MESSAGE(e);
  CHECK(r.ok);
  CHECK(r.ticks == 60);
  const auto report = verify::verify_trace(dep.scenario, dep.nbas, r.events);
  MESSAGE(verify::to_text(report));
  CHECK(report.ok);
}
