// Registry of `couplet bench` benchmarks; each host/cli/bench_*.cpp registers one.
#pragma once

#include "host/cli/command.h"

namespace couplet::cli {

struct Benchmark {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

bool register_benchmark(const Benchmark& benchmark);

}  // namespace couplet::cli
