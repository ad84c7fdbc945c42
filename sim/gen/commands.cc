#include "sim/gen/commands.h"

namespace navfeat::sim::gen {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::sim::gen
