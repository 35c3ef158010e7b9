// `couplet bench failover` as a user runs it: short crash runs on the depot, read back from the
// trace, and its usage errors.
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include "tests/support/process.h"

namespace ct = couplet::testing;

namespace {

// The number after `label` on its line of the medians ("2.5 s (4 of 4 runs)" → 2.5).
double median_of(const std::string& out, const std::string& label) {
  const auto at = out.find(label);
  REQUIRE(at != std::string::npos);
  std::istringstream in(out.substr(at + label.size()));
  double v = -1;
  in >> v;
  return v;
}

}  // namespace

TEST_CASE("bench failover crashes each collector and times the inheritance from the trace") {
  const auto r = ct::couplet("bench failover " + std::string(COUPLET_SOURCE_DIR) +
                             "/configs/warehouse.json --at 60 --after 40 --repair-after 20");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("scenario depot: 14 agent processes, 4 runs with one crash each") == 0);
  for (const char* c : {"\nc1 ", "\nc2 ", "\nc3 ", "\nc4 "})
    CHECK(r.out.find(c) != std::string::npos);
  // Detection within 3 s + 1 tick (docs/failures.md), then an election, a move and the task.
  const double warning = median_of(r.out, "crash -> Warning");
  CHECK(warning > 0.0);
  CHECK(warning <= 3.25);
  const double inherit = median_of(r.out, "crash -> inheritance");
  CHECK(inherit >= warning);
  const double entered = median_of(r.out, "crash -> inheritor in the task (`model`)");
  CHECK(entered >= inherit);
  CHECK(r.out.find("(4 of 4 runs)") != std::string::npos);
  CHECK(r.out.find("union build + inheritance plan (wall)") != std::string::npos);
}

TEST_CASE("bench failover refuses bad options with exit code 2") {
  for (const char* bad : {"--at 0", "--at x,60", "--at ''", "--after 0",
                          "--after 30 --repair-after 40", "--repair-after -1"}) {
    CAPTURE(bad);
    const auto r = ct::couplet(std::string("bench failover configs/warehouse.json ") + bad);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("couplet bench") == 0);
  }
}
