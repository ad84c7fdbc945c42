#include "sim/run/commands.h"

namespace navfeat::sim::run {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::sim::run
