// The trainer (paper, "Implementation details"): Adadelta on the detection loss, random
// initialisation from a seed (or given weights), dataset augmentation for training (none
// for validation), a validation pass after every epoch, and the weights of the epoch with
// the lowest total validation loss kept as DIR/best.nvw; optionally early stopping
// (patience) and a budget in samples.
//
// Inputs follow dataset/loader.h: laser and GMap images [N,1,S,S] (S = the architecture's
// input size over an 8 x 8 m robot-centred crop), targets [N,G,G,6] split into the loss's
// conf / xy / cls tensors (G = the architecture's grid). Model kinds: laser = one branch
// on the laser image, map = one branch on the GMap image, combined = branch 0 laser,
// branch 1 GMap (nn/weights_file.h records the kind in best.nvw).
//
// Output folder DIR: best.nvw, trained.nvw (the same weights, the record with times),
// checkpoint.nvck (train/checkpoint.h, every epoch), log.csv
// and curves.png (train/curves.h). Determinism: the same options give the same best.nvw,
// checkpoint weights and log losses whatever `threads` is, and a resumed training gives
// the same bytes as an uninterrupted one (log.csv's timing columns aside).
#ifndef NAVFEAT_TRAIN_TRAINER_H_
#define NAVFEAT_TRAIN_TRAINER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nn/adadelta.h"
#include "nn/loss.h"
#include "nn/network.h"
#include "nn/weights_file.h"
#include "train/curves.h"

namespace navfeat::train {

struct TrainOptions {
  nn::ModelKind model = nn::ModelKind::kCombined;
  std::string data;      // dataset folder: split train for training, split val for validation
  std::string val_data;  // optional: every frame is validation too
  std::string out;       // output folder
  int epochs = 30;
  int batch = 60;
  uint64_t seed = 1;
  int threads = 2;         // OpenMP threads of the network (results do not depend on it)
  int loader_threads = 1;  // background batch makers (ditto)
  bool resume = false;
  bool tiny = false;                         // NetworkConfig::Tiny instead of Reference
  std::optional<std::array<int, 5>> widths;  // b0, b1, b2, t0, t1
  std::optional<int> input_size;             // input pixels per side (reference 244)
  std::optional<int> head_kernel;            // head convolution size (reference 4)
  std::optional<int> last_stride;            // the last trunk block's stride (reference 2)
  nn::LossWeights alpha;
  int64_t max_steps = 0;  // training batches per epoch at most (0: all)
  nn::AdadeltaOptions adadelta;
  bool keep_epochs = false;  // also write DIR/epoch-NNN.nvw after every epoch
  // Targets: every label in the crop (false, the paper's), or only the labels observable in
  // the model's inputs (dataset/observability.h: laser, GMap, either for Combined); the
  // cells of unobservable labels are then left out of the loss.
  bool observable_targets = false;
  // The confidence term's weight on cells holding a feature (negatives weigh 1); 1 is the
  // paper's plain mean.
  float positive_weight = 1.0f;
  std::string init;  // start from these weights (same architecture and model kind)
  int patience = 0;  // stop after this many epochs without a better validation loss (0: never)
  int64_t max_samples = 0;  // stop once this many training samples are seen in all (0: no cap)
  bool progress = true;     // the progress line on stderr
  // Test hooks: every training batch's inputs before the forward pass, and the network
  // after every optimizer step.
  std::function<void(int epoch, int batch, std::vector<nn::Tensor>& inputs)> on_batch;
  std::function<void(int epoch, int batch, nn::Network& net)> after_step;
};

struct TrainResult {
  std::vector<EpochRecord> log;
  int best_epoch = 0;
  double best_val_total = 0.0;
  int epochs_run = 0;  // epochs trained by this call (0 when a resume found nothing to do)
  // Why training stopped before --epochs: "" (it ran them all), or the patience / sample
  // budget message that was also printed.
  std::string stopped;
  int64_t samples = 0;  // training samples in all (every stretch)
  double cpu_s = 0.0;   // CPU seconds in all (every stretch)
};

// The training record of a weights file (nn/weights_file.h): "key: value" lines: the
// options, the best epoch and the steps at it, samples and steps in all, and (trained.nvw
// only, as they differ between runs) CPU and wall seconds in all.
std::string TrainingRecord(const TrainOptions& options, const nn::NetworkConfig& config,
                           int best_epoch, int64_t best_steps, int64_t samples, int64_t steps,
                           std::optional<double> cpu_s, std::optional<double> wall_s);

// The architecture the options ask for (Reference or Tiny, widths, branches of the model).
nn::NetworkConfig ConfigFor(const TrainOptions& options);

// Checks the options that need no data (alpha sums to 1, positive sizes, ...); throws an
// Error naming the option.
void ValidateOptions(const TrainOptions& options);

// Trains (or resumes) as described above. Throws an Error naming the file and what was
// expected for bad input, and naming the epoch, the batch and its frames when the loss or
// the weights become NaN or infinite (the last good checkpoint is left in place).
TrainResult Train(const TrainOptions& options);

// Paths inside the output folder.
std::string BestPath(const std::string& out);
std::string CheckpointPath(const std::string& out);
// best.nvw with the full training record (CPU and wall time too), written when a call ends.
std::string TrainedPath(const std::string& out);
std::string LogPath(const std::string& out);
std::string CurvesPath(const std::string& out);

}  // namespace navfeat::train

#endif  // NAVFEAT_TRAIN_TRAINER_H_
