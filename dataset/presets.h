// Generation presets (`navfeat dataset generate --preset NAME`) and the validation maps.
//
// The shipped maps (maps/, labels/) have train and test parts only, as the paper's eight
// maps had; validation frames come from separate generated buildings whose seeds are not
// those of the shipped maps (`*-val` presets), a dataset of their own that the trainer
// takes as --val-data. Presets:
//   demo      every shipped map, 1 run, the first 20 frames of each: seconds, for tests
//             and the demo (train and test frames);
//   demo-val  1 small validation building (36 x 30 m), 1 run, 20 frames;
//   paper     every shipped map, kPaperRuns full runs (door variants): at least the
//             paper's 33,316 train and 15,610 test labels (docs/dataset.md has the figures
//             the run count was computed from);
//   paper-val kPaperValMaps validation buildings (50 x 40 m), 1 full run each: at least
//             the paper's 6,663 validation labels.
// Paths in presets are relative to the working directory (the repository root).
#ifndef NAVFEAT_DATASET_PRESETS_H_
#define NAVFEAT_DATASET_PRESETS_H_

#include <string>
#include <vector>

#include "dataset/generate.h"

namespace navfeat::dataset {

// From measured labels (network view, seed 1; docs/dataset.md): one full run of every shipped
// map gives 8,636 train and 4,370 test labels, so 5 runs reach 33,316 / 15,610 with a 10 %
// margin; validation buildings 1000..1003, one full run each, give 8,208 >= 6,663.
inline constexpr int kPaperRuns = 5;
inline constexpr int kPaperValMaps = 4;

// "demo", "demo-val", "paper", "paper-val".
std::vector<std::string> PresetNames();
// The options of a preset (out_dir and seed left as in `base`); throws on an unknown name.
GenerateOptions PresetOptions(const std::string& name, const GenerateOptions& base);

// "50x40" -> {50, 40}; throws naming the text otherwise.
std::pair<double, double> ParseSize(const std::string& text);

// Writes the validation maps of `options` (val_maps buildings, seeds val_map_seed + k,
// named val_<seed>) into <out_dir>/val-maps/{maps,labels}, every one split val as a whole.
// Same options => same bytes. Returns the labels folder.
std::string WriteValidationMaps(const GenerateOptions& options);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_PRESETS_H_
