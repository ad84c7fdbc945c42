#include "infer/eval/commands.h"

namespace navfeat::infer::eval {

void RegisterCommands(CLI::App& /*app*/) {}

}  // namespace navfeat::infer::eval
