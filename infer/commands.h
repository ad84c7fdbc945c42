// Registers this module's `navfeat` subcommands.
#ifndef NAVFEAT_INFER_COMMANDS_H_
#define NAVFEAT_INFER_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::infer {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_COMMANDS_H_
