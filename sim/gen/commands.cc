#include "sim/gen/commands.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "common/cli_util.h"
#include "common/error.h"
#include "sim/gen/building.h"
#include "sim/gen/preview.h"
#include "sim/gen/writer.h"

namespace navfeat::sim::gen {
namespace {

struct GenerateArgs {
  uint64_t seed = 1;
  std::string style = "mixed";
  std::string size = "50x40";
  double noise = -1, clutter = -1;
  double yaw_deg = 0;
  double resolution_m = 0.05;
  double recesses_per_m = 0.01;
  double furniture_groups = 0.0;
  std::string split = "none";
  std::string name;
  std::string out, labels_dir, preview;
  int preview_scale = 1;
  std::vector<double> window;
  bool defaults = false;
};

Vec2 ParseSize(const std::string& s) {
  double w = 0, h = 0;
  char x = 0;
  if (std::sscanf(s.c_str(), "%lf%c%lf", &w, &x, &h) != 3 || (x != 'x' && x != 'X')) {
    throw common::Error("map generate: --size: expected WxH in metres (e.g. 50x40), got '" + s +
                        "'");
  }
  return Vec2(w, h);
}

SplitMode ParseSplit(const std::string& s) {
  if (s == "none") return SplitMode::kNone;
  if (s == "train") return SplitMode::kTrain;
  if (s == "test") return SplitMode::kTest;
  if (s == "regions") return SplitMode::kRegions;
  throw common::Error("map generate: --split: expected none, train, test or regions, got '" + s +
                      "'");
}

void Run(const GenerateArgs& a, bool yaw_given) {
  std::vector<DefaultMap> jobs;
  if (a.defaults) {
    jobs = DefaultMaps();
  } else {
    DefaultMap m;
    m.name = a.name.empty() ? "gen_" + std::to_string(a.seed) : a.name;
    m.options.seed = a.seed;
    m.options.style = a.style;
    m.options.size_m = ParseSize(a.size);
    m.options.noise = a.noise;
    m.options.clutter = a.clutter;
    m.options.resolution_m = a.resolution_m;
    m.options.recesses_per_m = a.recesses_per_m;
    m.options.furniture_groups = a.furniture_groups;
    if (yaw_given) m.options.yaw_deg = a.yaw_deg;
    m.options.split = ParseSplit(a.split);
    jobs.push_back(m);
  }
  for (const DefaultMap& job : jobs) {
    const GeneratedMap g = Generate(job.options);
    const WrittenFiles files = WriteGenerated(g, job.name, a.out, a.labels_dir);
    if (!a.preview.empty()) {
      const std::string png = a.defaults ? a.preview + "/" + job.name + ".png" : a.preview;
      WritePreview(g.grid, g.labels, a.preview_scale, png, a.window);
    }
    std::cout << files.map_yaml << ": " << Summary(g) << "\n";
  }
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  CLI::App* group = common::GetOrAddGroup(app, "map", "Occupancy-grid maps: generate, render, ...");
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* gen = group->add_subcommand(
      "generate",
      "Generate an office-like building floor (ROS map_server YAML + PGM, 0.05 m/px) with its\n"
      "exact labels: every doorway (closed_room / open_room, door geometry included) and every\n"
      "corridor opening at every intersection. Same options => same bytes. See docs/generator.md.");
  gen->add_option("--seed", args->seed, "random seed (everything follows from it)");
  gen->add_option("--style", args->style, "office | hall | campus | mixed (one per seed)")
      ->capture_default_str();
  gen->add_option("--size", args->size,
                  "the building's bounding box WxH in metres, before rotation")
      ->capture_default_str();
  gen->add_option("--noise", args->noise,
                  "SLAM-like imperfections 0 (clean) .. 1 (rough); default: drawn from the seed");
  gen->add_option("--clutter", args->clutter,
                  "furniture density 0..2; default: drawn from the seed");
  gen->add_option("--resolution", args->resolution_m,
                  "metres per cell, 0.02..0.2 (real maps come at 0.025 to 0.1)")
      ->capture_default_str();
  gen->add_option("--recesses-per-m", args->recesses_per_m,
                  "door-wide wall notches that are not doors, per metre of corridor wall "
                  "(real maps: <= 0.01)")
      ->capture_default_str();
  gen->add_option("--furniture-groups", args->furniture_groups,
                  "furniture groups in halls and rooms (tables and chairs, desk rows, fields of "
                  "chair legs, as real maps draw them), 0..2, about one group per 10-12 m^2 at 1; "
                  "0 draws none (the maps made before it keep their bytes)")
      ->capture_default_str();
  CLI::Option* yaw = gen->add_option("--yaw-deg", args->yaw_deg,
                                     "rotation of the building in the map; default: from the seed");
  gen->add_option("--split", args->split,
                  "none | train | test (whole map) | regions (train and test polygons)")
      ->capture_default_str();
  gen->add_option("--name", args->name, "file stem (default gen_<seed>)");
  gen->add_option("--out", args->out, "folder for <name>.yaml and <name>.pgm")->required();
  gen->add_option("--labels-dir", args->labels_dir,
                  "folder for the labels <name>.yaml (default: <out>/<name>.labels.yaml)");
  gen->add_option("--preview", args->preview,
                  "also write a quick PNG with the labels (with --defaults: a folder)");
  gen->add_option("--preview-scale", args->preview_scale, "preview pixels per cell")
      ->capture_default_str();
  gen->add_option("--preview-window", args->window, "preview only x0 y0 x1 y1 (metres, map frame)")
      ->expected(4);
  gen->add_flag("--defaults", args->defaults,
                "write the shipped default maps instead (scripts/make-default-maps)");
  gen->callback([args, yaw] { Run(*args, yaw->count() > 0); });
}

}  // namespace navfeat::sim::gen
