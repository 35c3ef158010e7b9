// Registry of `couplet bench` benchmarks; each host/cli/bench_*.cpp registers one.
#pragma once

#include <cstddef>
#include <string>

#include "host/cli/command.h"

namespace couplet::cli {

struct Benchmark {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

bool register_benchmark(const Benchmark& benchmark);

// How far a benchmark's silent phase has come, on stderr: "LABEL: DONE/TOTAL" rewritten in
// place when stderr is a terminal, nothing otherwise; cleared when it goes out of scope, so
// stdout (the results, which scripts read) is never mixed with it. Benchmarks whose cases take
// seconds print a line per finished case on stderr instead.
class Progress {
 public:
  Progress(std::string label, std::size_t total);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();
  void step();  // one more case done

 private:
  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  bool shown_;
};

}  // namespace couplet::cli
