#include "sim/map/commands.h"

namespace navfeat::sim::map {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::sim::map
