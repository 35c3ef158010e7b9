// `couplet report RUNDIR [-o report.html] [--svg DIR] [--png]`: the run's HTML report (map with
// motion paths and replay, Gantt chart, summary), and standalone SVG/PNG pictures of it.
#include <filesystem>
#include <iostream>
#include <string>

#include "host/cli/command.h"
#include "host/report/report.h"
#include "host/util/error.h"

namespace couplet::cli {

namespace {

namespace fs = std::filesystem;

int run_report(const Args& args) {
  po::options_description options("options");
  options.add_options()("rundir", po::value<std::string>()->required(),
                        "run directory (written by couplet run -o)")(
      "output,o", po::value<std::string>(), "HTML file to write (default RUNDIR/report.html)")(
      "svg", po::value<std::string>(), "also write map.svg and gantt.svg into DIR")(
      "png",
      "also render the SVG pictures as PNG with rsvg-convert (into --svg DIR, or beside "
      "the report)");
  po::positional_options_description positional;
  positional.add("rundir", 1);
  const auto vm = parse_args(
      "couplet report RUNDIR [-o report.html] [--svg DIR] [--png]",
      "Writes one self-contained HTML file (no network access needed to view it) with the "
      "workspace map and each agent's motion path coloured by state, request-reply links, an "
      "animated replay (the map shows failure marks, trails and Reply links of the last minute, "
      "or of the whole run, filtered by kind and by agent), a Gantt chart of agent states and the "
      "summary with the verification verdict (from RUNDIR/verify.json, else computed from the "
      "trace). Prints the paths written.",
      options, positional, args);
  if (!vm) return kExitOk;
  const std::string rundir = (*vm)["rundir"].as<std::string>();
  const std::string out = vm->count("output") ? (*vm)["output"].as<std::string>()
                                              : (fs::path(rundir) / "report.html").string();
  const bool png = vm->count("png") > 0;
  if (png && report::png_renderer().empty())
    throw UserError(
        "--png: PNG rendering is unavailable: rsvg-convert is not installed (Debian package "
        "librsvg2-bin); --svg DIR alone writes the SVG files");
  report::write_report(rundir, out);
  std::cout << "report: " << out << "\n";
  if (vm->count("svg") || png) {
    fs::path dir =
        vm->count("svg") ? fs::path((*vm)["svg"].as<std::string>()) : fs::path(out).parent_path();
    if (dir.empty()) dir = fs::current_path();
    const auto svgs = report::write_svgs(rundir, dir.string());
    for (const auto& p : svgs) std::cout << "svg: " << p << "\n";
    if (png)
      for (const auto& p : report::render_pngs(svgs)) std::cout << "png: " << p << "\n";
  }
  return kExitOk;
}

const bool report_registered = register_command(
    {"report", "write a run's HTML report (map, paths, replay, Gantt chart, summary)",
     &run_report});

}  // namespace

}  // namespace couplet::cli
