#include "train/commands.h"

namespace navfeat::train {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::train
