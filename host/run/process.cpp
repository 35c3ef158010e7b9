#include "host/run/process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "host/util/error.h"

extern char** environ;

namespace couplet::run {
namespace {

ExitStatus decode(int status) {
  ExitStatus s;
  if (WIFEXITED(status)) s.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) s.signal = WTERMSIG(status);
  return s;
}

}  // namespace

void AgentProcess::spawn(const std::string& path, const std::string& log_path,
                         const std::vector<std::string>& args, bool append) {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(),
                                   O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  // Nothing else of the host's (its listener, other agents' connections) leaks into the agent.
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
  // Own process group, so one kill reaches everything the agent might start, and a terminal's
  // Ctrl-C goes to the host, which then stops the agents in order.
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(path.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, path.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw UserError(path + ": cannot start: " + std::strerror(rc));
  pid_ = pid;
  exit_.reset();
}

std::optional<ExitStatus> AgentProcess::poll() {
  if (exit_ || pid_ <= 0) return exit_;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) exit_ = decode(status);
  if (r < 0 && errno == ECHILD) exit_ = ExitStatus{};
  return exit_;
}

ExitStatus AgentProcess::kill_and_reap() {
  if (exit_ || pid_ <= 0) return exit_.value_or(ExitStatus{});
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  exit_ = r == pid_ ? decode(status) : ExitStatus{};
  return *exit_;
}

std::string describe(const ExitStatus& s) {
  if (s.signal != 0)
    return std::string("killed by signal ") + std::to_string(s.signal) + " (" +
           ::strsignal(s.signal) + ")";
  return "exit code " + std::to_string(s.code);
}

}  // namespace couplet::run
