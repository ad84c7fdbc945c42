// The trainer's checkpoint (DIR/checkpoint.nvck): everything an interrupted training needs
// to continue with the same bytes as an uninterrupted one. Little-endian binary:
//   "NVCK", u32 version (1),
//   u32 length + meta text (UTF-8 "key=value" lines, see below),
//   u32 tensor count, per tensor: u32 length + name, 4 x i32 NCHW shape, float32 data,
//   u32 CRC-32 (zlib's) of every byte before it.
// Tensors: "net/<state name>" (parameters and BN running statistics, Network::StateTensors
// order), "adadelta.v/<param>" and "adadelta.u/<param>" (Adadelta square_avg, acc_delta),
// "best/<state name>" (the weights of the best epoch so far; absent before the first).
// Meta: the setup keys (what must match to resume: architecture, model, data, batch, seed,
// loss weights, optimizer, ...), then epochs_done, best_epoch, best_val_total and one "log="
// line per epoch; doubles are written as C hex floats (%a), so they round-trip exactly.
// Written atomically (temporary file + rename): a crash leaves the previous checkpoint.
#ifndef NAVFEAT_TRAIN_CHECKPOINT_H_
#define NAVFEAT_TRAIN_CHECKPOINT_H_

#include <string>
#include <utility>
#include <vector>

#include "nn/adadelta.h"
#include "nn/network.h"
#include "train/curves.h"

namespace navfeat::train {

inline constexpr uint32_t kCheckpointVersion = 1;

using Setup = std::vector<std::pair<std::string, std::string>>;

struct CheckpointInfo {
  Setup setup;
  int epochs_done = 0;
  int best_epoch = 0;  // 0: none yet
  double best_val_total = 0.0;
  std::vector<EpochRecord> log;
  // Totals over every stretch of the training (optional keys: 0 in older checkpoints).
  int64_t samples = 0;  // training samples seen
  double cpu_s = 0.0;   // CPU time of the training processes (user + system)
};

// `best` holds the best epoch's weights (stored only if info.best_epoch > 0); same
// architecture as `net`.
void SaveCheckpoint(const std::string& path, const CheckpointInfo& info, nn::Network& net,
                    const nn::Adadelta& opt, nn::Network& best);

// Loads a checkpoint into `net`, `opt` and `best` after checking that its setup equals
// `setup` (same keys, same values). Errors name the file and what differs: a setup key
// with both values, a tensor name or shape, truncation, magic, version or checksum.
// Nothing is changed when it throws.
CheckpointInfo LoadCheckpoint(const std::string& path, const Setup& setup, nn::Network& net,
                              nn::Adadelta& opt, nn::Network& best);

}  // namespace navfeat::train

#endif  // NAVFEAT_TRAIN_CHECKPOINT_H_
