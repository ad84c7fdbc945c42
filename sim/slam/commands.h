// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_SIM_SLAM_COMMANDS_H_
#define NAVFEAT_SIM_SLAM_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::sim::slam {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::sim::slam

#endif  // NAVFEAT_SIM_SLAM_COMMANDS_H_
