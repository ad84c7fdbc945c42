#include "dataset/commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "common/cli_util.h"
#include "common/error.h"
#include "dataset/generate.h"
#include "dataset/loader.h"
#include "dataset/manifest.h"
#include "dataset/merge.h"
#include "dataset/presets.h"
#include "dataset/shard.h"
#include "dataset/show.h"
#include "dataset/stats.h"
#include "dataset/synthetic.h"

namespace navfeat::dataset {
namespace {

struct StatsArgs {
  std::string data;
  GridOptions grid;
};

struct ShowArgs {
  std::string data;
  size_t frame = 0;
  std::string out;
  bool augmented = false;
  uint64_t seed = 1;
  uint64_t epoch = 0;
  InputOptions input;
  GridOptions grid;
};

struct SynthArgs {
  std::string out;
  uint64_t seed = 1;
  int worlds = 4;
  double length_m = 30.0;
  double step_m = 0.5;
};

void RunStats(const StatsArgs& a) {
  const Dataset data(a.data);
  const DatasetStats stats = ComputeStats(data, a.grid);
  std::cout << a.data << ": " << data.size() << " frames in " << data.num_shards()
            << " shards (format version " << kFormatVersion << ", every checksum verified)\n"
            << FormatStats(stats, a.grid);
}

void RunShow(const ShowArgs& a) {
  const Dataset data(a.data);
  const Frame frame = data.Read(a.frame);
  LoaderOptions o;
  o.seed = a.seed;
  o.augment = a.augmented;
  const Similarity t = AugmentationFor(o, a.epoch, a.frame);
  const auto [shard, k] = data.Locate(a.frame);
  char caption[512];
  std::snprintf(caption, sizeof(caption),
                "%s frame %zu (%s #%zu): map %s run %u step %u split %s, %zu labels; "
                "rot %.1f deg, shift (%.2f, %.2f) m, scale %.2f",
                a.data.c_str(), a.frame,
                std::filesystem::path(data.shard(shard).path()).filename().c_str(), k,
                frame.map.c_str(), frame.run_id, frame.step,
                frame.split ? common::map::ToString(*frame.split) : "none", frame.features.size(),
                t.rotation_rad * 180 / M_PI, t.translation_m.x(), t.translation_m.y(), t.scale);
  WriteFramePng(a.out, RenderFrame(frame, t, a.input, a.grid, caption));
  std::cout << "wrote " << a.out << "\n";
}

void RunSynth(const SynthArgs& a) {
  std::vector<ShardInfo> shards(a.worlds);
  // One shard per world, each from its own random stream: the same bytes whatever the
  // thread count.
#pragma omp parallel for schedule(dynamic)
  for (int w = 0; w < a.worlds; ++w) {
    common::Rng rng = common::Rng::ForStream(a.seed, w);
    SyntheticWorld world = MakeCorridorWorld(rng, a.length_m, a.step_m);
    char name[64];
    std::snprintf(name, sizeof(name), "synthetic_%03d", w);
    world.name = name;
    std::vector<Frame> frames;
    for (size_t k = 0; k < world.trajectory.size(); ++k) {
      frames.push_back(MakeSyntheticFrame(world, world.trajectory[k]));
      frames.back().run_id = w;
      frames.back().step = k;
      frames.back().time_s = 0.5 * k;
    }
    const std::string file = std::string(name) + ".nvfd";
    WriteShard((std::filesystem::path(a.out) / file).string(), frames);
    shards[w] = {file, frames.size()};
  }
  WriteManifest(a.out, shards);
  size_t total = 0;
  for (const ShardInfo& s : shards) total += s.frames;
  std::cout << "wrote " << total << " frames in " << shards.size() << " shards to " << a.out
            << "\n";
}

void RunGenerate(const GenerateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  double last_draw_s = -1.0;
  const GenerateSummary s = Generate(o, [&](const GenerateProgress& p) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Redraw at most twice a second, and always at the end.
    if (el - last_draw_s < 0.5 && p.runs_done < p.runs_total) return;
    last_draw_s = el;
    const double done = p.work_total > 0 ? p.work_done / p.work_total : 1.0;
    char eta[32] = "--";
    if (done > 0 && done < 1) std::snprintf(eta, sizeof(eta), "%.0f s", el * (1 - done) / done);
    if (done >= 1) std::snprintf(eta, sizeof(eta), "0 s");
    std::fprintf(stderr,
                 "\r[%-30s] %3.0f %%  %zu/%zu runs (%zu resumed), %zu frames recorded, "
                 "%.1f frames/s, ETA %s   ",
                 std::string(static_cast<size_t>(30 * done), '#').c_str(), 100 * done, p.runs_done,
                 p.runs_total, p.runs_resumed, p.new_frames, p.new_frames / std::max(el, 1e-9),
                 eta);
  });
  std::fprintf(stderr, "\n");
  std::cout << "wrote " << s.frames << " frames from " << s.runs << " runs (" << s.resumed
            << " resumed) to " << o.out_dir << " in " << s.seconds << " s\n";
  for (const FailedRun& f : s.failed) {
    std::cerr << "warning: run not recorded (--keep-going; listed in the manifest's "
                 "failed_runs): "
              << f.shard << ": " << f.error << "\n";
  }
  if (!s.failed.empty()) {
    std::cout << s.failed.size() << " of " << s.runs << " runs failed and are missing\n";
  }
}

void AddGridOptions(CLI::App* cmd, InputOptions* input, GridOptions* grid) {
  if (input) {
    cmd->add_option("--crop-m", input->crop_m, "side of the network crop, metres")
        ->capture_default_str();
    cmd->add_option("--size-px", input->size_px, "network input side, pixels")
        ->capture_default_str();
  }
  cmd->add_option("--cells", grid->cells, "target grid cells per side")->capture_default_str();
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  CLI::App* group = common::GetOrAddGroup(
      app, "dataset", "labelled frames: inspect, render and (synthetic) generation");

  auto stats = std::make_shared<StatsArgs>();
  CLI::App* s = group->add_subcommand(
      "stats",
      "Frames and labels per class per split (train / validation / test) with percentages and\n"
      "counts, in the layout of the paper's Table I, beside the paper's figures. Two views:\n"
      "labels inside each frame's unaugmented 8 x 8 m network crop (the paper's count) and\n"
      "inside the whole 16 x 16 m local map. Then the labels sharing an output cell (dropped\n"
      "from the targets, pairs by class) and frames and labels per map. Reads every frame, so\n"
      "it verifies every checksum: a corrupt or truncated shard is reported by file and frame.");
  s->add_option("DATA", stats->data, "dataset folder (with manifest.json)")->required();
  AddGridOptions(s, nullptr, &stats->grid);
  s->add_option("--crop-m", stats->grid.crop_m, "side of the network crop, metres")
      ->capture_default_str();
  s->callback([stats] { RunStats(*stats); });

  auto show = std::make_shared<ShowArgs>();
  CLI::App* v = group->add_subcommand(
      "show",
      "Render frame K: the laser input, the GMap input (network crop with the 5 x 5 target\n"
      "grid and the labels), the whole GMap local map with the crop outline, and the targets.\n"
      "Robot forward is up. --augmented applies the training augmentation of (seed, epoch).");
  v->add_option("DATA", show->data, "dataset folder")->required();
  v->add_option("--frame", show->frame, "global frame index (manifest order)")->required();
  v->add_option("--out", show->out, "output PNG")->required();
  v->add_flag("--augmented", show->augmented, "apply the training-time augmentation");
  v->add_option("--seed", show->seed, "augmentation seed (as the loader's)")->capture_default_str();
  v->add_option("--epoch", show->epoch, "augmentation epoch")->capture_default_str();
  AddGridOptions(v, &show->input, &show->grid);
  v->callback([show] {
    show->grid.crop_m = show->input.crop_m;
    RunShow(*show);
  });

  auto synth = std::make_shared<SynthArgs>();
  CLI::App* y = group->add_subcommand(
      "synth",
      "Write a synthetic dataset without the simulator: corridors lined with rectangular\n"
      "rooms (open or closed doors) and one crossing, the laser ray-cast exactly, the local\n"
      "map rasterised from the walls. One shard per world; for tests and demos.");
  y->add_option("--out", synth->out, "output dataset folder")->required();
  y->add_option("--seed", synth->seed, "random seed")->capture_default_str();
  y->add_option("--worlds", synth->worlds, "number of worlds (shards)")->capture_default_str();
  y->add_option("--length-m", synth->length_m, "corridor length")->capture_default_str();
  y->add_option("--step-m", synth->step_m, "distance between frames")->capture_default_str();
  y->callback([synth] { RunSynth(*synth); });

  auto merge_in = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  CLI::App* mg = group->add_subcommand(
      "merge",
      "One dataset from several: every input is checked (manifest, shard headers and\n"
      "indexes), its shards are hard-linked (or copied) into OUT under their own names in\n"
      "input order, and OUT/manifest.json and OUT/merge.json (the inputs) are written. Frames\n"
      "are not rewritten. OUT must not exist; a failure leaves none. E.g. a recipe's buildings,\n"
      "more drawn with other generator options and real maps' training regions, each from its\n"
      "own `dataset generate`, for one `navfeat train --data`.");
  mg->add_option("INPUTS", *merge_in, "dataset folders, in order")->required();
  mg->add_option("--out", *merge_out, "the merged dataset folder (new)")->required();
  mg->callback([merge_in, merge_out] {
    const MergeSummary m = MergeDatasets(*merge_in, *merge_out);
    std::cout << "dataset merge: " << m.frames << " frames in " << m.shards << " shards from "
              << merge_in->size() << " datasets -> " << *merge_out << "\n";
  });

  auto gen = std::make_shared<GenerateOptions>();
  auto preset = std::make_shared<std::string>();
  CLI::App* g = group->add_subcommand(
      "generate",
      "Record a dataset: for every labels file and run, simulate the robot along a planned\n"
      "trajectory with that run's doors, run the SLAM online and record a frame at every SLAM\n"
      "map update and every --interval-s (scan, 16 x 16 m local map, poses, labels in the\n"
      "robot frame, split from the map's regions). One shard per run, runs in parallel\n"
      "(OMP_NUM_THREADS): the same bytes whatever the thread count. Rerunning resumes,\n"
      "skipping complete shards, with the same bytes (OUT/generation.json records the options;\n"
      "other options are refused). Validation frames come from separate generated buildings:\n"
      "--val-maps N (or --preset demo-val / paper-val) into their own OUT, for the trainer's\n"
      "--val-data.");
  g->footer(
      "Presets (run from the repository root; explicit options win):\n"
      "  demo       shipped maps (labels/, maps/), 1 run, 20 frames each\n"
      "  demo-val   1 validation building 36x30 m, 1 run, 20 frames\n"
      "  paper      shipped maps, " +
      std::to_string(kPaperRuns) +
      " full runs each: >= the paper's 33,316 train / 15,610 test labels\n"
      "  paper-val  " +
      std::to_string(kPaperValMaps) +
      " validation buildings 50x40 m, 1 full run each: >= 6,663 val labels\n"
      "e.g.  navfeat dataset generate --preset paper --out data\n"
      "      navfeat dataset generate --preset paper-val --out data-val\n"
      "      navfeat train ... --data data --val-data data-val");
  g->add_option("--preset", *preset,
                "demo | demo-val | paper | paper-val: the options below set for that dataset\n"
                "(options given explicitly still win); see docs/dataset.md")
      ->check(CLI::IsMember(PresetNames()));
  g->add_option("--labels", gen->labels_dir, "folder of labels YAML files");
  g->add_option("--maps", gen->maps_dir, "folder of the maps (default: as the labels name them)");
  g->add_option("--out", gen->out_dir, "output dataset folder")->required();
  g->add_option("--seed", gen->seed, "random seed")->capture_default_str();
  g->add_option("--runs", gen->runs_per_map, "runs (door variants) per map")->capture_default_str();
  g->add_option("--interval-s", gen->record_interval_s, "record at least this often")
      ->capture_default_str();
  g->add_option("--trajectory", gen->trajectory, "auto | every-edge | coverage | waypoint file")
      ->capture_default_str();
  g->add_option("--max-frames", gen->max_frames_per_run, "frames per run at most (0: no cap)")
      ->capture_default_str();
  g->add_flag("--keep-going", gen->keep_going,
              "write the manifest even if runs fail: the failed ones are listed in it "
              "(failed_runs) and on stderr, the complete ones kept");
  g->add_option("--val-maps", gen->val_maps,
                "instead of --labels: generate this many validation buildings (split val)\n"
                "into OUT/val-maps and record them")
      ->capture_default_str();
  g->add_option("--val-map-seed", gen->val_map_seed, "seed of the first validation building")
      ->capture_default_str();
  g->add_option("--val-map-size", gen->val_map_size, "validation building size WxH, metres")
      ->capture_default_str();
  g->callback([gen, preset, g] {
    GenerateOptions o = *gen;
    if (!preset->empty()) {
      // The preset's values for every option not given on the command line.
      const GenerateOptions p = PresetOptions(*preset, *gen);
      auto given = [g](const char* name) { return g->get_option(name)->count() > 0; };
      if (!given("--labels")) o.labels_dir = p.labels_dir;
      if (!given("--runs")) o.runs_per_map = p.runs_per_map;
      if (!given("--interval-s")) o.record_interval_s = p.record_interval_s;
      if (!given("--trajectory")) o.trajectory = p.trajectory;
      if (!given("--max-frames")) o.max_frames_per_run = p.max_frames_per_run;
      if (!given("--val-maps")) o.val_maps = p.val_maps;
      if (!given("--val-map-seed")) o.val_map_seed = p.val_map_seed;
      if (!given("--val-map-size")) o.val_map_size = p.val_map_size;
    }
    if (o.val_maps > 0 && !o.labels_dir.empty()) {
      throw common::Error("dataset generate: --val-maps generates its own maps: give no --labels");
    }
    if (o.val_maps == 0 && o.labels_dir.empty()) {
      throw common::Error("dataset generate: give --labels DIR, --preset or --val-maps N");
    }
    RunGenerate(o);
  });
}

}  // namespace navfeat::dataset
