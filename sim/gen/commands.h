// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_SIM_GEN_COMMANDS_H_
#define NAVFEAT_SIM_GEN_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::sim::gen {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_COMMANDS_H_
