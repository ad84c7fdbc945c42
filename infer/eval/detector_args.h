// Which detector an evaluation runs (`navfeat eval frames / diagnose / thresholds / map`): a
// network from its weights file or the classical baseline with `--set` settings, its
// operating points per class, and the `--detectors NAME=WEIGHTS,...,classical` lists of the
// experiments that share runs.
#ifndef NAVFEAT_INFER_EVAL_DETECTOR_ARGS_H_
#define NAVFEAT_INFER_EVAL_DETECTOR_ARGS_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "infer/detector.h"
#include "nn/weights_file.h"

namespace navfeat::infer::eval {

// The options naming a detector.
struct DetectorArgs {
  // network: the .nvw file; model: the kind of a one-branch file that does not record it.
  std::string weights;
  std::string detector = "network";
  std::string model;
  std::optional<double> threshold;  // unset: the weights file's per-class thresholds, or 0.5
  std::vector<std::string> set;     // classical key=value
};

// The detector at `threshold` for every class (a sweep's floor), or unset: a network at
// its weights file's per-class thresholds, the classical detector at 0.5. Networks run on
// one OpenMP thread: the experiments parallelise over runs instead. Throws common::Error for
// options that do not fit the detector (weights for the classical one, --set for a network,
// a network without weights) and for a bad weights file or setting.
std::unique_ptr<FeatureDetector> MakeDetector(const DetectorArgs& a,
                                              std::optional<float> threshold);

// One entry of --detectors: "classical", or NAME=WEIGHTS (NAME laser / map / combined is
// also the model kind the file must hold).
struct NamedDetector {
  std::string name;
  DetectorArgs args;
};

// The entries in order, each starting from `common` (its threshold and settings). Throws
// common::Error naming the entry: not classical or NAME=WEIGHTS, or a name given twice.
std::vector<NamedDetector> ParseDetectorList(const std::vector<std::string>& list,
                                             const DetectorArgs& common);

// The frame-level operating point per class: --threshold, else the file's frame
// thresholds, else its tracked ones (what a detector made without --threshold uses), else
// 0.5.
nn::ClassThresholds OperatingPoint(const DetectorArgs& a);

// The tracked operating point per class (what the runtime's detector uses): --threshold,
// else the file's tracked thresholds, else 0.5.
nn::ClassThresholds TrackedOperatingPoint(const DetectorArgs& a);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_DETECTOR_ARGS_H_
