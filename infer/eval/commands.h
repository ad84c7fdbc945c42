// `navfeat eval ...`: the evaluation that regenerates the paper's experiments.
#ifndef NAVFEAT_INFER_EVAL_COMMANDS_H_
#define NAVFEAT_INFER_EVAL_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace navfeat::infer::eval {

void RegisterCommands(CLI::App& app);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_COMMANDS_H_
