// `couplet bench WHAT`: benchmarks that print medians. Each benchmark registers itself in
// bench.h's registry from its own file (bench_*.cpp), like the commands do.
#include <unistd.h>
#include <iostream>
#include <string>
#include <utility>

#include "host/cli/bench.h"
#include "host/cli/command.h"
#include "host/util/error.h"

namespace couplet::cli {

namespace {
std::vector<Benchmark>& bench_registry() {
  static std::vector<Benchmark> r;
  return r;
}

int run_bench(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: couplet bench WHAT [ARGS] [--help]\n\nRuns a benchmark and prints "
                 "medians over repeated runs.\n\nbenchmarks:\n";
    for (const auto& b : bench_registry()) {
      std::string name = b.name;
      name.resize(std::max<std::size_t>(name.size(), 11), ' ');
      std::cout << "  " << name << b.summary << "\n";
    }
    return args.empty() ? 2 : 0;
  }
  for (const auto& b : bench_registry())
    if (args[0] == b.name) return b.run(Args(args.begin() + 1, args.end()));
  throw UserError("unknown benchmark '" + args[0] + "' (see couplet bench --help)");
}

const bool bench_registered =
    register_command({"bench", "run a benchmark and print medians", &run_bench});
}  // namespace

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), shown_(::isatty(STDERR_FILENO) == 1) {
  if (shown_) std::cerr << "\r" << label_ << ": 0/" << total_ << std::flush;
}

Progress::~Progress() {
  if (shown_) std::cerr << "\r\033[K" << std::flush;
}

void Progress::step() {
  ++done_;
  if (shown_) std::cerr << "\r" << label_ << ": " << done_ << "/" << total_ << std::flush;
}

bool register_benchmark(const Benchmark& b) {
  bench_registry().push_back(b);
  return true;
}

}  // namespace couplet::cli
