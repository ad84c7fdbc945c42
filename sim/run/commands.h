// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_SIM_RUN_COMMANDS_H_
#define NAVFEAT_SIM_RUN_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::sim::run {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_COMMANDS_H_
