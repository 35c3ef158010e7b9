// Test helper: runs a command line through the shell and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace couplet::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `command` with /bin/sh; stdout and stderr are captured separately.
inline ProcessResult run(const std::string& command) {
  char out_tpl[] = "/tmp/couplet-test-out-XXXXXX";
  char err_tpl[] = "/tmp/couplet-test-err-XXXXXX";
  const int out_fd = mkstemp(out_tpl);
  const int err_fd = mkstemp(err_tpl);
  if (out_fd >= 0) close(out_fd);
  if (err_fd >= 0) close(err_fd);
  const std::string full = command + " >" + out_tpl + " 2>" + err_tpl + " </dev/null";
  const int status = std::system(full.c_str());
  ProcessResult r;
  r.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out_tpl);
  r.err = read_file(err_tpl);
  std::remove(out_tpl);
  std::remove(err_tpl);
  return r;
}

// Runs the built `couplet` CLI with the given argument string.
inline ProcessResult couplet(const std::string& args) {
  return run(std::string(COUPLET_CLI) + " " + args);
}

// Writes `text` to a fresh temporary file with the given suffix and returns its path.
inline std::string temp_file(const std::string& text, const std::string& suffix = ".json") {
  static int counter = 0;
  const std::string path =
      "/tmp/couplet-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + suffix;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace couplet::testing
