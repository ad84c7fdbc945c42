// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_COMMON_MAP_COMMANDS_H_
#define NAVFEAT_COMMON_MAP_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::common::map {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::common::map

#endif  // NAVFEAT_COMMON_MAP_COMMANDS_H_
