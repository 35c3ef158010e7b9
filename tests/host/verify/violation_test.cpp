// Each violation kind has one spelling: the same in the text report, in verify.json and back.
#include <doctest/doctest.h>

#include "host/verify/verifier.h"

using namespace couplet;
using verify::ViolationKind;

namespace {

struct Spelling {
  ViolationKind kind;
  const char* name;
};

constexpr Spelling kSpellings[] = {
    {ViolationKind::kGuard, "guard"},
    {ViolationKind::kEdge, "edge"},
    {ViolationKind::kStart, "start"},
    {ViolationKind::kUnknownState, "unknown_state"},
    {ViolationKind::kTrace, "trace"},
    {ViolationKind::kBridge, "bridge"},
    {ViolationKind::kTeleport, "teleport"},
    {ViolationKind::kMovedWhileBroken, "moved_while_broken"},
    {ViolationKind::kWaitsForever, "waits_forever"},
    {ViolationKind::kLockedForever, "locked_forever"},
    {ViolationKind::kTaskUnheld, "task_unheld"},
    {ViolationKind::kFailureMissing, "failure_missing"},
};

}  // namespace

TEST_CASE("every violation kind is spelt the same in the text report and in verify.json") {
  for (const auto& [kind, name] : kSpellings) {
    INFO(name);
    CHECK(verify::to_string(kind) == name);
    CHECK(verify::violation_kind(name) == kind);
    verify::Report r;
    r.violations.push_back(verify::Violation::trace(1.0, "c1", "x", "y"));
    r.violations.back().kind = kind;
    const auto j = verify::to_json(r);
    CHECK(j["violations"][0]["kind"] == name);
    CHECK(verify::from_json(j).violations.at(0).kind == kind);
    CHECK(verify::to_text(r).find(std::string(" c1 ") + name + "  -> ") != std::string::npos);
  }
}

TEST_CASE("verify.json with a violation of no known kind does not read back") {
  verify::Report r;
  r.violations.push_back(verify::Violation::trace(1.0, "c1", "x", "y"));
  auto j = verify::to_json(r);
  j["violations"][0]["kind"] = "collision";
  CHECK_FALSE(verify::violation_kind("collision"));
  CHECK_THROWS_AS((void)verify::from_json(j), nlohmann::json::exception);
}
