#include "host/cli/command.h"

#include <iostream>

#include "host/util/error.h"

namespace couplet::cli {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

bool register_command(const Command& command) {
  registry().push_back(command);
  return true;
}

const std::vector<Command>& commands() {
  return registry();
}

std::optional<po::variables_map> parse_args(const std::string& usage, const std::string& about,
                                            po::options_description& options,
                                            const po::positional_options_description& positional,
                                            const Args& args) {
  options.add_options()("help,h", "show this help and exit");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << about << "\n\n" << options << "\n";
      return std::nullopt;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw UserError(std::string(e.what()) + " (usage: " + usage + "; see --help)");
  }
  return vm;
}

}  // namespace couplet::cli
