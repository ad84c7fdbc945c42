#include "dataset/loader.h"

#include <algorithm>

#include "common/error.h"
#include "common/random.h"

namespace navfeat::dataset {

using common::Rng;

std::vector<size_t> FramesOfSplit(const Dataset& dataset, std::optional<Split> split) {
  std::vector<size_t> out;
  for (size_t i = 0; i < dataset.size(); ++i) {
    if (!split || dataset.ReadInfo(i).split == split) out.push_back(i);
  }
  return out;
}

namespace {
uint64_t EpochSeed(uint64_t seed, uint64_t epoch) { return Rng::ForStream(seed, epoch).NextU64(); }
}  // namespace

Similarity AugmentationFor(const LoaderOptions& options, uint64_t epoch, size_t frame) {
  if (!options.augment) return Similarity{};
  // A stream of its own (distinct from the shuffle's) per (epoch, frame).
  Rng rng = Rng::ForStream(EpochSeed(options.seed, epoch) ^ 0xA5A5A5A5A5A5A5A5ull, frame);
  return SampleAugmentation(options.augmentation, rng);
}

BatchLoader::BatchLoader(const Dataset& dataset, std::vector<size_t> frames, LoaderOptions options)
    : dataset_(dataset), frames_(std::move(frames)), options_(options) {
  if (options_.batch_size < 1) throw common::Error("BatchLoader: batch_size must be >= 1");
  if (options_.threads < 1) throw common::Error("BatchLoader: threads must be >= 1");
  options_.prefetch_batches = std::max(options_.prefetch_batches, options_.threads);
}

BatchLoader::~BatchLoader() { Stop(); }

size_t BatchLoader::batches_per_epoch() const {
  const size_t b = options_.batch_size;
  return options_.drop_last ? frames_.size() / b : (frames_.size() + b - 1) / b;
}

void BatchLoader::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  for (std::thread& t : workers_) t.join();
  workers_.clear();
}

void BatchLoader::StartEpoch(uint64_t epoch) {
  Stop();
  epoch_ = epoch;
  order_ = frames_;
  if (options_.shuffle) {
    Rng rng = Rng::ForStream(options_.seed, epoch);
    for (size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[rng.UniformInt(i)]);
  }
  stop_ = false;
  next_to_make_ = next_to_hand_ = 0;
  ready_.clear();
  started_ = true;
  for (int i = 0; i < options_.threads; ++i) workers_.emplace_back([this] { Work(); });
}

void BatchLoader::Work() {
  const size_t total = batches_per_epoch();
  while (true) {
    size_t b;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] {
        return stop_ || next_to_make_ >= total ||
               next_to_make_ < next_to_hand_ + options_.prefetch_batches;
      });
      if (stop_ || next_to_make_ >= total) return;
      b = next_to_make_++;
    }
    Slot slot;
    try {
      slot.batch = Make(b);
    } catch (...) {
      slot.error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      ready_[b] = std::move(slot);
    }
    cv_.notify_all();
  }
}

std::optional<Batch> BatchLoader::Next() {
  if (!started_) throw common::Error("BatchLoader::Next called before StartEpoch");
  std::unique_lock<std::mutex> lock(mu_);
  if (next_to_hand_ >= batches_per_epoch()) return std::nullopt;
  const size_t b = next_to_hand_;
  cv_.wait(lock, [&] { return ready_.count(b) > 0; });
  Slot slot = std::move(ready_[b]);
  ready_.erase(b);
  ++next_to_hand_;
  lock.unlock();
  cv_.notify_all();
  if (slot.error) std::rethrow_exception(slot.error);
  return std::move(slot.batch);
}

Batch BatchLoader::Make(size_t b) const {
  const size_t first = b * options_.batch_size;
  const size_t last = std::min(order_.size(), first + options_.batch_size);
  Batch batch;
  batch.size = static_cast<int>(last - first);
  batch.size_px = options_.input.size_px;
  const size_t px = static_cast<size_t>(batch.size_px) * batch.size_px;
  const size_t cells = options_.grid.size();
  batch.laser.resize(px * batch.size);
  batch.gmap.resize(px * batch.size);
  batch.targets.resize(cells * batch.size);
  const size_t grid_cells = static_cast<size_t>(options_.grid.cells) * options_.grid.cells;
  batch.target_weight.assign(grid_cells * batch.size, 1.0f);
  for (size_t k = first; k < last; ++k) {
    const size_t s = k - first;
    const size_t frame_index = order_[k];
    const Frame frame = dataset_.Read(frame_index);
    const Similarity t = AugmentationFor(options_, epoch_, frame_index);
    RasterizeScan(frame.scan, t, options_.input, batch.laser.data() + s * px);
    ResampleLocalMap(frame.gmap, t, options_.input, batch.gmap.data() + s * px);
    float* laser = batch.laser.data() + s * px;
    float* gmap = batch.gmap.data() + s * px;
    std::vector<FrameFeature> observable = TransformFeatures(frame.features, t), unobservable;
    if (options_.observed_in != ObservedIn::kAll) {
      std::vector<FrameFeature> all = std::move(observable);
      observable.clear();
      int row, col;
      double x, y;
      for (FrameFeature& f : all) {
        const bool in_crop = LocateInGrid(f.position_m, options_.grid, row, col, x, y);
        if (!in_crop ||
            LabelObservable(options_.observed_in, laser, gmap, batch.size_px,
                            options_.input.resolution_m(), f.position_m, options_.observability)) {
          observable.push_back(std::move(f));
        } else {
          unobservable.push_back(std::move(f));
        }
      }
    }
    float* targets = batch.targets.data() + s * cells;
    const EncodeStats st = EncodeTargets(observable, options_.grid, targets);
    for (size_t c = 0; c < grid_cells; ++c) {
      const float* v = targets + c * kTargetChannels;
      if (v[0] > 0.0f) ++batch.positives[v[3] > 0.0f ? 0 : v[4] > 0.0f ? 1 : 2];
    }
    // A cell that holds an unobservable label and no observable one is left out of the loss.
    for (const FrameFeature& f : unobservable) {
      int row, col;
      double x, y;
      LocateInGrid(f.position_m, options_.grid, row, col, x, y);
      const size_t cell = static_cast<size_t>(row) * options_.grid.cells + col;
      if (targets[cell * kTargetChannels] == 0.0f)
        batch.target_weight[s * grid_cells + cell] = 0.0f;
      ++batch.unobservable;
    }
    batch.stats.encoded += st.encoded;
    batch.stats.outside += st.outside;
    batch.stats.collisions += st.collisions;
    batch.frames.push_back(frame_index);
    batch.transforms.push_back(t);
  }
  return batch;
}

}  // namespace navfeat::dataset
