// `couplet`: the host CLI. Dispatches to the registered subcommands and turns every error into
// one message and an exit code (0 ok, 1 infeasible or violated, 2 bad input or usage).
#include <algorithm>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "couplet/version.h"
#include "host/cli/command.h"
#include "host/util/error.h"

namespace {

void print_help() {
  std::cout << "couplet " << couplet::kVersion
            << " — decentralized planning and runtime for robot teams under coupled LTL tasks\n\n"
               "usage: couplet COMMAND [ARGS] [--help]\n\ncommands:\n";
  auto cmds = couplet::cli::commands();
  std::sort(cmds.begin(), cmds.end(),
            [](const auto& a, const auto& b) { return std::strcmp(a.name, b.name) < 0; });
  for (const auto& c : cmds) {
    std::string name = c.name;
    name.resize(std::max<std::size_t>(name.size(), 13), ' ');
    std::cout << "  " << name << c.summary << "\n";
  }
  std::cout << "\nexit codes: 0 success, 1 infeasible scenario or violated run, 2 bad input or "
               "usage\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_help();
    return couplet::kExitUsage;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    print_help();
    return couplet::kExitOk;
  }
  if (first == "--version") {
    std::cout << "couplet " << couplet::kVersion << "\n";
    return couplet::kExitOk;
  }
  for (const auto& c : couplet::cli::commands()) {
    if (first != c.name) continue;
    couplet::cli::Args args(argv + 2, argv + argc);
    try {
      return c.run(args);
    } catch (const couplet::UserError& e) {
      std::cerr << "couplet " << c.name << ": " << e.what() << "\n";
      return couplet::kExitUsage;
    } catch (const couplet::Infeasible& e) {
      std::cerr << "couplet " << c.name << ": " << e.what() << "\n";
      return couplet::kExitInfeasible;
    } catch (const nlohmann::json::exception& e) {
      std::cerr << "couplet " << c.name << ": invalid JSON: " << e.what() << "\n";
      return couplet::kExitUsage;
    } catch (const std::bad_alloc&) {
      std::cerr << "couplet " << c.name << ": out of memory\n";
      return couplet::kExitInternal;
    } catch (const std::exception& e) {
      std::cerr << "couplet " << c.name << ": internal error: " << e.what() << "\n";
      return couplet::kExitInternal;
    }
  }
  std::cerr << "couplet: unknown command '" << first << "' (see couplet --help)\n";
  return couplet::kExitUsage;
}
