#include "sim/slam/commands.h"

namespace navfeat::sim::slam {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::sim::slam
