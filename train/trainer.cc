#include "train/trainer.h"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/labels.h"
#include "common/random.h"
#include "dataset/loader.h"
#include "nn/ops.h"
#include "train/checkpoint.h"

namespace navfeat::train {
namespace {

namespace fs = std::filesystem;
using common::Error;
using common::FileError;
using dataset::Batch;
using dataset::BatchLoader;
using dataset::Dataset;
using dataset::LoaderOptions;

// The loader's seed is drawn from a stream of its own (Network::Init uses streams 0, 1, ...).
constexpr uint64_t kLoaderStream = 0x4c4f41444552ull;

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string F(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// One dataset's frames with their loader.
struct Source {
  std::string dir;
  std::unique_ptr<Dataset> data;
  std::vector<size_t> frames;
  std::unique_ptr<BatchLoader> loader;
};

std::unique_ptr<Dataset> OpenDataset(const std::string& dir, const std::string& option) {
  if (!fs::is_directory(dir))
    throw FileError(dir, "",
                    option + ": no such dataset folder (expected a folder with " +
                        dataset::kManifestName + ")");
  return std::make_unique<Dataset>(dir);
}

// The model reads channels a dataset may lack (an empty scan or GMap): check one frame.
void CheckChannels(const Source& s, nn::ModelKind kind) {
  if (s.frames.empty()) return;
  const size_t i = s.frames.front();
  const dataset::Frame f = s.data->Read(i);
  const auto [shard, k] = s.data->Locate(i);
  const std::string where = "frame " + std::to_string(k);
  const bool laser = kind != nn::ModelKind::kMap, gmap = kind != nn::ModelKind::kLaser;
  if (laser && f.scan.ranges_m.empty()) {
    throw FileError(s.data->shard(shard).path(), where,
                    std::string("no laser scan, which the ") + nn::ModelKindName(kind) +
                        " model needs (expected a dataset with laser scans)");
  }
  if (gmap && f.gmap.cells.empty()) {
    throw FileError(s.data->shard(shard).path(), where,
                    std::string("no GMap local map, which the ") + nn::ModelKindName(kind) +
                        " model needs (expected a dataset with GMap local maps)");
  }
}

// "navfeat train: warning: DATA: no closed_room target in the training samples of epoch 1
// (...)": a class the loss never sees.
void WarnMissingClasses(const std::array<int64_t, 3>& positives, const std::string& data,
                        const std::string& where, const char* verb, bool observable) {
  for (int k = 0; k < 3; ++k) {
    if (positives[k] > 0) continue;
    std::fprintf(stderr,
                 "navfeat train: warning: %s: no %s%s label in the %s: the loss cannot %s that "
                 "class\n",
                 data.c_str(), observable ? "observable " : "",
                 common::map::ToString(static_cast<common::map::FeatureClass>(k)), where.c_str(),
                 verb);
  }
}

double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Loader batch -> network inputs (branch order of the model kind) and loss targets. The
// confidence weights are set when `weighted` (observable targets or a positive weight).
void ToTensors(const Batch& b, nn::ModelKind kind, int grid, bool weighted, float positive_weight,
               std::vector<nn::Tensor>& inputs, nn::DetectionTargets& tg) {
  const int n = b.size, s = b.size_px;
  std::vector<const std::vector<float>*> src;
  if (kind != nn::ModelKind::kMap) src.push_back(&b.laser);
  if (kind != nn::ModelKind::kLaser) src.push_back(&b.gmap);
  inputs.resize(src.size());
  for (size_t k = 0; k < src.size(); ++k) {
    inputs[k].Resize({n, 1, s, s});
    std::copy(src[k]->begin(), src[k]->end(), inputs[k].data());
  }
  tg.conf.Resize({n, 1, grid, grid});
  tg.xy.Resize({n, 2, grid, grid});
  tg.cls.Resize({n, 1, grid, grid});
  if (weighted) {
    if (!tg.conf_weight) tg.conf_weight.emplace();
    tg.conf_weight->Resize({n, 1, grid, grid});
  } else {
    tg.conf_weight.reset();
  }
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < grid; ++r) {
      for (int c = 0; c < grid; ++c) {
        const float* t = b.targets.data() + ((static_cast<size_t>(i) * grid + r) * grid + c) * 6;
        tg.conf.at(i, 0, r, c) = t[0];
        tg.xy.at(i, 0, r, c) = t[1];
        tg.xy.at(i, 1, r, c) = t[2];
        int cls = 0;
        for (int k = 1; k < 3; ++k)
          if (t[3 + k] > t[3 + cls]) cls = k;
        tg.cls.at(i, 0, r, c) = static_cast<float>(cls);
        if (weighted) {
          const float w = b.target_weight[(static_cast<size_t>(i) * grid + r) * grid + c];
          tg.conf_weight->at(i, 0, r, c) = t[0] > 0.0f ? positive_weight : w;
        }
      }
    }
  }
}

LossValues Values(const nn::Tape& t, const nn::LossTerms& l) {
  return {t.value(l.total)[0], t.value(l.ce)[0], t.value(l.xy)[0], t.value(l.conf)[0]};
}
bool Finite(const LossValues& v) {
  return std::isfinite(v.total) && std::isfinite(v.ce) && std::isfinite(v.xy) &&
         std::isfinite(v.conf);
}
void AddScaled(LossValues& acc, const LossValues& v, double w) {
  acc.total += w * v.total;
  acc.ce += w * v.ce;
  acc.xy += w * v.xy;
  acc.conf += w * v.conf;
}
LossValues Divided(LossValues v, double n) {
  AddScaled(v, v, 1.0 / n - 1.0);
  return v;
}
std::string FormatLoss(const LossValues& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "total %.4f (ce %.4f, xy %.4f, conf %.4f)", v.total, v.ce, v.xy,
                v.conf);
  return buf;
}

// "frames 3, 17 of DATA (shard x.nvfd #3, ...)": the frames of a failing batch.
std::string FramesText(const Batch& b, const Dataset& d) {
  std::string s = "frames";
  for (size_t k = 0; k < b.frames.size(); ++k) {
    if (k == 12) {
      s += " ... (" + std::to_string(b.frames.size()) + " in all)";
      break;
    }
    const auto [shard, f] = d.Locate(b.frames[k]);
    s += (k ? ", " : " ") + std::to_string(b.frames[k]) + " (" +
         fs::path(d.shard(shard).path()).filename().string() + " #" + std::to_string(f) + ")";
  }
  return s + " of " + d.dir();
}

void CopyState(nn::Network& from, nn::Network& to) {
  const auto a = from.StateTensors(), b = to.StateTensors();
  for (size_t i = 0; i < a.size(); ++i) *b[i].second = *a[i].second;
}

// The training loader's options (augmented, shuffled) for the network's input and grid;
// validation takes the same without augmentation or shuffling.
LoaderOptions TrainLoaderOptions(const TrainOptions& o, const nn::NetworkConfig& config) {
  LoaderOptions lo;
  lo.batch_size = o.batch;
  lo.threads = o.loader_threads;
  lo.seed = common::Rng::ForStream(o.seed, kLoaderStream).NextU64();
  lo.input.crop_m = dataset::kNetworkViewM;
  lo.input.size_px = config.input_size;
  lo.grid.cells = config.grid();
  lo.grid.crop_m = dataset::kNetworkViewM;
  if (o.observable_targets) {
    lo.observed_in = o.model == nn::ModelKind::kLaser ? dataset::ObservedIn::kLaser
                     : o.model == nn::ModelKind::kMap ? dataset::ObservedIn::kGmap
                                                      : dataset::ObservedIn::kLaserOrGmap;
  }
  return lo;
}

// The frames a training reads: split train of --data; for validation split val of --data and
// every frame of --val-data. Each with its loader.
struct Sources {
  Source train;
  std::vector<Source> vals;
  size_t val_frames = 0;
};

// Opens --data and --val-data with their loaders; throws, naming the dataset, when there is
// nothing to train or to validate on, or a dataset lacks the model's channels.
Sources OpenSources(const TrainOptions& o, const LoaderOptions& lo) {
  LoaderOptions vo = lo;
  vo.augment = false;
  vo.shuffle = false;
  Sources s;
  s.train = {o.data, OpenDataset(o.data, "--data"), {}, nullptr};
  s.train.frames = dataset::FramesOfSplit(*s.train.data, dataset::Split::kTrain);
  if (s.train.frames.empty())
    throw FileError(o.data, "split train", "no training frames (expected frames of split train)");
  s.vals.push_back(
      {o.data, nullptr, dataset::FramesOfSplit(*s.train.data, dataset::Split::kVal), nullptr});
  if (!o.val_data.empty()) {
    Source v{o.val_data, OpenDataset(o.val_data, "--val-data"), {}, nullptr};
    v.frames = dataset::FramesOfSplit(*v.data, std::nullopt);
    s.vals.push_back(std::move(v));
  }
  for (Source& v : s.vals) {
    const Dataset& d = v.data ? *v.data : *s.train.data;
    v.loader = std::make_unique<BatchLoader>(d, v.frames, vo);
    s.val_frames += v.frames.size();
  }
  if (s.val_frames == 0) {
    throw FileError(o.data, "split val",
                    "no validation frames: the dataset has none in split val" +
                        std::string(o.val_data.empty() ? " and no --val-data was given"
                                                       : " and --val-data has no frames"));
  }
  CheckChannels(s.train, o.model);
  for (Source& v : s.vals) {
    if (v.data) CheckChannels(v, o.model);
  }
  s.train.loader = std::make_unique<BatchLoader>(*s.train.data, s.train.frames, lo);
  return s;
}

// What a checkpoint records of the command and must match to be resumed.
Setup SetupOf(const TrainOptions& o, const nn::NetworkConfig& config, const Sources& s) {
  Setup setup = {
      {"format", "navfeat-train 1"},
      {"model", nn::ModelKindName(o.model)},
      {"architecture", config.Describe()},
      {"data", fs::weakly_canonical(fs::absolute(o.data)).string()},
      {"train_frames", std::to_string(s.train.frames.size())},
      {"val_data",
       o.val_data.empty() ? "" : fs::weakly_canonical(fs::absolute(o.val_data)).string()},
      {"val_frames", std::to_string(s.val_frames)},
      {"batch", std::to_string(o.batch)},
      {"seed", std::to_string(o.seed)},
      {"alpha", F(o.alpha.ce) + "," + F(o.alpha.xy) + "," + F(o.alpha.conf)},
      {"adadelta", "lr=" + F(o.adadelta.lr) + " rho=" + F(o.adadelta.rho) +
                       " eps=" + F(o.adadelta.eps) + " weight_decay=" + F(o.adadelta.weight_decay)},
      {"max_steps", std::to_string(o.max_steps)},
  };
  // Keys of the newer options only when they differ from the paper's, so that older
  // checkpoints still resume.
  if (o.observable_targets) setup.push_back({"targets", "observable"});
  if (o.positive_weight != 1.0f) setup.push_back({"positive_weight", F(o.positive_weight)});
  if (!o.init.empty())
    setup.push_back({"init", fs::weakly_canonical(fs::absolute(o.init)).string()});
  return setup;
}

// --init: starts `net` from another training's weights of the same model kind; across the
// last trunk stride by tensor name (the unused tensors are named on stderr).
void InitFrom(const std::string& path, nn::ModelKind model, const nn::NetworkConfig& config,
              nn::Network& net) {
  if (!fs::exists(path)) throw FileError(path, "", "--init: no such weights file");
  const nn::ModelKind kind = nn::ReadWeightsModel(path);
  if (kind != model) {
    throw FileError(path, "model kind",
                    std::string("--init: the file holds a ") + nn::ModelKindName(kind) +
                        " model, this training is " + nn::ModelKindName(model));
  }
  if (nn::ReadWeightsConfig(path).trunk_last_stride == config.trunk_last_stride) {
    nn::LoadWeights(path, net);  // names both architectures when they differ
    return;
  }
  std::string left;
  for (const std::string& name : nn::LoadWeightsAcrossStride(path, net))
    left += (left.empty() ? "" : ", ") + name;
  std::fprintf(stderr, "--init %s: another last trunk stride; not used: %s\n", path.c_str(),
               left.empty() ? "(none)" : left.c_str());
}

// One forward pass of a batch on a cleared tape and its loss terms; `training`: batch
// statistics (and running-statistics updates), else the running statistics.
nn::LossTerms ForwardLoss(nn::Tape& tape, nn::Network& net, const std::vector<nn::Tensor>& inputs,
                          const nn::DetectionTargets& tg, const nn::LossWeights& alpha,
                          bool training) {
  tape.Clear();
  std::vector<nn::Var> in;
  for (const nn::Tensor& x : inputs) in.push_back(tape.InputRef(x));
  return nn::DetectionLoss(tape, net.Forward(tape, in, training), tg, alpha);
}

// The batch buffers a training reuses from step to step.
struct StepBuffers {
  nn::Tape tape;
  std::vector<nn::Tensor> inputs;
  nn::DetectionTargets tg;
};

// The validation pass after `epoch`: eval mode, no augmentation, every loss term summed per
// frame (divide by the frame count); the target cells per class into `positives`.
LossValues Validate(Sources& s, const TrainOptions& o, int epoch, nn::Network& net,
                    StepBuffers& buf, std::array<int64_t, 3>& positives, ProgressLine& progress) {
  const int grid = net.config().grid();
  const bool weighted = o.observable_targets || o.positive_weight != 1.0f;
  LossValues sum;
  for (Source& v : s.vals) {
    if (v.frames.empty()) continue;
    v.loader->StartEpoch(0);
    const Dataset& d = v.data ? *v.data : *s.train.data;
    while (std::optional<Batch> batch = v.loader->Next()) {
      ToTensors(*batch, o.model, grid, weighted, o.positive_weight, buf.inputs, buf.tg);
      const LossValues lv =
          Values(buf.tape, ForwardLoss(buf.tape, net, buf.inputs, buf.tg, o.alpha, false));
      if (!Finite(lv)) {
        progress.Break();
        throw Error("validation after epoch " + std::to_string(epoch) + " (" +
                    FramesText(*batch, d) + "): non-finite loss " + FormatLoss(lv));
      }
      AddScaled(sum, lv, batch->size);
      for (int k = 0; k < 3; ++k) positives[k] += batch->positives[k];
    }
  }
  return sum;
}

// log.csv and curves.png from the epochs so far.
void WriteLogAndCurves(const std::string& out, const std::vector<EpochRecord>& log,
                       nn::ModelKind model, const nn::NetworkConfig& config) {
  common::WriteFileAtomically(LogPath(out), FormatLogCsv(log));
  PlotCurves(CurvesPath(out), log,
             std::string(nn::ModelKindName(model)) + " model, " + config.Describe());
}

}  // namespace

std::string BestPath(const std::string& out) { return (fs::path(out) / "best.nvw").string(); }
std::string TrainedPath(const std::string& out) { return (fs::path(out) / "trained.nvw").string(); }
std::string CheckpointPath(const std::string& out) {
  return (fs::path(out) / "checkpoint.nvck").string();
}
std::string LogPath(const std::string& out) { return (fs::path(out) / "log.csv").string(); }
std::string CurvesPath(const std::string& out) { return (fs::path(out) / "curves.png").string(); }

nn::NetworkConfig ConfigFor(const TrainOptions& o) {
  const int branches = nn::BranchesOf(o.model);
  nn::NetworkConfig c =
      o.tiny ? nn::NetworkConfig::Tiny(branches) : nn::NetworkConfig::Reference(branches);
  if (o.widths) {
    const auto& w = *o.widths;
    c.branch_widths = {w[0], w[1], w[2]};
    c.trunk_widths = {w[3], w[4]};
  }
  if (o.input_size) c.input_size = *o.input_size;
  if (o.head_kernel) c.head_kernel = *o.head_kernel;
  if (o.last_stride) c.trunk_last_stride = *o.last_stride;
  return c;
}

void ValidateOptions(const TrainOptions& o) {
  if (o.model == nn::ModelKind::kUnknown) throw Error("--model: expected laser, map or combined");
  const nn::LossWeights& a = o.alpha;
  const double sum = double{a.ce} + a.xy + a.conf;
  if (a.ce < 0 || a.xy < 0 || a.conf < 0 || std::abs(sum - 1.0) > 1e-5) {
    throw Error("--alpha: " + F(a.ce) + "," + F(a.xy) + "," + F(a.conf) +
                ": expected three non-negative weights (ce, xy, conf) summing to 1 (sum " + F(sum) +
                ")");
  }
  if (o.epochs < 1) throw Error("--epochs: expected >= 1, got " + std::to_string(o.epochs));
  if (o.batch < 1) throw Error("--batch: expected >= 1, got " + std::to_string(o.batch));
  if (o.threads < 1 || o.loader_threads < 1) throw Error("--threads: expected >= 1");
  if (o.max_steps < 0) throw Error("--max-steps: expected >= 0 (0: whole epochs)");
  if (o.widths)
    for (int w : *o.widths)
      if (w < 1 || w > 4096) throw Error("--widths: expected five widths in 1..4096");
  if (o.input_size && (*o.input_size < 8 || *o.input_size > 2048))
    throw Error("--input-size: expected 8..2048 pixels, got " + std::to_string(*o.input_size));
  if (o.last_stride && *o.last_stride != 1 && *o.last_stride != 2)
    throw Error("--last-stride: expected 1 or 2, got " + std::to_string(*o.last_stride));
  if (o.head_kernel && *o.head_kernel < 1)
    throw Error("--head-kernel: expected >= 1, got " + std::to_string(*o.head_kernel));
  if (const nn::NetworkConfig c = ConfigFor(o); c.grid() < 1)
    throw Error(
        "--input-size / --head-kernel: the head kernel is larger than the last feature "
        "map (" +
        c.Describe() + ")");
  if (!(o.adadelta.lr > 0) || !std::isfinite(o.adadelta.lr) || !(o.adadelta.weight_decay >= 0) ||
      !std::isfinite(o.adadelta.weight_decay))
    throw Error("--lr must be > 0 and --weight-decay >= 0");
  if (o.data.empty() || o.out.empty()) throw Error("--data and --out are required");
  if (!(o.positive_weight > 0) || !std::isfinite(o.positive_weight))
    throw Error("--positive-weight: expected a finite weight > 0, got " + F(o.positive_weight));
  if (o.patience < 0) throw Error("--patience: expected >= 0 epochs (0: never stop early)");
  if (o.max_samples < 0) throw Error("--max-samples: expected >= 0 (0: no cap)");
}

std::string TrainingRecord(const TrainOptions& o, const nn::NetworkConfig& config, int best_epoch,
                           int64_t best_steps, int64_t samples, int64_t steps,
                           std::optional<double> cpu_s, std::optional<double> wall_s) {
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return std::string(buf);
  };
  std::string r;
  r += "model: " + std::string(nn::ModelKindName(o.model)) + "\n";
  r += "architecture: " + config.Describe() + "\n";
  r += "data: " + fs::path(o.data).filename().string() + "\n";
  if (!o.val_data.empty()) r += "val_data: " + fs::path(o.val_data).filename().string() + "\n";
  r += "batch: " + std::to_string(o.batch) + "\n";
  r += "seed: " + std::to_string(o.seed) + "\n";
  r += "alpha: " + F(o.alpha.ce) + "," + F(o.alpha.xy) + "," + F(o.alpha.conf) + "\n";
  r += std::string("targets: ") + (o.observable_targets ? "observable" : "all") + "\n";
  r += "positive_weight: " + F(o.positive_weight) + "\n";
  if (!o.init.empty()) r += "init: " + fs::path(o.init).filename().string() + "\n";
  r += "best_epoch: " + std::to_string(best_epoch) + "\n";
  r += "steps_at_best: " + std::to_string(best_steps) + "\n";
  r += "samples: " + std::to_string(samples) + "\n";
  r += "steps: " + std::to_string(steps) + "\n";
  if (cpu_s) r += "cpu_s: " + num(*cpu_s) + "\n";
  if (wall_s) r += "wall_s: " + num(*wall_s) + "\n";
  return r;
}

TrainResult Train(const TrainOptions& o) {
  ValidateOptions(o);
  omp_set_num_threads(o.threads);
  const nn::NetworkConfig config = ConfigFor(o);
  const int grid = config.grid();
  const bool weighted = o.observable_targets || o.positive_weight != 1.0f;
  Sources sources = OpenSources(o, TrainLoaderOptions(o, config));
  Source& train = sources.train;
  const Setup setup = SetupOf(o, config, sources);

  nn::Network net(config), best(config);
  net.Init(o.seed);
  if (!o.init.empty() && !o.resume) InitFrom(o.init, o.model, config, net);
  nn::Adadelta opt(net.Parameters(), o.adadelta);
  CheckpointInfo info;
  info.setup = setup;
  const std::string ckpt = CheckpointPath(o.out);
  if (o.resume) {
    if (!fs::exists(ckpt))
      throw FileError(ckpt, "", "--resume: no checkpoint to resume (train without --resume first)");
    info = LoadCheckpoint(ckpt, setup, net, opt, best);
  } else if (fs::exists(ckpt)) {
    throw FileError(ckpt, "",
                    "a checkpoint exists: pass --resume to continue it, or choose another --out");
  }
  fs::create_directories(o.out);

  TrainResult result;
  // The stopping rules, checked before each epoch (also on resume: a finished training
  // stays finished).
  auto stop_reason = [&]() -> std::string {
    if (o.max_samples > 0 && info.samples >= o.max_samples)
      return "sample budget reached: " + std::to_string(info.samples) + " of --max-samples " +
             std::to_string(o.max_samples);
    if (o.patience > 0 && info.best_epoch > 0 && info.epochs_done - info.best_epoch >= o.patience)
      return "validation loss not improved for " +
             std::to_string(info.epochs_done - info.best_epoch) + " epochs (--patience " +
             std::to_string(o.patience) + "): stopped; best.nvw keeps epoch " +
             std::to_string(info.best_epoch) + " (val total " + F(info.best_val_total) + ")";
    return "";
  };
  double cpu_mark = ProcessCpuSeconds();
  // best.nvw's record holds only what the command determines (same bytes every run);
  // trained.nvw adds the CPU and wall time of every stretch.
  auto record = [&](bool with_times) {
    const int64_t best_steps = info.best_epoch > 0 ? info.log[info.best_epoch - 1].steps : 0;
    std::optional<double> cpu, wall;
    if (with_times) {
      cpu = info.cpu_s;
      wall = info.log.empty() ? 0.0 : info.log.back().wall_s;
    }
    return TrainingRecord(o, config, info.best_epoch, best_steps, info.samples,
                          info.log.empty() ? 0 : info.log.back().steps, cpu, wall);
  };
  const int64_t per_epoch = static_cast<int64_t>(train.loader->batches_per_epoch());
  ProgressLine progress(o.progress, o.epochs,
                        o.max_steps > 0 ? std::min(o.max_steps, per_epoch) : per_epoch);
  StepBuffers buf;
  for (int epoch = info.epochs_done + 1; epoch <= o.epochs; ++epoch) {
    if (result.stopped = stop_reason(); !result.stopped.empty()) break;
    const auto t0 = Clock::now();
    EpochRecord rec;
    rec.epoch = epoch;
    rec.steps = info.log.empty() ? 0 : info.log.back().steps;
    int64_t samples = 0;
    std::array<int64_t, 3> positives{};  // this epoch's target cells per class
    train.loader->StartEpoch(epoch);
    progress.StartEpoch();
    for (int b = 1; o.max_steps == 0 || b <= o.max_steps; ++b) {
      if (o.max_samples > 0 && info.samples + samples >= o.max_samples) break;
      std::optional<Batch> batch = train.loader->Next();
      if (!batch) break;
      ToTensors(*batch, o.model, grid, weighted, o.positive_weight, buf.inputs, buf.tg);
      if (o.on_batch) o.on_batch(epoch, b, buf.inputs);
      const nn::LossTerms l = ForwardLoss(buf.tape, net, buf.inputs, buf.tg, o.alpha, true);
      const LossValues v = Values(buf.tape, l);
      auto fail = [&](const std::string& what) {
        progress.Break();
        return Error("training stopped at epoch " + std::to_string(epoch) + ", batch " +
                     std::to_string(b) + " (" + FramesText(*batch, *train.data) + "): " + what +
                     "; " +
                     (info.epochs_done > 0 ? "the last good checkpoint " + ckpt + " (epoch " +
                                                 std::to_string(info.epochs_done) + ") is kept"
                                           : "no checkpoint yet (first epoch)"));
      };
      if (!Finite(v)) throw fail("non-finite loss " + FormatLoss(v));
      opt.ZeroGrad();
      nn::ops::Backward(buf.tape, l.total);
      opt.Step();
      if (o.after_step) o.after_step(epoch, b, net);
      for (const auto& [name, t] : net.StateTensors())
        if (!t->flat().allFinite()) throw fail("non-finite weights in " + name);
      AddScaled(rec.train, v, batch->size);
      for (int k = 0; k < 3; ++k) positives[k] += batch->positives[k];
      samples += batch->size;
      ++rec.steps;
      progress.Batch(epoch, b, Divided(rec.train, samples), batch->size);
    }
    const auto t1 = Clock::now();
    rec.train = Divided(rec.train, samples);
    rec.samples_per_s = samples / std::max(Seconds(t0, t1), 1e-9);

    // A class without a single target cannot be learnt (training) or judged (validation):
    // said once, on the first epoch of this call.
    const bool first_of_call = result.epochs_run == 0;
    if (first_of_call)
      WarnMissingClasses(positives, o.data, "training samples of epoch " + std::to_string(epoch),
                         "learn", o.observable_targets);
    std::array<int64_t, 3> val_positives{};
    rec.val = Validate(sources, o, epoch, net, buf, val_positives, progress);
    if (first_of_call) {
      WarnMissingClasses(val_positives, o.val_data.empty() ? o.data : o.data + " / " + o.val_data,
                         "validation frames", "judge", o.observable_targets);
    }
    rec.val = Divided(rec.val, static_cast<double>(sources.val_frames));
    rec.epoch_s = Seconds(t0, Clock::now());
    rec.wall_s = (info.log.empty() ? 0.0 : info.log.back().wall_s) + rec.epoch_s;
    info.log.push_back(rec);
    info.epochs_done = epoch;
    info.samples += samples;
    const double cpu_now = ProcessCpuSeconds();
    info.cpu_s += cpu_now - cpu_mark;
    cpu_mark = cpu_now;
    const bool improved = info.best_epoch == 0 || rec.val.total < info.best_val_total;
    if (improved) {
      info.best_epoch = epoch;
      info.best_val_total = rec.val.total;
      CopyState(net, best);
    }
    // best.nvw before the checkpoint: a crash in between repeats the epoch on resume and
    // rewrites the same bytes.
    if (improved) nn::SaveWeights(BestPath(o.out), best, o.model, std::nullopt, record(false));
    if (o.keep_epochs) {
      char name[32];
      std::snprintf(name, sizeof name, "epoch-%03d.nvw", epoch);
      nn::SaveWeights((fs::path(o.out) / name).string(), net, o.model);
    }
    SaveCheckpoint(ckpt, info, net, opt, best);
    WriteLogAndCurves(o.out, info.log, o.model, config);
    progress.EpochDone(rec, improved, Seconds(t1, Clock::now()));
    ++result.epochs_run;
  }
  if (result.epochs_run == 0) {
    // Nothing left to train: make sure the outputs exist and match the checkpoint.
    if (info.best_epoch > 0)
      nn::SaveWeights(BestPath(o.out), best, o.model, std::nullopt, record(false));
    WriteLogAndCurves(o.out, info.log, o.model, config);
  }
  if (result.stopped.empty() && info.epochs_done >= o.epochs) result.stopped = stop_reason();
  if (!result.stopped.empty()) std::fprintf(stderr, "navfeat train: %s\n", result.stopped.c_str());
  if (info.best_epoch > 0)
    nn::SaveWeights(TrainedPath(o.out), best, o.model, std::nullopt, record(true));
  result.samples = info.samples;
  result.cpu_s = info.cpu_s;
  result.log = info.log;
  result.best_epoch = info.best_epoch;
  result.best_val_total = info.best_val_total;
  return result;
}

}  // namespace navfeat::train
