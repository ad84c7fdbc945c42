// `navfeat map render`, `navfeat labels check` and `navfeat labels stats`.
#include "common/map/commands.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/cli_util.h"
#include "common/error.h"
#include "common/map/label_check.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "common/map/render.h"

namespace navfeat::common::map {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string map, labels, out;
  int scale = 1;
  bool ids = false;
  double grid_m = 0;
  std::vector<double> crop;
};

void RunRender(const RenderArgs& a) {
  const OccupancyGrid grid = LoadMap(a.map);
  std::optional<MapLabels> labels;
  if (!a.labels.empty()) labels = LoadLabels(a.labels);
  RenderOptions opt;
  opt.scale = a.scale;
  opt.show_ids = a.ids;
  opt.grid_step_m = a.grid_m;
  if (!a.crop.empty()) {
    if (a.crop.size() != 4 || a.crop[2] <= a.crop[0] || a.crop[3] <= a.crop[1]) {
      throw common::Error("map render: --crop expects X0,Y0,X1,Y1 with X1 > X0 and Y1 > Y0");
    }
    opt.crop_m = Eigen::Vector4d(a.crop[0], a.crop[1], a.crop[2], a.crop[3]);
  }
  WritePng(RenderMap(grid, labels ? &*labels : nullptr, opt), a.out);
}

struct CheckArgs {
  std::string map, labels;
  CheckOptions options;
};

void RunCheck(const CheckArgs& a) {
  const OccupancyGrid grid = LoadMap(a.map);
  const MapLabels labels = LoadLabels(a.labels);
  std::vector<std::string> problems;
  // The labels name their map; checking them against another one is almost surely a slip.
  const fs::path named = fs::path(a.labels).parent_path() / labels.map;
  std::error_code ec;
  if (!fs::exists(named)) {
    problems.push_back("key 'map': " + named.string() + " does not exist");
  } else if (!fs::equivalent(named, a.map, ec)) {
    problems.push_back("key 'map': names " + named.string() + ", not " + a.map);
  }
  for (std::string& p : CheckLabels(grid, labels, a.options)) problems.push_back(std::move(p));
  for (const std::string& p : problems) std::cerr << a.labels << ": " << p << "\n";
  if (!problems.empty()) {
    std::cerr << "labels check: " << problems.size() << " problem"
              << (problems.size() == 1 ? "" : "s") << " in " << a.labels << "\n";
    throw CLI::RuntimeError(1);
  }
  int per_class[kNumClasses] = {0, 0, 0};
  for (const Feature& f : labels.features) per_class[static_cast<int>(f.cls)]++;
  std::cout << "OK " << a.labels << " on " << a.map << ": " << labels.features.size()
            << " features (" << per_class[0] << " closed_room, " << per_class[1] << " open_room, "
            << per_class[2] << " corridor), " << labels.regions.size() << " split regions\n";
}

void PrintCounts(const std::string& name, const LabelCounts& c) {
  static const char* const kSplitNames[] = {"train", "val", "test", "none"};
  for (int s = 0; s < 4; ++s) {
    const int total = c[s][0] + c[s][1] + c[s][2];
    if (total == 0 && s != 0) continue;
    std::cout << std::left << std::setw(36) << (s == 0 ? name : "") << std::setw(6)
              << kSplitNames[s] << std::right << std::setw(12) << c[s][0] << std::setw(10)
              << c[s][1] << std::setw(9) << c[s][2] << std::setw(7) << total << "\n";
  }
}

void RunStats(const std::vector<std::string>& paths_in) {
  std::vector<std::string> files;
  for (const std::string& p : paths_in.empty() ? std::vector<std::string>{"labels"} : paths_in) {
    if (fs::is_directory(p)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(p)) {
        if (e.path().extension() == ".yaml") in_dir.push_back(e.path().string());
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::exists(p)) {
      files.push_back(p);
    } else {
      throw common::FileError(p, "", "no such label file or folder");
    }
  }
  std::cout << std::left << std::setw(36) << "labels" << std::setw(6) << "split" << std::right
            << std::setw(12) << "closed_room" << std::setw(10) << "open_room" << std::setw(9)
            << "corridor" << std::setw(7) << "total"
            << "\n";
  LabelCounts total{};
  for (const std::string& f : files) {
    const LabelCounts c = CountLabels(LoadLabels(f));
    PrintCounts(fs::path(f).filename().string(), c);
    for (int s = 0; s < 4; ++s) {
      for (int k = 0; k < kNumClasses; ++k) total[s][k] += c[s][k];
    }
  }
  PrintCounts("TOTAL (" + std::to_string(files.size()) + " maps)", total);
  LabelCounts all{};
  for (int s = 0; s < 4; ++s) {
    for (int k = 0; k < kNumClasses; ++k) all[0][k] += total[s][k];
  }
  std::cout << std::left << std::setw(36) << "" << std::setw(6) << "all" << std::right
            << std::setw(12) << all[0][0] << std::setw(10) << all[0][1] << std::setw(9) << all[0][2]
            << std::setw(7) << all[0][0] + all[0][1] + all[0][2] << "\n";
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  CLI::App* map_group = common::GetOrAddGroup(app, "map", "Occupancy-grid maps (ROS map_server)");
  auto render = std::make_shared<RenderArgs>();
  CLI::App* r = map_group->add_subcommand(
      "render",
      "Render a map (free white, occupied black, unknown grey) with its labels to PNG:\n"
      "closed rooms green circles, open rooms blue diamonds, corridor openings purple\n"
      "squares, door jambs as lines, split regions outlined; legend and scale bar below.");
  r->add_option("MAP", render->map, "map_server YAML")->required()->check(CLI::ExistingFile);
  r->add_option("--labels", render->labels, "label file (YAML, docs/labels.md)")
      ->check(CLI::ExistingFile);
  r->add_option("--out", render->out, "output PNG")->required();
  r->add_option("--scale", render->scale, "output pixels per map cell (1..32)")
      ->check(CLI::Range(1, 32));
  r->add_option("--crop", render->crop,
                "world box X0,Y0,X1,Y1 in metres to show (negative values: --crop=-6,-6,0,0)")
      ->delimiter(',')
      ->expected(4);
  r->add_flag("--ids", render->ids, "write each feature's id beside its marker");
  r->add_option("--grid", render->grid_m, "draw world grid lines every this many metres");
  r->callback([render] { RunRender(*render); });

  CLI::App* labels_group =
      common::GetOrAddGroup(app, "labels", "Feature labels of maps (docs/labels.md)");
  auto check = std::make_shared<CheckArgs>();
  CLI::App* c = labels_group->add_subcommand(
      "check",
      "Check labels against their map: features inside the map and not inside walls\n"
      "(a door may sit on a drawn panel; a corridor label must be on free space), jambs\n"
      "near walls, plausible doorway widths, position = jamb midpoint, unique ids,\n"
      "corridor labels naming an intersection with 2+ branches, split polygons simple and\n"
      "inside the map. Prints each problem naming the feature id and exits 1, or one OK line.");
  c->add_option("MAP", check->map, "map_server YAML")->required()->check(CLI::ExistingFile);
  c->add_option("LABELS", check->labels, "label file")->required()->check(CLI::ExistingFile);
  c->add_option("--min-door-width", check->options.min_door_width_m, "metres (default 0.6)");
  c->add_option("--max-door-width", check->options.max_door_width_m, "metres (default 2.0)");
  c->add_option("--jamb-radius", check->options.jamb_wall_radius_m,
                "a jamb must have a wall this near, metres (default 0.2)");
  c->callback([check] { RunCheck(*check); });

  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* s = labels_group->add_subcommand(
      "stats",
      "Count labels per class and split (a feature's split: the first split region\n"
      "containing it, else the file's whole-map split, else none), per file and in total.\n"
      "PATHS are label files or folders (their *.yaml, not recursive); default: labels/.");
  s->add_option("PATHS", *paths, "label files or folders");
  s->callback([paths] { RunStats(*paths); });
}

}  // namespace navfeat::common::map
