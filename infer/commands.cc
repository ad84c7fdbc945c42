#include "infer/commands.h"

namespace navfeat::infer {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::infer
