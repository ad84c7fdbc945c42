// Choosing a detection threshold per class on validation data (`navfeat eval thresholds`):
// the best-F1 point of each class's precision–recall curve, from frames (Experiment One's
// sweep) or from a grid of tracked runs (Experiment Two's counts at each grid threshold),
// and writing the chosen set into a weights file beside the set it does not replace.
//
// The rule is report.h's BestF1Threshold (ties: the higher threshold). A class none of whose
// thresholds gives a true positive keeps 0.5 and is reported as not calibrated.
#ifndef NAVFEAT_INFER_EVAL_CALIBRATE_H_
#define NAVFEAT_INFER_EVAL_CALIBRATE_H_

#include <string>
#include <vector>

#include "infer/eval/experiment.h"
#include "infer/eval/report.h"
#include "nn/weights_file.h"

namespace navfeat::infer::eval {

// "0.3,0.5,0.9" -> {0.3, 0.5, 0.9}. Throws common::Error naming the text and the item: an
// item that is not a probability in [0, 1], an empty item or list.
std::vector<float> ParseThresholdGrid(const std::string& text);

struct ChosenThresholds {
  nn::ClassThresholds thresholds{};
  std::vector<FeatureClass> uncalibrated;  // classes that kept 0.5: no true positive anywhere
};

// Frames: per class, the best-F1 threshold of the 0.01-step sweep of `matches` in [0.05, 0.95].
ChosenThresholds ChooseOnFrames(const ScoredMatches& matches);

// Tracked runs: results[g] was run with grid[g] for every class; per class, the grid value of
// the best F1 of the unexplored counts summed over the runs.
ChosenThresholds ChooseOnGrid(const std::vector<float>& grid,
                              const std::vector<MapExperimentResult>& results);

// Writes `weights` to `out` with `chosen` as its tracked thresholds (tracked true) or its
// frame thresholds (tracked false); the other set, the tensors and the training record are
// kept as `weights` has them. `model` is used when the file records no model kind.
void WriteWithThresholds(const std::string& weights, const std::string& out,
                         const nn::ClassThresholds& chosen, bool tracked,
                         nn::ModelKind model = nn::ModelKind::kUnknown);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_CALIBRATE_H_
