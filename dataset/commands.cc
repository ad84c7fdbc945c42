#include "dataset/commands.h"

namespace navfeat::dataset {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::dataset
