// The subcommand registry of `couplet`: each host/cli/cmd_*.cpp registers one command at static
// initialisation, so adding a command touches no other file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace couplet::cli {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;  // one line for `couplet --help`
  int (*run)(const Args& args);
};

bool register_command(const Command& command);
const std::vector<Command>& commands();

namespace po = boost::program_options;

// Parses a command's arguments. Prints the usage and options and returns nothing when --help is
// given; throws UserError (exit 2) on unknown options or missing values.
std::optional<po::variables_map> parse_args(const std::string& usage, const std::string& about,
                                            po::options_description& options,
                                            const po::positional_options_description& positional,
                                            const Args& args);

}  // namespace couplet::cli
