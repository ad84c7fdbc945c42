// `navfeat detect MAP.yaml --weights W --out DIR`: the detector over a whole static map
// (infer/detect.h), its feature map written as features.json (world metres), a labels
// draft (docs/labels.md's format, to correct by hand and train on) and map.png; with
// --labels scored as Experiment Three scores a run (map_score.h: 0.5 m, one-to-one, greedy
// by probability, same class; misses only among the labels some pose saw).
//
// It lives beside the evaluation, not beside `navfeat run` in infer/commands.cc, because
// its score is the evaluation's (infer_eval depends on infer, not the other way round).
// Registered by eval::RegisterCommands before the `eval` group, so `navfeat --help` lists
// it right after `run`.
#ifndef NAVFEAT_INFER_EVAL_DETECT_COMMAND_H_
#define NAVFEAT_INFER_EVAL_DETECT_COMMAND_H_

#include <CLI/CLI.hpp>

namespace navfeat::infer::eval {

void RegisterDetectCommand(CLI::App& app);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_DETECT_COMMAND_H_
