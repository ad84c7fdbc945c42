#include "train/trainer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "dataset/loader.h"
#include "dataset/manifest.h"
#include "dataset/synthetic.h"
#include "nn/inference.h"
#include "train/checkpoint.h"

namespace navfeat::train {
namespace {

namespace fs = std::filesystem;
using common::ReadFile;

std::string Dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("navfeat_trainer_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p.string();
}

// A synthetic dataset (dataset/synthetic.h) of `worlds` corridor worlds: splits from the
// worlds' regions (train, val, test along the corridor). `edit` may change each frame.
std::string MakeData(const std::string& name, int worlds,
                     const std::function<void(dataset::Frame&)>& edit = {}) {
  const std::string dir = Dir(name);
  std::vector<dataset::ShardInfo> shards;
  for (int w = 0; w < worlds; ++w) {
    common::Rng rng = common::Rng::ForStream(42, w);
    const dataset::SyntheticWorld world = dataset::MakeCorridorWorld(rng, 24.0, 0.8);
    std::vector<dataset::Frame> frames;
    for (const Eigen::Vector3d& pose : world.trajectory) {
      frames.push_back(dataset::MakeSyntheticFrame(world, pose));
      if (edit) edit(frames.back());
    }
    const std::string file = "w" + std::to_string(w) + ".nvfd";
    dataset::WriteShard(dir + "/" + file, frames);
    shards.push_back({file, frames.size()});
  }
  dataset::WriteManifest(dir, shards);
  return dir;
}

const std::string& Data() {
  static const std::string dir = MakeData("data", 2);
  return dir;
}

TrainOptions Tiny(const std::string& out, int epochs) {
  TrainOptions o;
  o.model = nn::ModelKind::kCombined;
  o.data = Data();
  o.out = Dir(out);
  o.epochs = epochs;
  o.batch = 12;
  o.tiny = true;
  o.threads = 1;
  o.seed = 7;
  o.max_steps = 6;
  o.keep_epochs = true;
  o.progress = false;
  return o;
}

std::string ErrorOf(const TrainOptions& o) {
  try {
    Train(o);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool Has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// log.csv without the three timing columns (samples_per_s, epoch_s, wall_s).
std::string LossColumns(const std::string& csv) {
  std::string out, line;
  std::istringstream in(csv);
  while (std::getline(in, line)) {
    for (int k = 0; k < 3; ++k) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

// Every state tensor of a weights file, as bytes (the training record aside).
std::string StateBytes(const std::string& path) {
  nn::Network net(nn::ReadWeightsConfig(path));
  nn::LoadWeights(path, net);
  std::string out;
  for (const auto& [name, t] : net.StateTensors())
    out.append(reinterpret_cast<const char*>(t->data()), 4 * t->size());
  return out;
}

char EpochName[32];
std::string EpochFile(const std::string& out, int e) {
  std::snprintf(EpochName, sizeof EpochName, "/epoch-%03d.nvw", e);
  return out + EpochName;
}

// The smoke test of issue #7 §3: the tiny model on a tiny synthetic dataset, 10 epochs of
// 6 batches of 12 (about 20 s on one loaded core).
TEST(Trainer, SmokeLossFallsBestIsLowestValAndRuntimeReproducesIt) {
  TrainOptions o = Tiny("smoke", 10);
  const TrainResult r = Train(o);
  const std::vector<EpochRecord> log = ParseLogCsv(ReadFile(LogPath(o.out)), LogPath(o.out));
  ASSERT_EQ(log.size(), 10u);
  EXPECT_EQ(log.back().steps, 60);
  // The training loss falls by at least a factor 1.5 from the first to the last epoch
  // (1.10 -> 0.64 when written).
  EXPECT_LT(log.back().train.total, log.front().train.total / 1.5)
      << log.front().train.total << " -> " << log.back().train.total;
  // best.nvw is the epoch with the lowest validation loss of log.csv.
  const int best = BestEpoch(log);
  EXPECT_EQ(r.best_epoch, best);
  EXPECT_EQ(StateBytes(BestPath(o.out)), StateBytes(EpochFile(o.out, best)));
  EXPECT_TRUE(
      Has(nn::ReadWeightsRecord(BestPath(o.out)), "best_epoch: " + std::to_string(best) + "\n"));
  for (const EpochRecord& e : log) EXPECT_GE(e.val.total, log[best - 1].val.total);

  // The runtime code (nn/inference.h, BN folded) on best.nvw against the trainer's
  // eval-mode forward pass of the same weights on validation inputs.
  EXPECT_EQ(nn::ReadWeightsModel(BestPath(o.out)), nn::ModelKind::kCombined);
  nn::Network net(nn::ReadWeightsConfig(BestPath(o.out)));
  nn::LoadWeights(BestPath(o.out), net);
  const dataset::Dataset data(o.data);
  dataset::LoaderOptions lo;
  lo.batch_size = 8;
  lo.augment = lo.shuffle = false;
  lo.input.size_px = 40;
  lo.grid.cells = 2;
  dataset::BatchLoader loader(data, dataset::FramesOfSplit(data, dataset::Split::kVal), lo);
  loader.StartEpoch(0);
  const dataset::Batch b = *loader.Next();
  nn::Tensor laser(8, 1, 40, 40), gmap(8, 1, 40, 40);
  std::copy(b.laser.begin(), b.laser.end(), laser.data());
  std::copy(b.gmap.begin(), b.gmap.end(), gmap.data());
  nn::Tape t;
  const nn::Var y = net.Forward(t, {t.InputRef(laser), t.InputRef(gmap)}, false);
  nn::InferenceEngine engine(net, 8);
  const nn::Tensor& z = engine.Run({&laser, &gmap});
  ASSERT_EQ(z.shape(), t.value(y).shape());
  double max_diff = 0.0;
  for (int64_t i = 0; i < z.size(); ++i)
    max_diff = std::max(max_diff, std::abs(double{z[i]} - t.value(y)[i]));
  std::printf("engine vs eval forward: max |diff| %.3g over %lld outputs\n", max_diff,
              static_cast<long long>(z.size()));
  // Folding BN into the convolutions reorders float operations: 5e-5 absolute on outputs
  // of order 1 (4e-6 when written).
  EXPECT_LT(max_diff, 5e-5);
  EXPECT_TRUE(fs::exists(CurvesPath(o.out)));
}

TEST(Trainer, ResumeGivesTheBytesOfAnUninterruptedRun) {
  TrainOptions whole = Tiny("whole", 4);
  Train(whole);
  TrainOptions part = Tiny("part", 2);
  EXPECT_EQ(Train(part).epochs_run, 2);
  part.epochs = 4;
  part.resume = true;
  EXPECT_EQ(Train(part).epochs_run, 2);
  EXPECT_EQ(ReadFile(BestPath(part.out)), ReadFile(BestPath(whole.out)));
  EXPECT_EQ(ReadFile(EpochFile(part.out, 4)), ReadFile(EpochFile(whole.out, 4)));
  EXPECT_EQ(LossColumns(ReadFile(LogPath(part.out))), LossColumns(ReadFile(LogPath(whole.out))));
  EXPECT_EQ(ReadFile(CurvesPath(part.out)), ReadFile(CurvesPath(whole.out)));
  // Nothing left to do: the outputs stay.
  EXPECT_EQ(Train(part).epochs_run, 0);
  EXPECT_EQ(ReadFile(BestPath(part.out)), ReadFile(BestPath(whole.out)));
}

TEST(Trainer, ThreadCountDoesNotChangeTheBytes) {
  TrainOptions one = Tiny("t1", 2), two = Tiny("t2", 2);
  two.threads = 2;
  two.loader_threads = 2;
  Train(one);
  Train(two);
  EXPECT_EQ(ReadFile(BestPath(one.out)), ReadFile(BestPath(two.out)));
  EXPECT_EQ(ReadFile(EpochFile(one.out, 2)), ReadFile(EpochFile(two.out, 2)));
  EXPECT_EQ(LossColumns(ReadFile(LogPath(one.out))), LossColumns(ReadFile(LogPath(two.out))));
}

// A NaN input pixel: its batch's statistics poison every channel; the ReLUs turn NaN
// into 0, so the loss may stay finite but the gradients and then the weights do not.
TEST(Trainer, PoisonedInputStopsNamingTheBatchAndKeepsTheCheckpoint) {
  TrainOptions o = Tiny("nan", 3);
  o.on_batch = [](int epoch, int batch, std::vector<nn::Tensor>& in) {
    if (epoch == 2 && batch == 3) in[1][5] = std::nanf("");
  };
  const std::string e = ErrorOf(o);
  EXPECT_TRUE(Has(e, "training stopped at epoch 2, batch 3 (frames ")) << e;
  EXPECT_TRUE(Has(e, "non-finite loss total ") || Has(e, "non-finite weights in ")) << e;
  EXPECT_TRUE(Has(e, "checkpoint.nvck (epoch 1) is kept")) << e;
  // The checkpoint holds epoch 1: a resume to 1 epoch finds nothing to do.
  o.on_batch = nullptr;
  o.resume = true;
  o.epochs = 1;
  EXPECT_EQ(Train(o).epochs_run, 0);
  EXPECT_EQ(ParseLogCsv(ReadFile(LogPath(o.out)), "log").size(), 1u);
}

TEST(Trainer, NonFiniteWeightsStopTraining) {
  TrainOptions o = Tiny("naw", 2);
  o.after_step = [](int epoch, int batch, nn::Network& net) {
    if (epoch == 1 && batch == 2) net.head_bias().value[1] = INFINITY;
  };
  const std::string e = ErrorOf(o);
  EXPECT_TRUE(Has(e, "training stopped at epoch 1, batch 2 (frames ")) << e;
  EXPECT_TRUE(Has(e, "non-finite weights in head.bias; no checkpoint yet")) << e;
}

TEST(Trainer, BadInputsNameTheFileAndWhatWasExpected) {
  TrainOptions o = Tiny("bad", 1);
  o.data = Dir("missing");
  EXPECT_TRUE(Has(ErrorOf(o), o.data + ": --data: no such dataset folder")) << ErrorOf(o);

  o = Tiny("bad", 1);
  o.alpha = {0.5f, 0.2f, 0.2f};
  EXPECT_TRUE(Has(ErrorOf(o), "--alpha: 0.5,0.200000003,0.200000003: expected three"))
      << ErrorOf(o);

  o = Tiny("bad", 1);
  o.resume = true;
  EXPECT_TRUE(Has(ErrorOf(o), "checkpoint.nvck: --resume: no checkpoint to resume")) << ErrorOf(o);

  // The tiny net's last feature map is 2 x 2: a 3 x 3 head leaves no grid.
  o = Tiny("bad", 1);
  o.head_kernel = 3;
  EXPECT_TRUE(Has(ErrorOf(o), "--input-size / --head-kernel: the head kernel is larger"))
      << ErrorOf(o);
  o.head_kernel.reset();
  o.input_size = 4;
  EXPECT_TRUE(Has(ErrorOf(o), "--input-size: expected 8..2048 pixels, got 4")) << ErrorOf(o);
  o.input_size = 80;  // 80 -> 40 -> 20 -> 10 -> 5 -> 3 with the tiny net's 1x1 head: 3 x 3
  EXPECT_EQ(ConfigFor(o).grid(), 3);
  o.last_stride = 1;  // ... -> 5 -> 5
  EXPECT_EQ(ConfigFor(o).grid(), 5);
  o.last_stride = 3;
  EXPECT_TRUE(Has(ErrorOf(o), "--last-stride: expected 1 or 2, got 3")) << ErrorOf(o);

  o = Tiny("bad", 1);
  o.max_steps = 1;
  Train(o);
  EXPECT_TRUE(Has(ErrorOf(o), "checkpoint.nvck: a checkpoint exists: pass --resume")) << ErrorOf(o);
  o.resume = true;
  o.widths = std::array<int, 5>{4, 8, 8, 8, 16};
  const std::string arch = ErrorOf(o);
  EXPECT_TRUE(Has(arch,
                  "checkpoint.nvck: architecture: the checkpoint was trained with "
                  "\"navfeat-rbnet branches=2 input=40 branch=4,8,8 trunk=8,8 "))
      << arch;
  EXPECT_TRUE(Has(arch,
                  "this command has \"navfeat-rbnet branches=2 input=40 branch=4,8,8 "
                  "trunk=8,16 "))
      << arch;
  o.widths.reset();
  o.model = nn::ModelKind::kLaser;
  EXPECT_TRUE(Has(ErrorOf(o),
                  "checkpoint.nvck: model: the checkpoint was trained with "
                  "\"combined\", this command has \"laser\""))
      << ErrorOf(o);

  // A map model on a dataset without GMap local maps.
  o = Tiny("bad2", 1);
  o.model = nn::ModelKind::kMap;
  o.data = MakeData("nogmap", 1, [](dataset::Frame& f) {
    f.gmap.cells.clear();
    f.gmap.height_px = f.gmap.width_px = 0;
  });
  EXPECT_TRUE(Has(ErrorOf(o), "w0.nvfd: frame 0: no GMap local map, which the map model needs"))
      << ErrorOf(o);
  o.model = nn::ModelKind::kLaser;  // the laser model does not need it
  EXPECT_NO_THROW(Train(o));

  // No validation frames at all, then with --val-data.
  o = Tiny("bad3", 1);
  o.data = MakeData("alltrain", 1, [](dataset::Frame& f) { f.split = dataset::Split::kTrain; });
  EXPECT_TRUE(Has(ErrorOf(o), o.data + ": split val: no validation frames")) << ErrorOf(o);
  o.val_data = Data();
  EXPECT_NO_THROW(Train(o));
}

// --init starts from given weights: 0 epochs of new training would give them back; one
// epoch of init + training differs from one epoch from the seed. Another architecture or
// model kind is refused, naming the file.
TEST(Trainer, InitStartsFromGivenWeightsOfTheSameArchitecture) {
  TrainOptions first = Tiny("init_a", 2);
  Train(first);
  TrainOptions o = Tiny("init_b", 1);
  o.init = BestPath(first.out);
  o.after_step = [&](int epoch, int batch, nn::Network& net) {
    if (epoch != 1 || batch != 1) return;
    // After one step from the init weights the head differs from a seeded start's first step.
    nn::Network seeded(ConfigFor(o));
    seeded.Init(o.seed);
    EXPECT_NE(net.head_bias().value[0], seeded.head_bias().value[0]);
  };
  Train(o);
  EXPECT_TRUE(Has(nn::ReadWeightsRecord(BestPath(o.out)), "init: best.nvw\n"));
  TrainOptions other = Tiny("init_c", 1);
  other.init = BestPath(first.out);
  other.model = nn::ModelKind::kLaser;
  EXPECT_TRUE(Has(ErrorOf(other), "best.nvw: model kind: --init: the file holds a combined model"))
      << ErrorOf(other);
  other.model = nn::ModelKind::kCombined;
  other.widths = std::array<int, 5>{4, 8, 8, 8, 16};
  EXPECT_TRUE(Has(ErrorOf(other), "best.nvw: architecture: file holds")) << ErrorOf(other);
  // The stride-1 twin starts from the stride-2 file (the tensors it has, by name).
  other.widths.reset();
  other.last_stride = 1;
  other.after_step = [&](int epoch, int batch, nn::Network& net) {
    if (epoch != 1 || batch != 1) return;
    nn::Network from(ConfigFor(first));
    nn::LoadWeights(BestPath(first.out), from);
    nn::Network seeded(ConfigFor(other));
    seeded.Init(other.seed);
    // One step from the file's weights stays nearer them than a seeded start.
    const float moved = std::abs(net.head_weight().value[0] - from.head_weight().value[0]);
    EXPECT_LT(moved, std::abs(seeded.head_weight().value[0] - from.head_weight().value[0]));
    EXPECT_LT(moved, 0.01f);
  };
  EXPECT_NO_THROW(Train(other));
  EXPECT_EQ(nn::ReadWeightsConfig(BestPath(other.out)).trunk_last_stride, 1);
  other.last_stride.reset();
  other.after_step = nullptr;
  other.init = Dir("nothing.nvw");
  EXPECT_TRUE(Has(ErrorOf(other), "nothing.nvw: --init: no such weights file")) << ErrorOf(other);
}

// Early stopping on a run whose validation loss cannot improve after epoch 1 (every later
// step puts back the state after the first step): it stops after epoch 1 + patience, the
// message names it and best.nvw keeps epoch 1; a resume of a stopped training does nothing.
TEST(Trainer, PatienceStopsAndKeepsTheBestEpoch) {
  TrainOptions o = Tiny("patience", 40);
  o.keep_epochs = false;
  o.max_steps = 1;
  o.patience = 2;
  std::vector<nn::Tensor> after_first;
  o.after_step = [&](int, int, nn::Network& net) {
    const auto state = net.StateTensors();
    if (after_first.empty()) {
      for (const auto& [name, t] : state) after_first.push_back(*t);
    } else {
      for (size_t i = 0; i < state.size(); ++i) *state[i].second = after_first[i];
    }
  };
  const TrainResult r = Train(o);
  ASSERT_FALSE(r.stopped.empty());
  EXPECT_TRUE(Has(r.stopped,
                  "not improved for 2 epochs (--patience 2): stopped; best.nvw keeps "
                  "epoch 1"))
      << r.stopped;
  EXPECT_EQ(r.log.size(), 3u);
  EXPECT_EQ(r.best_epoch, 1);
  o.after_step = nullptr;
  o.resume = true;
  const TrainResult again = Train(o);
  EXPECT_EQ(again.epochs_run, 0);
  EXPECT_EQ(again.stopped, r.stopped);
}

// The sample budget counts every stretch; the record holds samples, steps and (trained.nvw
// only) the CPU time.
TEST(Trainer, SampleBudgetAndTrainingRecord) {
  TrainOptions o = Tiny("budget", 10);
  o.keep_epochs = false;
  o.max_samples = 12 * 6 + 12 * 3;  // one epoch of 6 batches of 12, then half an epoch
  const TrainResult r = Train(o);
  EXPECT_EQ(r.samples, 108);
  EXPECT_EQ(r.log.size(), 2u);
  EXPECT_EQ(r.log.back().steps, 9);
  EXPECT_TRUE(Has(r.stopped, "sample budget reached: 108 of --max-samples 108")) << r.stopped;
  const std::string best = nn::ReadWeightsRecord(BestPath(o.out));
  const std::string trained = nn::ReadWeightsRecord(TrainedPath(o.out));
  EXPECT_TRUE(Has(trained, "samples: 108\nsteps: 9\ncpu_s: ")) << trained;
  EXPECT_TRUE(Has(trained, "wall_s: ")) << trained;
  EXPECT_FALSE(Has(best, "cpu_s")) << best;  // best.nvw stays the same bytes every run
  EXPECT_TRUE(Has(best, "targets: all\npositive_weight: 1\n")) << best;
}

// Observable targets and a positive weight change the loss (and so the weights), keep the
// determinism, and are part of the setup a resume must match.
TEST(Trainer, ObservableTargetsAndPositiveWeightArePartOfTheSetup) {
  TrainOptions a = Tiny("obs_a", 1), b = Tiny("obs_b", 1), plain = Tiny("obs_plain", 1);
  a.observable_targets = b.observable_targets = true;
  a.positive_weight = b.positive_weight = 3.0f;
  b.threads = 2;
  const TrainResult ra = Train(a), rb = Train(b), rp = Train(plain);
  EXPECT_EQ(ReadFile(BestPath(a.out)), ReadFile(BestPath(b.out)));
  EXPECT_NE(ra.log[0].train.conf, rp.log[0].train.conf);
  EXPECT_TRUE(
      Has(nn::ReadWeightsRecord(BestPath(a.out)), "targets: observable\npositive_weight: 3\n"));
  a.resume = true;
  a.positive_weight = 2.0f;
  a.epochs = 2;
  EXPECT_TRUE(Has(ErrorOf(a), "positive_weight: the checkpoint was trained with \"3\""))
      << ErrorOf(a);
  a.positive_weight = -1.0f;
  a.resume = false;
  EXPECT_TRUE(Has(ErrorOf(a), "--positive-weight: expected a finite weight > 0")) << ErrorOf(a);
}

// A class without a single target in training or validation is said, naming the dataset.
TEST(Trainer, AClassWithoutTargetsIsWarnedAbout) {
  TrainOptions o = Tiny("noclosed", 1);
  o.max_steps = 2;
  o.data = MakeData("noclosed_data", 1, [](dataset::Frame& f) {
    std::erase_if(f.features, [](const dataset::FrameFeature& x) {
      return x.cls == dataset::FeatureClass::kClosedRoom;
    });
  });
  ::testing::internal::CaptureStderr();
  Train(o);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(Has(err, "warning: " + o.data +
                           ": no closed_room label in the training samples of epoch 1: the loss "
                           "cannot learn that class"))
      << err;
  EXPECT_TRUE(Has(err, ": no closed_room label in the validation frames: the loss cannot judge"))
      << err;
  EXPECT_FALSE(Has(err, "no open_room")) << err;
}

}  // namespace
}  // namespace navfeat::train
