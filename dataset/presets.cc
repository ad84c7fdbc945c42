#include "dataset/presets.h"

#include <cstdio>
#include <filesystem>

#include "common/error.h"
#include "sim/gen/building.h"
#include "sim/gen/writer.h"

namespace navfeat::dataset {
namespace fs = std::filesystem;

std::vector<std::string> PresetNames() { return {"demo", "demo-val", "paper", "paper-val"}; }

GenerateOptions PresetOptions(const std::string& name, const GenerateOptions& base) {
  GenerateOptions o;
  o.out_dir = base.out_dir;
  o.seed = base.seed;
  o.sim = base.sim;
  if (name == "demo") {
    o.labels_dir = "labels";
    o.runs_per_map = 1;
    o.max_frames_per_run = 20;
  } else if (name == "demo-val") {
    o.val_maps = 1;
    o.val_map_size = "36x30";
    o.runs_per_map = 1;
    o.max_frames_per_run = 20;
  } else if (name == "paper") {
    o.labels_dir = "labels";
    o.runs_per_map = kPaperRuns;
  } else if (name == "paper-val") {
    o.val_maps = kPaperValMaps;
    o.runs_per_map = 1;
  } else {
    throw common::Error("unknown preset \"" + name +
                        "\": expected demo, demo-val, paper or paper-val");
  }
  return o;
}

std::pair<double, double> ParseSize(const std::string& text) {
  double w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &w, &x, &h, &rest) != 3 || x != 'x' || w <= 0 ||
      h <= 0) {
    throw common::Error("building size \"" + text + "\": expected WxH in metres, e.g. 50x40");
  }
  return {w, h};
}

std::string WriteValidationMaps(const GenerateOptions& o) {
  const fs::path dir = fs::path(o.out_dir) / "val-maps";
  const auto [w, h] = ParseSize(o.val_map_size);
  for (int k = 0; k < o.val_maps; ++k) {
    sim::gen::GenOptions g;
    g.seed = o.val_map_seed + k;
    g.size_m = sim::gen::Vec2(w, h);
    g.split = sim::gen::SplitMode::kNone;
    sim::gen::GeneratedMap map = sim::gen::Generate(g);
    map.labels.regions.clear();
    map.labels.whole_map = Split::kVal;
    sim::gen::WriteGenerated(std::move(map), "val_" + std::to_string(g.seed),
                             (dir / "maps").string(), (dir / "labels").string());
  }
  return (dir / "labels").string();
}

}  // namespace navfeat::dataset
