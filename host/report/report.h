// Entry points of `couplet report` (issue 7), also called by `couplet run` at the end of a run
// and by `couplet check --svg`: the HTML report, the standalone SVG pictures and their PNGs.
#pragma once

#include <string>
#include <vector>

#include "host/scenario/scenario.h"

namespace couplet::report {

// Reads RUNDIR (scenario.json, trace.jsonl, verify.json and summary.json when present) and writes
// the self-contained HTML report to `out_html`. UserError (exit 2) for a bad run directory.
void write_report(const std::string& rundir, const std::string& out_html);

// Writes DIR/map.svg (workspace, motion paths, links at each Reply) and DIR/gantt.svg; creates
// DIR when missing. Returns the paths written.
std::vector<std::string> write_svgs(const std::string& rundir, const std::string& dir);

// The workspace before any run (Fig. 1): regions, belts, labels, tints and start positions.
void write_scenario_svg(const scenario::Scenario& scenario, const std::string& out_svg);

// The PNG renderer (rsvg-convert) when installed, else empty.
[[nodiscard]] std::string png_renderer();
// Renders each SVG to a PNG beside it (same name, .png); returns the PNG paths. UserError when
// rsvg-convert is not installed or fails.
std::vector<std::string> render_pngs(const std::vector<std::string>& svgs);

}  // namespace couplet::report
