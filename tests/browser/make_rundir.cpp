// Writes the run directory of a short simulated run, for the browser test of the report:
//   couplet_make_rundir SCENARIO TICKS DIR
// The simulator is the test suite's (tests/support/sim.h, via tests/host/report/rundir.h), so
// this is a test fixture, not a way to run a mission.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "tests/host/report/rundir.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: couplet_make_rundir SCENARIO TICKS DIR\n";
    return 2;
  }
  // The simulator's checks run outside any test case: a failed one ends the program.
  doctest::Context context;
  context.setAsDefaultForAssertsOutOfTestCases();
  context.setAssertHandler([](const doctest::AssertData& d) {
    std::cerr << "couplet_make_rundir: check failed at " << d.m_file << ":" << d.m_line << "\n";
    std::exit(3);
  });
  try {
    const long ticks = std::stol(argv[2]);
    if (ticks <= 0) throw std::invalid_argument("TICKS must be positive");
    const auto run =
        couplet::testing::write_rundir(argv[1], static_cast<std::uint32_t>(ticks), argv[3]);
    std::cout << "rundir: " << argv[3] << " (" << run.events.size() << " events, " << run.duration
              << " s)\n";
  } catch (const std::exception& e) {
    std::cerr << "couplet_make_rundir: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
