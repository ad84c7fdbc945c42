// BatchLoader: batches of network inputs and targets from a Dataset, made by background
// threads ahead of the consumer.
//
// Determinism: the order of an epoch is a Fisher–Yates shuffle drawn from
// Rng::ForStream(seed, epoch) (no shuffle: the given order); sample k of the epoch (frame f)
// is augmented with Rng::ForStream(epoch seed, f). Batch b is the same bytes whatever the
// thread count or timing: threads only decide who computes a batch, Next() hands batches
// out in order. A worker's error (e.g. a corrupt shard, naming file and frame) is rethrown
// by Next() for the batch that hit it.
//
// Tensor layouts (row-major): laser and gmap float[batch][size_px][size_px] (frame.h image
// layout, augment.h encoding), targets float[batch][cells][cells][6] (targets.h), target
// weights float[batch][cells][cells].
#ifndef NAVFEAT_DATASET_LOADER_H_
#define NAVFEAT_DATASET_LOADER_H_

#include <array>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "dataset/augment.h"
#include "dataset/manifest.h"
#include "dataset/observability.h"
#include "dataset/shard.h"
#include "dataset/targets.h"

namespace navfeat::dataset {

struct LoaderOptions {
  int batch_size = 60;  // the paper's
  int threads = 2;
  int prefetch_batches = 4;  // batches made ahead of the consumer
  bool shuffle = true;
  bool augment = true;  // false for evaluation: the identity transform
  bool drop_last = false;
  uint64_t seed = 1;
  InputOptions input;
  AugmentOptions augmentation;
  GridOptions grid;
  // Which labels are targets (observability.h): every label in the crop (the paper's), or
  // only those observable in the model's inputs; an unobservable label's cell is then
  // neither positive nor negative (its target_weight is 0).
  ObservedIn observed_in = ObservedIn::kAll;
  ObservabilityOptions observability;
};

struct Batch {
  int size = 0;     // samples in this batch
  int size_px = 0;  // input image side
  std::vector<float> laser;
  std::vector<float> gmap;
  std::vector<float> targets;
  // float[batch][cells][cells]: 1 where the cell's confidence counts in the loss, 0 where it
  // holds only unobservable labels (all 1 with ObservedIn::kAll).
  std::vector<float> target_weight;
  std::vector<size_t> frames;  // global frame index per sample
  std::vector<Similarity> transforms;
  EncodeStats stats;               // summed over the batch
  int unobservable = 0;            // labels in the crop left out as unobservable (cells ignored)
  std::array<int, 3> positives{};  // target cells per class (FeatureClass order)
};

// The frames of `split` (all frames if nullopt), in dataset order.
std::vector<size_t> FramesOfSplit(const Dataset& dataset, std::optional<Split> split);

// The augmentation of frame `frame` in `epoch` (the loader's draw, for tools and tests).
Similarity AugmentationFor(const LoaderOptions& options, uint64_t epoch, size_t frame);

class BatchLoader {
 public:
  BatchLoader(const Dataset& dataset, std::vector<size_t> frames, LoaderOptions options);
  ~BatchLoader();
  BatchLoader(const BatchLoader&) = delete;
  BatchLoader& operator=(const BatchLoader&) = delete;

  // Starts (or restarts) an epoch: stops the workers, reorders, starts prefetching.
  void StartEpoch(uint64_t epoch);
  // The next batch of the epoch in order; nullopt after the last one.
  std::optional<Batch> Next();

  size_t batches_per_epoch() const;
  size_t num_samples() const { return frames_.size(); }

 private:
  void Stop();
  void Work();
  Batch Make(size_t b) const;

  const Dataset& dataset_;
  std::vector<size_t> frames_;
  LoaderOptions options_;

  std::vector<size_t> order_;  // this epoch's frame order
  uint64_t epoch_ = 0;
  bool started_ = false;

  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  size_t next_to_make_ = 0;
  size_t next_to_hand_ = 0;
  struct Slot {
    std::optional<Batch> batch;
    std::exception_ptr error;
  };
  std::map<size_t, Slot> ready_;
  std::vector<std::thread> workers_;
};

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_LOADER_H_
