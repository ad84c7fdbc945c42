// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_SLAM_COMMANDS_H_
#define NAVFEAT_SLAM_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::slam {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_COMMANDS_H_
