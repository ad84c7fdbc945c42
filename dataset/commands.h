// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_DATASET_COMMANDS_H_
#define NAVFEAT_DATASET_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::dataset {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_COMMANDS_H_
