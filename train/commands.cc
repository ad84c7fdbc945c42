#include "train/commands.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "common/error.h"
#include "train/trainer.h"

namespace navfeat::train {
namespace {

struct TrainArgs {
  TrainOptions options;
  std::string model = "combined";
  std::string widths;
  std::string alpha = "0.61,0.14,0.25";
  std::string targets = "all";
  bool no_progress = false;
};

// "a,b,c" -> numbers; an Error naming the option unless there are exactly `n`.
std::vector<double> ParseList(const std::string& text, size_t n, const std::string& option) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string f;
  bool ok = true;
  while (std::getline(in, f, ',')) {
    char* end = nullptr;
    v.push_back(std::strtod(f.c_str(), &end));
    ok = ok && !f.empty() && *end == '\0';
  }
  if (!ok || v.size() != n) {
    throw common::Error(option + " \"" + text + "\": expected " + std::to_string(n) +
                        " comma-separated numbers");
  }
  return v;
}

void Run(TrainArgs& a) {
  TrainOptions& o = a.options;
  const std::optional<nn::ModelKind> kind = nn::ParseModelKind(a.model);
  if (!kind || *kind == nn::ModelKind::kUnknown)
    throw common::Error("--model \"" + a.model + "\": expected laser, map or combined");
  o.model = *kind;
  o.progress = !a.no_progress;
  const std::vector<double> al = ParseList(a.alpha, 3, "--alpha");
  o.alpha = {static_cast<float>(al[0]), static_cast<float>(al[1]), static_cast<float>(al[2])};
  if (std::abs(al[0] + al[1] + al[2] - 1.0) > 1e-6) {
    throw common::Error("--alpha \"" + a.alpha + "\": the weights (ce, xy, conf) must sum to 1");
  }
  if (!a.widths.empty()) {
    const std::vector<double> w = ParseList(a.widths, 5, "--widths");
    std::array<int, 5> iw;
    for (int k = 0; k < 5; ++k) {
      iw[k] = static_cast<int>(w[k]);
      if (iw[k] != w[k]) throw common::Error("--widths \"" + a.widths + "\": integers expected");
    }
    o.widths = iw;
  }
  if (a.targets == "observable") {
    o.observable_targets = true;
  } else if (a.targets != "all") {
    throw common::Error("--targets: \"" + a.targets + "\", expected all or observable");
  }
  const TrainResult r = Train(o);
  if (r.epochs_run == 0) {
    std::cout << "nothing to train: the checkpoint already holds " << r.log.size()
              << " epochs (raise --epochs to train longer)\n";
  }
  std::cout << "best epoch " << r.best_epoch << " of " << r.log.size() << ": validation loss "
            << r.best_val_total << " -> " << BestPath(o.out) << "\n";
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* c = app.add_subcommand(
      "train",
      "Train a detector (paper: Adadelta on the weighted detection loss, augmented training\n"
      "frames, a validation pass per epoch, the lowest-validation-loss weights kept).");
  c->footer(
      "Models: laser = one branch on the laser image, map = one branch on the GMap image,\n"
      "combined = branch 0 laser + branch 1 GMap. Training frames: split train of --data;\n"
      "validation: split val of --data plus every frame of --val-data.\n"
      "Writes into --out: best.nvw (weights of the best epoch, architecture and model kind\n"
      "recorded), trained.nvw (the same weights with the whole training record: samples, steps,\n"
      "CPU and wall time), checkpoint.nvck (every epoch; --resume continues it, also with a "
      "larger\n"
      "--epochs), log.csv (every loss term per epoch, train and val) and curves.png.\n"
      "The same command gives the same bytes whatever --threads; a resumed run the same as\n"
      "an uninterrupted one. NaN or inf in the loss or weights stops with the batch named.\n"
      "See docs/training.md.");
  TrainOptions& o = a->options;
  c->add_option("--model", a->model, "laser | map | combined")->capture_default_str();
  c->add_option("--data", o.data, "dataset folder (navfeat dataset generate / synth)")->required();
  c->add_option("--out", o.out, "output folder")->required();
  c->add_option("--val-data", o.val_data, "extra validation dataset (all its frames)");
  c->add_option("--epochs", o.epochs, "epochs to train in all (also when resuming)")
      ->capture_default_str();
  c->add_option("--batch", o.batch, "samples per batch")->capture_default_str();
  c->add_option("--seed", o.seed, "seed of the initialisation, shuffling and augmentation")
      ->capture_default_str();
  c->add_option("--threads", o.threads, "compute threads (results do not depend on it)")
      ->capture_default_str();
  c->add_option("--loader-threads", o.loader_threads, "batch-making threads")
      ->capture_default_str();
  c->add_flag("--resume", o.resume, "continue from --out/checkpoint.nvck");
  c->add_flag("--tiny", o.tiny, "the tiny test architecture (40x40 input, 2x2 grid)");
  c->add_option("--widths", a->widths,
                "b0,b1,b2,t0,t1: branch and trunk widths (default 16,32,64,128,128; tiny "
                "4,8,8,8,8)");
  c->add_option("--input-size", o.input_size,
                "input pixels per side of the 8 x 8 m crop (reference 244; 160 = 5 cm/px)");
  c->add_option("--last-stride", o.last_stride,
                "the last trunk block's stride: 2 (reference; 160 px -> 5 x 5 cells of 1.6 m) or 1 "
                "(10 x 10 cells of 0.8 m); --init may then start from the stride-2 twin");
  c->add_option("--head-kernel", o.head_kernel,
                "head convolution size (reference 4: 8x8 -> 5x5; with --input-size 160, 1)");
  c->add_option("--alpha", a->alpha, "loss weights ce,xy,conf (must sum to 1)")
      ->capture_default_str();
  c->add_option("--max-steps", o.max_steps, "at most this many batches per epoch (0: all)")
      ->capture_default_str();
  c->add_option("--lr", o.adadelta.lr, "Adadelta learning rate")->capture_default_str();
  c->add_option("--weight-decay", o.adadelta.weight_decay, "Adadelta weight decay")
      ->capture_default_str();
  c->add_flag("--keep-epochs", o.keep_epochs, "also write --out/epoch-NNN.nvw every epoch");
  c->add_flag("--no-progress", a->no_progress, "no progress line on stderr");
  c->add_option("--targets", a->targets,
                "all = every label in the crop is a target (paper); observable = only labels "
                "observable in the model's inputs, the cells of the others left out of the loss")
      ->capture_default_str();
  c->add_option("--positive-weight", o.positive_weight,
                "weight of the confidence term on cells holding a feature (negatives 1)")
      ->capture_default_str();
  c->add_option("--init", o.init, "start from these weights (same architecture and model)");
  c->add_option("--patience", o.patience,
                "stop after this many epochs without a lower validation loss (0: never)")
      ->capture_default_str();
  c->add_option("--max-samples", o.max_samples,
                "stop once this many training samples are seen, over every stretch (0: no cap)")
      ->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace navfeat::train
