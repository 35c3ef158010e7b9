#include "host/report/report.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "host/report/gantt_svg.h"
#include "host/report/html.h"
#include "host/report/map_svg.h"
#include "host/report/run_data.h"
#include "host/report/summary.h"
#include "host/report/timeline.h"
#include "host/util/error.h"

namespace couplet::report {
namespace {

namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) {
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UserError(path + ": cannot be written (no directory " + parent.string() + ")");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw UserError(path + ": cannot be written");
}

// Runs argv without a shell (paths with spaces or quotes stay intact); returns the exit status.
int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void write_report(const std::string& rundir, const std::string& out_html) {
  const RunData run = load_run(rundir);
  const Timeline tl = build_timeline(run.scenario, run.trace);
  const Summary sum = summarize(run);
  write_text(out_html, report_html(run, tl, sum));
}

std::vector<std::string> write_svgs(const std::string& rundir, const std::string& dir) {
  const RunData run = load_run(rundir);
  const Timeline tl = build_timeline(run.scenario, run.trace);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw UserError(dir + ": cannot create the directory");
  MapOptions mo;
  mo.timeline = &tl;
  const std::string map_path = (fs::path(dir) / "map.svg").string();
  const std::string gantt_path = (fs::path(dir) / "gantt.svg").string();
  write_text(map_path, map_svg(run.scenario, mo));
  write_text(gantt_path, gantt_svg(run.scenario, tl, GanttOptions{}));
  return {map_path, gantt_path};
}

void write_scenario_svg(const scenario::Scenario& s, const std::string& out_svg) {
  write_text(out_svg, map_svg(s, MapOptions{}));
}

std::string png_renderer() {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "rsvg-convert";
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::vector<std::string> render_pngs(const std::vector<std::string>& svgs) {
  const std::string tool = png_renderer();
  if (tool.empty())
    throw UserError(
        "--png: PNG rendering is unavailable: rsvg-convert is not installed (Debian package "
        "librsvg2-bin); --svg DIR alone writes the SVG files");
  std::vector<std::string> out;
  for (const auto& svg : svgs) {
    const std::string png = fs::path(svg).replace_extension(".png").string();
    if (run_program({tool, "--background-color=white", "-o", png, svg}) != 0)
      throw UserError(svg + ": rsvg-convert could not render it to " + png);
    out.push_back(png);
  }
  return out;
}

}  // namespace couplet::report
