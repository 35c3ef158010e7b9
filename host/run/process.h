// Agent processes for a run: started with posix_spawn in their own process group, stdin from
// /dev/null, stdout and stderr into a log file; polled without blocking; killed by group.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace couplet::run {

struct ExitStatus {
  int code = -1;   // exit code, or -1 when killed by a signal
  int signal = 0;  // the signal that ended it, or 0
};

class AgentProcess {
 public:
  // Starts `path` with `args` and its output in `log_path` (truncated first unless `append`).
  // Throws UserError when the program cannot be started.
  void spawn(const std::string& path, const std::string& log_path,
             const std::vector<std::string>& args = {}, bool append = false);

  // The exit status once the process has ended (reaped here), nothing while it runs.
  [[nodiscard]] std::optional<ExitStatus> poll();
  // SIGKILL to the whole process group, then reaps it.
  ExitStatus kill_and_reap();

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] bool running() const { return pid_ > 0 && !exit_; }
  [[nodiscard]] const std::optional<ExitStatus>& exit_status() const { return exit_; }

 private:
  pid_t pid_ = -1;
  std::optional<ExitStatus> exit_;
};

[[nodiscard]] std::string describe(const ExitStatus& s);

}  // namespace couplet::run
