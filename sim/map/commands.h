// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_SIM_MAP_COMMANDS_H_
#define NAVFEAT_SIM_MAP_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::sim::map {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::sim::map

#endif  // NAVFEAT_SIM_MAP_COMMANDS_H_
