// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_TRAIN_COMMANDS_H_
#define NAVFEAT_TRAIN_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::train {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::train

#endif  // NAVFEAT_TRAIN_COMMANDS_H_
